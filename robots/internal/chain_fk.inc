// The generic FK of a ChainProgram (robots/internal/chain_program.h), written
// once for the SIMD kernel and its scalar twin so both perform the same
// float operations in the same order: given the same sin/cos (SinCos, which
// is bit-identical on every target and to ScalarSinCos) and no fused
// multiply-adds (-ffp-contract=off), they agree bit for bit.
//
// Textual include, no include guard and no #includes of its own: it is
// included inside a namespace that provides
//   Real                            a float lane type (FloatBatch<W> or float)
//   Real K(float)                   a broadcast constant
//   Real LoadDof(const float* q, int dof)
//   void SinCosR(const Real& x, Real* s, Real* c)
//   +, -, *, unary - on Real
//   CHAIN_INLINE                    forces inlining (every call is in the hot loop)
// and after robots/internal/generated_kernels.h. A Sink has
//   void Store(const ChainPoint& p, const Real& x, const Real& y, const Real& z)
//   void StoreConstant(const ChainPoint& p)   // p.x, p.y, p.z in the base frame

// Forces inlining of a lambda (after its parameter list), as CHAIN_INLINE does.
#define CHAIN_LAMBDA_INLINE __attribute__((always_inline))

// How far a generated kernel's loops over its points and rows are unrolled
// (kStraight below); an includer may define it before the include. By
// default 4 times: the one-batch kernels then take less code, and FK + self
// + cage ran in 0.90x the time of fully unrolled loops, the FK alone in
// 1.01x (Zen 5, robots_benchmark, 9 alternating runs). The paired FK
// (robots/kinematics_pair.cc) stays fully unrolled: unrolled 4 times, its
// FK + self + cage was no faster.
#ifndef CHAIN_STRAIGHT_UNROLL
#define CHAIN_STRAIGHT_UNROLL _Pragma("GCC unroll 4")
#endif

using robots_internal::ChainPoint;
using robots_internal::ChainProgram;
using robots_internal::ChainRow;
using robots_internal::ChainStep;
using robots_internal::ChainValue;
using robots_internal::kMaxChainSteps;
using robots_internal::StepKind;

// Axis a of a frame is ax[a][0..2] (base-frame components), o its origin.
struct ChainFrame {
  Real ax[3][3];
  Real o[3];
};

// The points of class kClass of one step: o + x ax_0 + y ax_1 + z ax_2 with
// the class's zero coordinates dropped. kStraight: for a generated kernel,
// whose point ranges are compile-time constants
// (robots/internal/chain_codegen.h): each point's coordinates are read from
// fixed addresses, not through the walk's point pointer, and the loop is
// unrolled (CHAIN_STRAIGHT_UNROLL). The walk keeps the loop as it is, its
// trip counts known only at run time.
template <int kClass, bool kStraight, class Sink>
CHAIN_INLINE void ChainEmit(const ChainFrame& F, const ChainPoint* p, const ChainPoint* end,
                            Sink& sink) {
  if (p == end) return;
  // Named copies, so the frame stays in registers through the loop (the
  // stores go through float pointers, which may alias an array in memory).
  const Real o0 = F.o[0], o1 = F.o[1], o2 = F.o[2];
  const Real x0 = F.ax[0][0], x1 = F.ax[0][1], x2 = F.ax[0][2];
  const Real y0 = F.ax[1][0], y1 = F.ax[1][1], y2 = F.ax[1][2];
  const Real z0 = F.ax[2][0], z1 = F.ax[2][1], z2 = F.ax[2][2];
  constexpr bool kX = (kClass & 1) != 0, kY = (kClass & 2) != 0, kZ = (kClass & 4) != 0;
  const auto emit = [&](const ChainPoint& pt) CHAIN_LAMBDA_INLINE {
    const Real px = K(pt.x), py = K(pt.y), pz = K(pt.z);
    Real v0 = o0, v1 = o1, v2 = o2;
    if constexpr (kX) {
      v0 = v0 + px * x0;
      v1 = v1 + px * x1;
      v2 = v2 + px * x2;
    }
    if constexpr (kY) {
      v0 = v0 + py * y0;
      v1 = v1 + py * y1;
      v2 = v2 + py * y2;
    }
    if constexpr (kZ) {
      v0 = v0 + pz * z0;
      v1 = v1 + pz * z1;
      v2 = v2 + pz * z2;
    }
    sink.Store(pt, v0, v1, v2);
  };
  if constexpr (kStraight) {
    CHAIN_STRAIGHT_UNROLL
    for (; p != end; ++p) emit(*p);
  } else {
    for (; p != end; ++p) emit(*p);
  }
}

