// Batched sphere-vs-obstacle and sphere-set-vs-sphere-set tests: lane i of a
// FloatBatch is configuration i. Re-included once per Highway target, like
// simd/batch-inl.h (include it after hwy/foreach_target.h, between
// HWY_BEFORE_NAMESPACE and HWY_AFTER_NAMESPACE):
//
//   using FB = vamrmp::HWY_NAMESPACE::FloatBatch<>;
//   const auto hit = SphereVsEnvironment(x, y, z, 0.05f, env_B.view());
//   if (hit.AnyTrue()) { ... }
//
// Every test is bit-identical, lane by lane, to the scalar reference
// (overlap_internal.h, used by overlap.h and collision_scalar.h) on every
// target: the same prepared obstacle values, the same float operations in
// the same order, no fused multiply-add. Products are routed through
// Rounded() so GCC cannot fuse them into an FMA even in a caller compiled
// with -ffp-contract=fast (GCC treats x86 vector intrinsics as ordinary
// arithmetic and would otherwise contract mul+add on AVX2 and AVX-512).
//
// Touching counts as overlapping. A lane whose query holds a NaN counts as
// overlapping (the kernels accumulate "provably apart", d2 > threshold, and
// report its complement), exactly like the scalar reference.
//
// Hot path: nothing is checked here. Callers pass a valid EnvironmentView
// (from Environment::view()) and a finite radius >= 0.

// Per-target include guard (Highway's idiom): toggled once per target.
#if defined(VAMRMP_GEOMETRY_COLLISION_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VAMRMP_GEOMETRY_COLLISION_INL_H_
#undef VAMRMP_GEOMETRY_COLLISION_INL_H_
#else
#define VAMRMP_GEOMETRY_COLLISION_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include "geometry/environment_view.h"
#include "geometry/sphere_set.h"
#include "hwy/highway.h"
#include "simd/batch-inl.h"
#include "simd/width.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace collision_internal {

// An empty asm statement that "modifies" v: the compiler must materialise
// the rounded product, so it cannot fuse it into a following add. Free at
// run time. Only targets with FMA need it.
template <class V>
HWY_INLINE V Rounded(V v) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  asm("" : "+v"(v.raw));  // "v": any of xmm/ymm/zmm 0-31
#elif HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
  asm("" : "+x"(v.raw));
#endif
  return v;
}

// a * b, rounded to float before anything else uses it.
template <std::size_t W>
HWY_INLINE FloatBatch<W> Mul(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Map(a, b, [](auto x, auto y) { return Rounded(hn::Mul(x, y)); });
}

// (a*a + b*b) + c*c, as overlap_internal::SquaredNorm3.
template <std::size_t W>
HWY_INLINE FloatBatch<W> SquaredNorm3(const FloatBatch<W>& a, const FloatBatch<W>& b,
                                      const FloatBatch<W>& c) {
  return (Mul(a, a) + Mul(b, b)) + Mul(c, c);
}

// (a.x*b.x + a.y*b.y) + a.z*b.z with b broadcast from three floats.
template <std::size_t W>
HWY_INLINE FloatBatch<W> Dot3(const FloatBatch<W>& ax, const FloatBatch<W>& ay,
                              const FloatBatch<W>& az, float bx, float by, float bz) {
  using FB = FloatBatch<W>;
  return (Mul(ax, FB::Broadcast(bx)) + Mul(ay, FB::Broadcast(by))) + Mul(az, FB::Broadcast(bz));
}

// e > 0 ? e : 0, as overlap_internal::PositivePart (NaN -> 0 on every target).
template <std::size_t W>
HWY_INLINE FloatBatch<W> PositivePart(const FloatBatch<W>& e) {
  const FloatBatch<W> zero = FloatBatch<W>::Zero();
  return Select(e > zero, e, zero);
}

// As overlap_internal::ClampUnit.
template <std::size_t W>
HWY_INLINE FloatBatch<W> ClampUnit(const FloatBatch<W>& t) {
  const FloatBatch<W> one = FloatBatch<W>::Broadcast(1.0f);
  const FloatBatch<W> pos = PositivePart(t);
  return Select(pos < one, pos, one);
}

