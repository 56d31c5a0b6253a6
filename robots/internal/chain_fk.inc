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
// and after robots/internal/chain_program.h. A Sink has
//   void Store(const ChainPoint& p, const Real& x, const Real& y, const Real& z)
//   void StoreConstant(const ChainPoint& p)   // p.x, p.y, p.z in the base frame

// Axis a of a frame is ax[a][0..2] (base-frame components), o its origin.
struct ChainFrame {
  Real ax[3][3];
  Real o[3];
};

// k_a * x + k_b * y for constants k_a, k_b, with the zero terms dropped and
// +-1 factors applied as a copy or a negation.
inline Real ChainScaled(float k, const Real& x) {
  if (k == 1.0f) return x;
  if (k == -1.0f) return -x;
  return K(k) * x;
}
inline Real ChainLin2(float ka, const Real& x, float kb, const Real& y) {
  if (ka == 0.0f && kb == 0.0f) return K(0.0f);
  if (kb == 0.0f) return ChainScaled(ka, x);
  if (ka == 0.0f) return ChainScaled(kb, y);
  return K(ka) * x + K(kb) * y;
}

// sum_k A[k][j] P_k[c] with the zero terms dropped.
inline Real ChainCombine(const ChainFrame& P, const float (&A)[3][3], int j, int c) {
  Real acc = K(0.0f);
  bool any = false;
  for (int k = 0; k < 3; ++k) {
    const float a = A[k][j];
    if (a == 0.0f) continue;
    if (!any) {
      acc = ChainScaled(a, P.ax[k][c]);
      any = true;
    } else if (a == 1.0f) {
      acc = acc + P.ax[k][c];
    } else if (a == -1.0f) {
      acc = acc - P.ax[k][c];
    } else {
      acc = acc + K(a) * P.ax[k][c];
    }
  }
  return acc;
}

// The points of class kClass of one step: o + x ax_0 + y ax_1 + z ax_2 with
// the class's zero coordinates dropped.
template <int kClass, class Sink>
inline void ChainEmit(const ChainFrame& F, const ChainPoint* p, const ChainPoint* end, Sink& sink) {
  for (; p != end; ++p) {
    Real v[3];
    for (int c = 0; c < 3; ++c) {
      Real acc = F.o[c];
      if constexpr ((kClass & 1) != 0) acc = acc + K(p->x) * F.ax[0][c];
      if constexpr ((kClass & 2) != 0) acc = acc + K(p->y) * F.ax[1][c];
      if constexpr ((kClass & 4) != 0) acc = acc + K(p->z) * F.ax[2][c];
      v[c] = acc;
    }
    sink.Store(*p, v[0], v[1], v[2]);
  }
}

template <class Sink>
inline void ChainEmitStep(const ChainProgram& prog, const ChainStep& st, const ChainFrame& F,
                          Sink& sink) {
  const ChainPoint* pts = prog.points.data();
  const uint32_t* b = st.point_begin;
  ChainEmit<0>(F, pts + b[0], pts + b[1], sink);
  ChainEmit<1>(F, pts + b[1], pts + b[2], sink);
  ChainEmit<2>(F, pts + b[2], pts + b[3], sink);
  ChainEmit<3>(F, pts + b[3], pts + b[4], sink);
  ChainEmit<4>(F, pts + b[4], pts + b[5], sink);
  ChainEmit<5>(F, pts + b[5], pts + b[6], sink);
  ChainEmit<6>(F, pts + b[6], pts + b[7], sink);
  ChainEmit<7>(F, pts + b[7], pts + b[8], sink);
}

// One step's frame from its parent's. `base` = the parent is the base frame
// (the identity), so the step's constants are the frame's entries before
// the joint moves it.
inline void ChainStepFrame(const ChainStep& st, const ChainFrame* parent, const Real& v,
                           const Real& s, const Real& c, ChainFrame* F) {
  if (parent == nullptr) {
    for (int k = 0; k < 3; ++k) F->o[k] = K(st.t[k]);
    if (st.kind == StepKind::kRevolute) {
      for (int k = 0; k < 3; ++k) {
        // Axis j of B = A's column j; ax0 = c B0 + s B1, ax1 = c B1 - s B0.
        F->ax[0][k] = ChainLin2(st.A[k][0], c, st.A[k][1], s);
        F->ax[1][k] = ChainLin2(st.A[k][1], c, -st.A[k][0], s);
        F->ax[2][k] = K(st.A[k][2]);
      }
    } else {
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) F->ax[j][k] = K(st.A[k][j]);
      }
      if (st.kind == StepKind::kPrismatic) {
        for (int k = 0; k < 3; ++k) {
          if (st.A[k][2] != 0.0f) F->o[k] = F->o[k] + ChainScaled(st.A[k][2], v);
        }
      }
    }
    return;
  }
  const ChainFrame& P = *parent;
  for (int k = 0; k < 3; ++k) {
    Real acc = P.o[k];
    for (int a = 0; a < 3; ++a) {
      if (st.t[a] != 0.0f) acc = acc + K(st.t[a]) * P.ax[a][k];
    }
    F->o[k] = acc;
  }
  if (st.kind == StepKind::kRevolute) {
    for (int k = 0; k < 3; ++k) {
      const Real b0 = ChainCombine(P, st.A, 0, k);
      const Real b1 = ChainCombine(P, st.A, 1, k);
      F->ax[0][k] = c * b0 + s * b1;
      F->ax[1][k] = c * b1 - s * b0;
      F->ax[2][k] = ChainCombine(P, st.A, 2, k);
    }
    return;
  }
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k) F->ax[j][k] = ChainCombine(P, st.A, j, k);
  }
  if (st.kind == StepKind::kPrismatic) {
    for (int k = 0; k < 3; ++k) F->o[k] = F->o[k] + v * F->ax[2][k];
  }
}

// Every sphere and group centre of the program, in the base frame, for the
// configuration(s) q (the layout LoadDof reads).
template <class Sink>
inline void ChainRun(const ChainProgram& prog, const float* q, Sink& sink) {
  for (const ChainPoint& p : prog.constant_points) sink.StoreConstant(p);
  ChainFrame frames[kMaxChainSteps];
  const std::size_t n = prog.steps.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ChainStep& st = prog.steps[i];
    Real v = K(0.0f), s = K(0.0f), c = K(1.0f);
    if (st.kind != StepKind::kFixed) {
      const ChainValue& cv = prog.values[st.value];
      v = LoadDof(q, cv.dof);
      if (!cv.identity) v = v * K(cv.multiplier) + K(cv.offset);
      if (st.kind == StepKind::kRevolute) SinCosR(v, &s, &c);
    }
    ChainStepFrame(st, st.parent < 0 ? nullptr : &frames[st.parent], v, s, c, &frames[i]);
    ChainEmitStep(prog, st, frames[i], sink);
  }
}