// The step's rows (ChainRow): the first point as in ChainEmit (its zero
// coordinates skipped by a branch, the same on every call), the next ones
// each the one before plus D, the frame applied to d (all three terms: a
// row's D is computed once). kStraight as in ChainEmit.
template <bool kStraight, class Sink>
CHAIN_INLINE void ChainEmitRows(const ChainPoint* points, const ChainRow* rows,
                                const ChainStep& st, const ChainFrame& F, Sink& sink) {
  if (st.row_begin == st.row_end) return;
  const Real o0 = F.o[0], o1 = F.o[1], o2 = F.o[2];
  const Real x0 = F.ax[0][0], x1 = F.ax[0][1], x2 = F.ax[0][2];
  const Real y0 = F.ax[1][0], y1 = F.ax[1][1], y2 = F.ax[1][2];
  const Real z0 = F.ax[2][0], z1 = F.ax[2][1], z2 = F.ax[2][2];
  Real d0 = K(0.0f), d1 = K(0.0f), d2 = K(0.0f);
  const auto emit_row = [&](const ChainRow& row) CHAIN_LAMBDA_INLINE {
    if (!row.reuse_delta) {
      const Real dx = K(row.d[0]), dy = K(row.d[1]), dz = K(row.d[2]);
      d0 = (dx * x0 + dy * y0) + dz * z0;
      d1 = (dx * x1 + dy * y1) + dz * z1;
      d2 = (dx * x2 + dy * y2) + dz * z2;
    }
    const ChainPoint* p = points + row.begin;
    const ChainPoint* const end = points + row.end;
    Real v0 = o0, v1 = o1, v2 = o2;
    if (p->x != 0.0f) {
      const Real px = K(p->x);
      v0 = v0 + px * x0;
      v1 = v1 + px * x1;
      v2 = v2 + px * x2;
    }
    if (p->y != 0.0f) {
      const Real py = K(p->y);
      v0 = v0 + py * y0;
      v1 = v1 + py * y1;
      v2 = v2 + py * y2;
    }
    if (p->z != 0.0f) {
      const Real pz = K(p->z);
      v0 = v0 + pz * z0;
      v1 = v1 + pz * z1;
      v2 = v2 + pz * z2;
    }
    sink.Store(*p, v0, v1, v2);
    const auto next = [&](const ChainPoint& pt) CHAIN_LAMBDA_INLINE {
      v0 = v0 + d0;
      v1 = v1 + d1;
      v2 = v2 + d2;
      sink.Store(pt, v0, v1, v2);
    };
    if constexpr (kStraight) {
      CHAIN_STRAIGHT_UNROLL
      for (++p; p != end; ++p) next(*p);
    } else {
      for (++p; p != end; ++p) next(*p);
    }
  };
  if constexpr (kStraight) {
    CHAIN_STRAIGHT_UNROLL
    for (uint32_t r = st.row_begin; r != st.row_end; ++r) emit_row(rows[r]);
  } else {
    for (uint32_t r = st.row_begin; r != st.row_end; ++r) emit_row(rows[r]);
  }
}

