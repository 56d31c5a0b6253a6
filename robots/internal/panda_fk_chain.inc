// The Panda FK transform chain, written once for the SIMD kernel and its
// scalar reference so both perform the same float operations in the same
// order (they then agree bit for bit, given the same sin/cos and the same
// MulAdd fusion).
//
// Textual include, no include guard and no #includes of its own: it is
// included inside a namespace that provides
//   Real                 a float lane type (FloatBatch<W> or float)
//   Real K(float)        a broadcast constant
//   MulAdd(a, b, c)      a * b + c          NegMulAdd(a, b, c)   c - a * b
//   +, -, *, unary -     on Real
// once per Highway target (robots/kinematics-inl.h), where the surrounding
// HWY_BEFORE_NAMESPACE gives the code the target's attributes, and once per
// rounding mode in the scalar reference (robots/reference.cc). It needs
// robots/internal/panda_spheres.h and <utility> to be included before.
//
// Frames follow panda_spheres.h: ax[a][c] is component c (base frame) of axis
// a of a link frame, o its origin. Frames 0 and 1 are never materialised: their
// spheres are constants (link 1 only spins about its own axis z1 = z0).

struct PandaFrame {
  Real ax[3][3];
  Real o[3];
};

// Bits of a frame's entries known to be exactly zero: bit 3a+c for ax[a][c],
// bit 9+c for o[c]. Emit skips their terms (no dead multiplies).
template <uint32_t kZero, int kBit>
constexpr bool PandaNonZero() {
  return ((kZero >> kBit) & 1u) == 0;
}

// Coordinate c (base frame) of a point p given in a frame: o + sum_a p_a ax_a
// with every term dropped whose constant or frame entry is zero.
template <uint32_t kZero, int kC, bool kGroup, std::size_t kI>
inline Real PandaPointCoord(const PandaFrame& f) {
  constexpr panda_internal::LocalSphere s =
      kGroup ? panda_internal::kGroupBounds[kI] : panda_internal::kSpheres[kI];
  constexpr float p0 = s.x, p1 = s.y, p2 = s.z;
  constexpr bool to = PandaNonZero<kZero, 9 + kC>();
  constexpr bool t0 = p0 != 0.0f && PandaNonZero<kZero, 0 + kC>();
  constexpr bool t1 = p1 != 0.0f && PandaNonZero<kZero, 3 + kC>();
  constexpr bool t2 = p2 != 0.0f && PandaNonZero<kZero, 6 + kC>();
  Real acc;
  if constexpr (to) acc = f.o[kC];
  if constexpr (t0) {
    if constexpr (to) {
      acc = MulAdd(K(p0), f.ax[0][kC], acc);
    } else {
      acc = K(p0) * f.ax[0][kC];
    }
  }
  if constexpr (t1) {
    if constexpr (to || t0) {
      acc = MulAdd(K(p1), f.ax[1][kC], acc);
    } else {
      acc = K(p1) * f.ax[1][kC];
    }
  }
  if constexpr (t2) {
    if constexpr (to || t0 || t1) {
      acc = MulAdd(K(p2), f.ax[2][kC], acc);
    } else {
      acc = K(p2) * f.ax[2][kC];
    }
  }
  if constexpr (!(to || t0 || t1 || t2)) acc = K(0.0f);
  return acc;
}

// Emits every sphere (kGroup = false) or group bound (true) of frame kFrame.
template <int kFrame, uint32_t kZero, bool kGroup, class Sink, std::size_t... kI>
inline void PandaEmitFrame(const PandaFrame& f, Sink& sink, std::index_sequence<kI...>) {
  auto one = [&](auto index) {
    constexpr std::size_t i = decltype(index)::value;
    constexpr panda_internal::LocalSphere s =
        kGroup ? panda_internal::kGroupBounds[i] : panda_internal::kSpheres[i];
    if constexpr (s.frame == kFrame) {
      const Real x = PandaPointCoord<kZero, 0, kGroup, i>(f);
      const Real y = PandaPointCoord<kZero, 1, kGroup, i>(f);
      const Real z = PandaPointCoord<kZero, 2, kGroup, i>(f);
      if constexpr (kGroup) {
        sink.Group(i, x, y, z);
      } else {
        sink.Sphere(i, x, y, z);
      }
    }
  };
  (one(std::integral_constant<std::size_t, kI>()), ...);
}