// Lanes provably apart from obstacle i (d2 > threshold); their complement
// overlaps or touches it.
template <std::size_t W>
HWY_INLINE MaskBatch<W> ApartFromSphere(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                        const FloatBatch<W>& z, float radius,
                                        const SphereObstacles& o, std::size_t i) {
  using FB = FloatBatch<W>;
  const float rr = radius + o.radius[i];
  const FB d2 = SquaredNorm3(x - FB::Broadcast(o.cx[i]), y - FB::Broadcast(o.cy[i]),
                             z - FB::Broadcast(o.cz[i]));
  return d2 > FB::Broadcast(rr * rr);
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> ApartFromCapsule(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                         const FloatBatch<W>& z, float radius,
                                         const CapsuleObstacles& o, std::size_t i) {
  using FB = FloatBatch<W>;
  const FB vx = x - FB::Broadcast(o.p0x[i]);
  const FB vy = y - FB::Broadcast(o.p0y[i]);
  const FB vz = z - FB::Broadcast(o.p0z[i]);
  const FB dx = FB::Broadcast(o.dx[i]), dy = FB::Broadcast(o.dy[i]), dz = FB::Broadcast(o.dz[i]);
  const FB t =
      ClampUnit(Mul(Dot3(vx, vy, vz, o.dx[i], o.dy[i], o.dz[i]), FB::Broadcast(o.inv_length2[i])));
  const float rr = radius + o.radius[i];
  const FB d2 = SquaredNorm3(vx - Mul(t, dx), vy - Mul(t, dy), vz - Mul(t, dz));
  return d2 > FB::Broadcast(rr * rr);
}

// The last step of the cylinder test: from the distance |h| along the axis
// (from the centre) and rho across it.
template <std::size_t W>
HWY_INLINE MaskBatch<W> CylinderApart(const FloatBatch<W>& abs_h, const FloatBatch<W>& rho,
                                      const FloatBatch<W>& r2, const CylinderObstacles& o,
                                      std::size_t i) {
  using FB = FloatBatch<W>;
  const FB axial = PositivePart(abs_h - FB::Broadcast(o.half_length[i]));
  const FB radial = PositivePart(rho - FB::Broadcast(o.radius[i]));
  return Mul(axial, axial) + Mul(radial, radial) > r2;
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> ApartFromCylinder(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                          const FloatBatch<W>& z, const FloatBatch<W>& r2,
                                          const CylinderObstacles& o, std::size_t i) {
  using FB = FloatBatch<W>;
  const FB vx = x - FB::Broadcast(o.cx[i]);
  const FB vy = y - FB::Broadcast(o.cy[i]);
  const FB vz = z - FB::Broadcast(o.cz[i]);
  const FB ux = FB::Broadcast(o.ux[i]), uy = FB::Broadcast(o.uy[i]), uz = FB::Broadcast(o.uz[i]);
  const FB h = Dot3(vx, vy, vz, o.ux[i], o.uy[i], o.uz[i]);
  const FB rho = Sqrt(SquaredNorm3(vx - Mul(h, ux), vy - Mul(h, uy), vz - Mul(h, uz)));
  return CylinderApart(Abs(h), rho, r2, o, i);
}

// The last step of the box test: from the point's coordinates in the box
// frame C (their signs do not matter).
template <std::size_t W>
HWY_INLINE MaskBatch<W> CuboidApart(const FloatBatch<W>& qx, const FloatBatch<W>& qy,
                                    const FloatBatch<W>& qz, const FloatBatch<W>& r2,
                                    const CuboidObstacles& o, std::size_t i) {
  using FB = FloatBatch<W>;
  const FB ex = PositivePart(Abs(qx) - FB::Broadcast(o.hx[i]));
  const FB ey = PositivePart(Abs(qy) - FB::Broadcast(o.hy[i]));
  const FB ez = PositivePart(Abs(qz) - FB::Broadcast(o.hz[i]));
  return SquaredNorm3(ex, ey, ez) > r2;
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> ApartFromCuboid(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                        const FloatBatch<W>& z, const FloatBatch<W>& r2,
                                        const CuboidObstacles& o, std::size_t i) {
  using FB = FloatBatch<W>;
  const FB dx = x - FB::Broadcast(o.tx[i]);
  const FB dy = y - FB::Broadcast(o.ty[i]);
  const FB dz = z - FB::Broadcast(o.tz[i]);
  // Column j of R_WC (rot[j], rot[3 + j], rot[6 + j]) is axis j of C in W.
  const FB qx = Dot3(dx, dy, dz, o.rot[0][i], o.rot[3][i], o.rot[6][i]);
  const FB qy = Dot3(dx, dy, dz, o.rot[1][i], o.rot[4][i], o.rot[7][i]);
  const FB qz = Dot3(dx, dy, dz, o.rot[2][i], o.rot[5][i], o.rot[8][i]);
  return CuboidApart(qx, qy, qz, r2, o, i);
}

// The same tests for an axis-aligned cylinder (EnvironmentView's `axis`)
// and an upright cuboid (`upright`): the products with the zero entries of
// the axis or rotation are left out. Those products are +-0, which change a
// sum at most in the sign of a zero, and every such sum is then squared or
// passed through Abs, so the masks are the general tests' bit for bit
// (robots/collision_test checks it on obstacles that graze a sphere to a
// few ulps).
//
// Of a cylinder along axis kAxis (0, 1, 2 for x, y, z): the distance along
// it is |v_kAxis|, and across it the other two coordinates in their order
// (the general test's (w_x^2 + w_y^2) + w_z^2 with w_kAxis = 0).
template <int kAxis, std::size_t W>
HWY_INLINE void SplitAtAxis(const FloatBatch<W>& vx, const FloatBatch<W>& vy,
                            const FloatBatch<W>& vz, FloatBatch<W>& along, FloatBatch<W>& a,
                            FloatBatch<W>& b) {
  static_assert(kAxis >= 0 && kAxis < 3, "axis 0, 1 or 2");
  if constexpr (kAxis == 0) {
    along = vx, a = vy, b = vz;
  } else if constexpr (kAxis == 1) {
    along = vy, a = vx, b = vz;
  } else {
    along = vz, a = vx, b = vy;
  }
}

template <int kAxis, std::size_t W>
HWY_INLINE MaskBatch<W> ApartFromAlignedCylinder(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                                 const FloatBatch<W>& z, const FloatBatch<W>& r2,
                                                 const CylinderObstacles& o, std::size_t i) {
  using FB = FloatBatch<W>;
  FB along, a, b;
  SplitAtAxis<kAxis>(x - FB::Broadcast(o.cx[i]), y - FB::Broadcast(o.cy[i]),
                     z - FB::Broadcast(o.cz[i]), along, a, b);
  return CylinderApart(Abs(along), Sqrt(Mul(a, a) + Mul(b, b)), r2, o, i);
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> ApartFromUprightCuboid(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                               const FloatBatch<W>& z, const FloatBatch<W>& r2,
                                               const CuboidObstacles& o, std::size_t i) {
  using FB = FloatBatch<W>;
  const FB dx = x - FB::Broadcast(o.tx[i]);
  const FB dy = y - FB::Broadcast(o.ty[i]);
  const FB dz = z - FB::Broadcast(o.tz[i]);
  const FB qx = Mul(dx, FB::Broadcast(o.rot[0][i])) + Mul(dy, FB::Broadcast(o.rot[3][i]));
  const FB qy = Mul(dx, FB::Broadcast(o.rot[1][i])) + Mul(dy, FB::Broadcast(o.rot[4][i]));
  return CuboidApart(qx, qy, dz, r2, o, i);
}

// apart &= apart_from(i) for every obstacle; with kEarlyExit, returns true
// as soon as some lane is known to overlap.
template <bool kEarlyExit, std::size_t W, class F>
HWY_INLINE bool AccumulateApart(std::size_t count, MaskBatch<W>& apart, F apart_from) {
  for (std::size_t i = 0; i < count; ++i) {
    apart &= apart_from(i);
    if (kEarlyExit && !apart.AllTrue()) return true;
  }
  return false;
}

template <bool kEarlyExit, std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsEnvironmentT(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                             const FloatBatch<W>& z, float radius,
                                             const EnvironmentView& env) {
  using MB = MaskBatch<W>;
  MB apart = MB::All();
  // Exact mode still stops once every lane overlaps: the mask cannot change.
  // Checked between obstacle types only, so the collision-free common case
  // pays for no extra branches inside the loops.
  if (AccumulateApart<kEarlyExit>(env.spheres.count, apart, [&](std::size_t i) {
        return ApartFromSphere(x, y, z, radius, env.spheres, i);
      })) {
    return ~apart;
  }
  if (!kEarlyExit && apart.NoneTrue()) return MB::All();
  if (AccumulateApart<kEarlyExit>(env.capsules.count, apart, [&](std::size_t i) {
        return ApartFromCapsule(x, y, z, radius, env.capsules, i);
      })) {
    return ~apart;
  }
  if (!kEarlyExit && apart.NoneTrue()) return MB::All();
  const FloatBatch<W> r2 = FloatBatch<W>::Broadcast(radius * radius);
  if (AccumulateApart<kEarlyExit>(env.cylinders.count, apart, [&](std::size_t i) {
        return ApartFromCylinder(x, y, z, r2, env.cylinders, i);
      })) {
    return ~apart;
  }
  if (!kEarlyExit && apart.NoneTrue()) return MB::All();
  AccumulateApart<kEarlyExit>(env.cuboids.count, apart, [&](std::size_t i) {
    return ApartFromCuboid(x, y, z, r2, env.cuboids, i);
  });
  return ~apart;
}

}  // namespace collision_internal

// ---- One sphere per lane vs the obstacles ---------------------------------
// Lane i of the result is set iff the sphere (x_i, y_i, z_i, radius)
// overlaps or touches some obstacle of that type. Exact masks.

template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsSpheres(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                        const FloatBatch<W>& z, float radius,
                                        const SphereObstacles& spheres) {
  MaskBatch<W> apart = MaskBatch<W>::All();
  collision_internal::AccumulateApart<false>(spheres.count, apart, [&](std::size_t i) {
    return collision_internal::ApartFromSphere(x, y, z, radius, spheres, i);
  });
  return ~apart;
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsCapsules(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                         const FloatBatch<W>& z, float radius,
                                         const CapsuleObstacles& capsules) {
  MaskBatch<W> apart = MaskBatch<W>::All();
  collision_internal::AccumulateApart<false>(capsules.count, apart, [&](std::size_t i) {
    return collision_internal::ApartFromCapsule(x, y, z, radius, capsules, i);
  });
  return ~apart;
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsCylinders(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                          const FloatBatch<W>& z, float radius,
                                          const CylinderObstacles& cylinders) {
  const FloatBatch<W> r2 = FloatBatch<W>::Broadcast(radius * radius);
  MaskBatch<W> apart = MaskBatch<W>::All();
  collision_internal::AccumulateApart<false>(cylinders.count, apart, [&](std::size_t i) {
    return collision_internal::ApartFromCylinder(x, y, z, r2, cylinders, i);
  });
  return ~apart;
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsCuboids(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                        const FloatBatch<W>& z, float radius,
                                        const CuboidObstacles& cuboids) {
  const FloatBatch<W> r2 = FloatBatch<W>::Broadcast(radius * radius);
  MaskBatch<W> apart = MaskBatch<W>::All();
  collision_internal::AccumulateApart<false>(cuboids.count, apart, [&](std::size_t i) {
    return collision_internal::ApartFromCuboid(x, y, z, r2, cuboids, i);
  });
  return ~apart;
}

// The same, over the obstacles of that type in `env`.
template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsSpheres(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                        const FloatBatch<W>& z, float radius,
                                        const EnvironmentView& env) {
  return SphereVsSpheres(x, y, z, radius, env.spheres);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsCapsules(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                         const FloatBatch<W>& z, float radius,
                                         const EnvironmentView& env) {
  return SphereVsCapsules(x, y, z, radius, env.capsules);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsCylinders(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                          const FloatBatch<W>& z, float radius,
                                          const EnvironmentView& env) {
  return SphereVsCylinders(x, y, z, radius, env.cylinders);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsCuboids(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                        const FloatBatch<W>& z, float radius,
                                        const EnvironmentView& env) {
  return SphereVsCuboids(x, y, z, radius, env.cuboids);
}

// Lane i set iff the sphere (x_i, y_i, z_i, radius) overlaps or touches any
// obstacle of `env`. Exact. Obstacles are visited spheres, capsules,
// cylinders, cuboids; it returns early only once every lane overlaps.
template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsEnvironment(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                            const FloatBatch<W>& z, float radius,
                                            const EnvironmentView& env) {
  return collision_internal::SphereVsEnvironmentT<false>(x, y, z, radius, env);
}

// Early exit: stops after the first obstacle that some lane overlaps.
// Guarantee: the result is empty iff SphereVsEnvironment's is, and otherwise
// a non-empty subset of it (the lanes that overlap the obstacles visited so
// far). For "is any configuration in collision?" questions.
template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsEnvironmentEarlyExit(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                                     const FloatBatch<W>& z, float radius,
                                                     const EnvironmentView& env) {
  return collision_internal::SphereVsEnvironmentT<true>(x, y, z, radius, env);
}

template <std::size_t W>
HWY_INLINE MaskBatch<W> SphereVsEnvironment(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                            const FloatBatch<W>& z, float radius,
                                            const EnvironmentView& env, bool early_exit) {
  return early_exit ? SphereVsEnvironmentEarlyExit(x, y, z, radius, env)
                    : SphereVsEnvironment(x, y, z, radius, env);
}

// ---- Sphere sets ----------------------------------------------------------
// Lanes are the W configurations of SphereSetLanes (kBatchWidth, or the
// 2 x kBatchWidth of two batches checked in one pass, robots/collision_pair.cc).

// Lane i set iff some sphere of `set` overlaps some obstacle of `env` in
// configuration i. Early exit has the guarantee of
// SphereVsEnvironmentEarlyExit (empty iff the exact mask is empty, else a
// non-empty subset of it); the exact version stops once every lane is hit.
template <std::size_t W = kBatchWidth>
inline MaskBatch<W> SphereSetVsEnvironment(const SphereSetLanes& set, const EnvironmentView& env,
                                           bool early_exit) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  MB hit = MB::None();
  for (std::size_t s = 0; s < set.count; ++s) {
    const FB x = FB::Load(set.x + s * W);
    const FB y = FB::Load(set.y + s * W);
    const FB z = FB::Load(set.z + s * W);
    if (early_exit) {
      hit = SphereVsEnvironmentEarlyExit(x, y, z, set.r[s], env);
      if (hit.AnyTrue()) return hit;
    } else {
      hit |= SphereVsEnvironment(x, y, z, set.r[s], env);
      if (hit.AllTrue()) return hit;
    }
  }
  return hit;
}

// Lane i set iff some sphere of `a` overlaps or touches some sphere of `b`
// in configuration i. All pairs, row by row (sphere i of a against every
// sphere of b).
//
// early_exit = false: the exact mask (stops only once every lane is hit).
// early_exit = true: returns after the first row in which some lane
//   overlaps. Guarantee: the result is empty iff the exact mask is empty;
//   otherwise it is a non-empty subset of it (exactly the lanes that
//   overlap in the rows tested so far). Use the exact mask wherever lanes
//   are told apart (FindFirstConflict).
template <std::size_t W = kBatchWidth>
inline MaskBatch<W> SphereSetsOverlap(const SphereSetLanes& a, const SphereSetLanes& b,
                                      bool early_exit) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  MB apart = MB::All();
  for (std::size_t i = 0; i < a.count; ++i) {
    const FB ax = FB::Load(a.x + i * W);
    const FB ay = FB::Load(a.y + i * W);
    const FB az = FB::Load(a.z + i * W);
    const float ra = a.r[i];
    for (std::size_t j = 0; j < b.count; ++j) {
      const float rr = ra + b.r[j];
      const FB d2 = collision_internal::SquaredNorm3(
          ax - FB::Load(b.x + j * W), ay - FB::Load(b.y + j * W), az - FB::Load(b.z + j * W));
      apart &= d2 > FB::Broadcast(rr * rr);
    }
    if (early_exit ? !apart.AllTrue() : apart.NoneTrue()) break;
  }
  return ~apart;
}

// The exact mask: SphereSetsOverlap(a, b, /*early_exit=*/false).
template <std::size_t W = kBatchWidth>
inline MaskBatch<W> SphereSetsOverlapExact(const SphereSetLanes& a, const SphereSetLanes& b) {
  return SphereSetsOverlap<W>(a, b, /*early_exit=*/false);
}

}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