// Every point of one step (points and rows: ChainProgram's, or a generated
// kernel's copies of them, kStraight).
template <bool kStraight, class Sink>
CHAIN_INLINE void ChainEmitStep(const ChainPoint* pts, const ChainRow* rows, const ChainStep& st,
                                const ChainFrame& F, Sink& sink) {
  const uint32_t* b = st.point_begin;
  ChainEmit<0, kStraight>(F, pts + b[0], pts + b[1], sink);
  ChainEmit<1, kStraight>(F, pts + b[1], pts + b[2], sink);
  ChainEmit<2, kStraight>(F, pts + b[2], pts + b[3], sink);
  ChainEmit<3, kStraight>(F, pts + b[3], pts + b[4], sink);
  ChainEmit<4, kStraight>(F, pts + b[4], pts + b[5], sink);
  ChainEmit<5, kStraight>(F, pts + b[5], pts + b[6], sink);
  ChainEmit<6, kStraight>(F, pts + b[6], pts + b[7], sink);
  ChainEmit<7, kStraight>(F, pts + b[7], pts + b[8], sink);
  ChainEmitRows<kStraight>(pts, rows, st, F, sink);
}

// o_P + sum_k t[k] P_k over the non-zero t[k] (bit k of kMask).
template <int kMask>
CHAIN_INLINE void ChainOrigin(const ChainStep& st, const ChainFrame& P, ChainFrame* F) {
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) {
    Real acc = P.o[c];
    if constexpr ((kMask & 1) != 0) acc = acc + K(st.t[0]) * P.ax[0][c];
    if constexpr ((kMask & 2) != 0) acc = acc + K(st.t[1]) * P.ax[1][c];
    if constexpr ((kMask & 4) != 0) acc = acc + K(st.t[2]) * P.ax[2][c];
    F->o[c] = acc;
  }
}

// One step's frame from its parent's: B_j = sum_k A[k][j] P_k, then for a
// revolute joint F_0 = c B_0 + s B_1, F_1 = c B_1 - s B_0, F_2 = B_2, for a
// prismatic one o_F += v B_2. A signed permutation folds its signs into the
// factors (x * +-1 is exact, so the order of the sign does not matter).
CHAIN_INLINE void ChainStepFrame(const ChainStep& st, const ChainFrame& P, const Real& v,
                                 const Real& s, const Real& c, ChainFrame* F) {
  switch (st.t_mask) {
    case 0: ChainOrigin<0>(st, P, F); break;
    case 1: ChainOrigin<1>(st, P, F); break;
    case 2: ChainOrigin<2>(st, P, F); break;
    case 3: ChainOrigin<3>(st, P, F); break;
    case 4: ChainOrigin<4>(st, P, F); break;
    case 5: ChainOrigin<5>(st, P, F); break;
    case 6: ChainOrigin<6>(st, P, F); break;
    default: ChainOrigin<7>(st, P, F); break;
  }
  const bool revolute = st.kind == StepKind::kRevolute;
  if (st.permutation) {
    const Real* b0 = P.ax[st.perm[0]];
    const Real* b1 = P.ax[st.perm[1]];
    const Real* b2 = P.ax[st.perm[2]];
    const Real s2 = K(st.sign[2]);
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) F->ax[2][k] = s2 * b2[k];
    if (revolute) {
      const Real c0 = K(st.sign[0]) * c, s0 = K(st.sign[0]) * s;
      const Real c1 = K(st.sign[1]) * c, s1 = K(st.sign[1]) * s;
#pragma GCC unroll 3
      for (int k = 0; k < 3; ++k) {
        F->ax[0][k] = c0 * b0[k] + s1 * b1[k];
        F->ax[1][k] = c1 * b1[k] - s0 * b0[k];
      }
    } else {
      const Real s0 = K(st.sign[0]), s1 = K(st.sign[1]);
#pragma GCC unroll 3
      for (int k = 0; k < 3; ++k) {
        F->ax[0][k] = s0 * b0[k];
        F->ax[1][k] = s1 * b1[k];
      }
    }
  } else {
    Real B[3][3];
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      const Real a0 = K(st.A[0][j]), a1 = K(st.A[1][j]), a2 = K(st.A[2][j]);
#pragma GCC unroll 3
      for (int k = 0; k < 3; ++k) B[j][k] = a0 * P.ax[0][k] + a1 * P.ax[1][k] + a2 * P.ax[2][k];
    }
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
      F->ax[2][k] = B[2][k];
      F->ax[0][k] = revolute ? c * B[0][k] + s * B[1][k] : B[0][k];
      F->ax[1][k] = revolute ? c * B[1][k] - s * B[0][k] : B[1][k];
    }
  }
  if (st.kind == StepKind::kPrismatic) {
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) F->o[k] = F->o[k] + v * F->ax[2][k];
  }
}