template <int kFrame, uint32_t kZero, class Sink>
inline void PandaEmit(const PandaFrame& f, Sink& sink) {
  PandaEmitFrame<kFrame, kZero, false>(f, sink,
                                       std::make_index_sequence<panda_internal::kNumSpheres>());
  PandaEmitFrame<kFrame, kZero, true>(f, sink,
                                      std::make_index_sequence<panda_internal::kNumGroups>());
}

// Frames 0 and 1: constants. A link-1 point (x, y, z) is
// (x c1 - y s1, x s1 + y c1, 0.333 + z); the model keeps link-1 spheres on
// the axis (x = y = 0), so they do not depend on q1 at all.
template <bool kGroup, class Sink, std::size_t... kI>
inline void PandaEmitConstant(Sink& sink, std::index_sequence<kI...>) {
  auto one = [&](auto index) {
    constexpr std::size_t i = decltype(index)::value;
    constexpr panda_internal::LocalSphere s =
        kGroup ? panda_internal::kGroupBounds[i] : panda_internal::kSpheres[i];
    if constexpr (s.frame == 0 || s.frame == 1) {
      static_assert(s.frame == 0 || (s.x == 0.0f && s.y == 0.0f),
                    "link-1 spheres must lie on the joint-1 axis");
      constexpr float z = s.frame == 0 ? s.z : panda_internal::kDh[0].d + s.z;
      if constexpr (kGroup) {
        sink.Group(i, K(s.x), K(s.y), K(z));
      } else {
        sink.Sphere(i, K(s.x), K(s.y), K(z));
      }
    }
  };
  (one(std::integral_constant<std::size_t, kI>()), ...);
}

// Next frame for alpha = +pi/2: R = Rx(pi/2) Rz(q), columns (c, 0, s),
// (-s, 0, c), (0, -1, 0); origin offset (a, -d, 0) in the previous frame.
template <int kJoint>
inline void PandaJointPlus(const PandaFrame& f, const Real& c, const Real& s, PandaFrame* n) {
  constexpr float a = panda_internal::kDh[kJoint].a, d = panda_internal::kDh[kJoint].d;
  for (int k = 0; k < 3; ++k) {
    n->ax[0][k] = MulAdd(s, f.ax[2][k], c * f.ax[0][k]);
    n->ax[1][k] = NegMulAdd(s, f.ax[0][k], c * f.ax[2][k]);
    n->ax[2][k] = -f.ax[1][k];
    Real o = f.o[k];
    if constexpr (a != 0.0f) o = MulAdd(K(a), f.ax[0][k], o);
    if constexpr (d != 0.0f) o = NegMulAdd(K(d), f.ax[1][k], o);
    n->o[k] = o;
  }
}

// alpha = -pi/2: columns (c, 0, -s), (-s, 0, -c), (0, 1, 0); offset (a, d, 0).
// nc = -c, so the second axis -(s x + c z) is a multiply and one fused op.
template <int kJoint>
inline void PandaJointMinus(const PandaFrame& f, const Real& c, const Real& nc, const Real& s,
                            PandaFrame* n) {
  constexpr float a = panda_internal::kDh[kJoint].a, d = panda_internal::kDh[kJoint].d;
  for (int k = 0; k < 3; ++k) {
    n->ax[0][k] = NegMulAdd(s, f.ax[2][k], c * f.ax[0][k]);
    n->ax[1][k] = NegMulAdd(s, f.ax[0][k], nc * f.ax[2][k]);
    n->ax[2][k] = f.ax[1][k];
    Real o = f.o[k];
    if constexpr (a != 0.0f) o = MulAdd(K(a), f.ax[0][k], o);
    if constexpr (d != 0.0f) o = MulAdd(K(d), f.ax[1][k], o);
    n->o[k] = o;
  }
}