// The base frame (the identity), for steps whose parent is the base.
CHAIN_INLINE ChainFrame ChainBaseFrame() {
  ChainFrame base;
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k) base.ax[a][k] = K(a == k ? 1.0f : 0.0f);
    base.o[a] = K(0.0f);
  }
  return base;
}

// A step's joint value v, and its sine and cosine (revolute steps; else 0
// and 1).
CHAIN_INLINE void ChainJointValue(const ChainStep& st, const ChainValue* values, const float* q,
                                  Real* v, Real* s, Real* c) {
  if (st.kind == StepKind::kFixed) {
    *v = *s = K(0.0f);
    *c = K(1.0f);
    return;
  }
  const ChainValue& cv = values[st.value];
  *v = LoadDof(q, cv.dof);
  if (!cv.identity) *v = *v * K(cv.multiplier) + K(cv.offset);
  if (st.kind == StepKind::kRevolute) {
    SinCosR(*v, s, c);
  } else {
    *s = K(0.0f);
    *c = K(1.0f);
  }
}

// Every sphere and group centre of the program, in the base frame, for the
// configuration(s) q (the layout LoadDof reads), by a walk over the
// program: the scalar twin's way, and the kernels' for a program without a
// generated kernel (ChainRunFastest).
template <class Sink>
CHAIN_INLINE void ChainRun(const ChainProgram& prog, const float* q, Sink& sink) {
  for (const ChainPoint& p : prog.constant_points) sink.StoreConstant(p);
  ChainFrame frames[kMaxChainSteps];
  const ChainFrame base = ChainBaseFrame();
  const std::size_t n = prog.steps.size();
  // Joint values and their sines and cosines first: independent of each
  // other, so they pipeline, where the frames below form a chain.
  Real v[kMaxChainSteps], s[kMaxChainSteps], c[kMaxChainSteps];
  for (std::size_t i = 0; i < n; ++i) {
    ChainJointValue(prog.steps[i], prog.values.data(), q, &v[i], &s[i], &c[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const ChainStep& st = prog.steps[i];
    ChainStepFrame(st, st.parent < 0 ? base : frames[st.parent], v[i], s[i], c[i], &frames[i]);
    ChainEmitStep</*kStraight=*/false>(prog.points.data(), prog.rows.data(), st, frames[i], sink);
  }
}

// The generated kernels (robots/internal/chain_codegen.h).
#include "robots/internal/generated/panda59_fk.inc"
#include "robots/internal/generated/ur5_fk.inc"
#include "robots/internal/generated/panda50_fk.inc"
#include "robots/internal/generated/panda_covering_fk.inc"

// The program's generated kernel where it has one (ChainProgram::kernel:
// the same bits, without the walk), else ChainRun.
template <class Sink>
CHAIN_INLINE void ChainRunFastest(const ChainProgram& prog, const float* q, Sink& sink) {
  switch (prog.kernel) {
    case robots_internal::ChainKernel::kPanda59:
      ChainRunPanda59(q, sink);
      return;
    case robots_internal::ChainKernel::kUr5:
      ChainRunUr5(q, sink);
      return;
    case robots_internal::ChainKernel::kPanda50:
      ChainRunPanda50(q, sink);
      return;
    case robots_internal::ChainKernel::kPandaCovering:
      ChainRunPandaCovering(q, sink);
      return;
    case robots_internal::ChainKernel::kWalk:
      break;
  }
  ChainRun(prog, q, sink);
}

#undef CHAIN_LAMBDA_INLINE
#undef CHAIN_STRAIGHT_UNROLL