// The whole chain: c[j], s[j] are cos and sin of joint j (0-based). Calls
// sink.Sphere(i, x, y, z) for every sphere and sink.Group(g, x, y, z) for
// every group bound, in the base frame. `frames`, if not null, receives
// frames 2..8 (index f), e.g. for the end-effector pose.
template <class Sink>
inline void PandaChain(const Real* c, const Real* s, Sink& sink, PandaFrame* frames = nullptr) {
  PandaEmitConstant<false>(sink, std::make_index_sequence<panda_internal::kNumSpheres>());
  PandaEmitConstant<true>(sink, std::make_index_sequence<panda_internal::kNumGroups>());

  // Frame 2 from frame 1 (x1 = (c1, s1, 0), y1 = (-s1, c1, 0), z1 = e_z),
  // alpha = -pi/2, a = d = 0: x2 = c2 x1 - s2 z1, y2 = -s2 x1 - c2 z1, z2 = y1.
  const Real c2c1 = c[1] * c[0], c2s1 = c[1] * s[0];
  const Real s2c1 = s[1] * c[0], s2s1 = s[1] * s[0];
  PandaFrame f2;
  f2.ax[0][0] = c2c1;
  f2.ax[0][1] = c2s1;
  f2.ax[0][2] = -s[1];
  f2.ax[1][0] = -s2c1;
  f2.ax[1][1] = -s2s1;
  f2.ax[1][2] = -c[1];
  f2.ax[2][0] = -s[0];
  f2.ax[2][1] = c[0];
  f2.o[2] = K(panda_internal::kDh[0].d);
  // z2 has no z component; o2 = (0, 0, 0.333).
  constexpr uint32_t kZero2 = (1u << 8) | (1u << 9) | (1u << 10);
  f2.ax[2][2] = K(0.0f);
  f2.o[0] = K(0.0f);
  f2.o[1] = K(0.0f);
  PandaEmit<2, kZero2>(f2, sink);

  // Frame 3, alpha = +pi/2, d = 0.316: x3 = c3 x2 + s3 z2, y3 = c3 z2 - s3 x2,
  // z3 = -y2 = (s2 c1, s2 s1, c2), o3 = o2 - d y2 = o2 + d z3.
  PandaFrame f3;
  {
    constexpr float d3 = panda_internal::kDh[2].d;
    f3.ax[0][0] = MulAdd(s[2], f2.ax[2][0], c[2] * c2c1);
    f3.ax[0][1] = MulAdd(s[2], f2.ax[2][1], c[2] * c2s1);
    f3.ax[0][2] = c[2] * f2.ax[0][2];
    f3.ax[1][0] = NegMulAdd(s[2], c2c1, c[2] * f2.ax[2][0]);
    f3.ax[1][1] = NegMulAdd(s[2], c2s1, c[2] * f2.ax[2][1]);
    f3.ax[1][2] = -(s[2] * f2.ax[0][2]);
    f3.ax[2][0] = s2c1;
    f3.ax[2][1] = s2s1;
    f3.ax[2][2] = c[1];
    f3.o[0] = K(d3) * s2c1;
    f3.o[1] = K(d3) * s2s1;
    f3.o[2] = MulAdd(K(d3), c[1], f2.o[2]);
  }
  PandaEmit<3, 0, Sink>(f3, sink);

  PandaFrame f4, f5, f6, f7, f8;
  PandaJointPlus<3>(f3, c[3], s[3], &f4);
  PandaEmit<4, 0>(f4, sink);
  const Real nc5 = -c[4];
  PandaJointMinus<4>(f4, c[4], nc5, s[4], &f5);
  PandaEmit<5, 0>(f5, sink);
  PandaJointPlus<5>(f5, c[5], s[5], &f6);
  PandaEmit<6, 0>(f6, sink);
  PandaJointPlus<6>(f6, c[6], s[6], &f7);
  PandaEmit<7, 0>(f7, sink);

  // Frame 8: x8 = k (x7 - y7), y8 = k (x7 + y7), z8 = z7, origin o7, with
  // k = cos(pi/4): the flange frame rotated by -pi/4 about z7.
  const Real k = K(panda_internal::kSqrtHalf);
  for (int i = 0; i < 3; ++i) {
    f8.ax[0][i] = k * (f7.ax[0][i] - f7.ax[1][i]);
    f8.ax[1][i] = k * (f7.ax[0][i] + f7.ax[1][i]);
    f8.ax[2][i] = f7.ax[2][i];
    f8.o[i] = f7.o[i];
  }
  PandaEmit<8, 0>(f8, sink);

  if (frames != nullptr) {
    frames[2] = f2;
    frames[3] = f3;
    frames[4] = f4;
    frames[5] = f5;
    frames[6] = f6;
    frames[7] = f7;
    frames[8] = f8;
  }
}
