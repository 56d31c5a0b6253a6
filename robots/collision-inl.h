// Per-target robot collision kernels with hierarchical culling: whole-robot
// bounding sphere per lane (robot pairs, and per obstacle for the
// environment), then group bounding spheres, then
// the group's spheres (geometry/collision-inl.h does the sphere tests).
//
// Include inside a Highway per-target section; dispatched entry points are
// in robots/collision.h.
//
//   const MaskBatch<> hit = hn::RobotVsEnvironmentKernel(layout, spheres_B, env_B, false);
//
// Culling never changes an answer: every sphere lies inside its group bound
// with a margin (kGroupBoundPad of robots/robot_loader.h), and every group
// bound inside the lane bound, so a lane whose bounds are apart has no overlapping spheres there.
// The masks are therefore those of the brute-force tests, bit for bit
// (collision_test.cc checks this against the scalar brute force on every
// target). Centres must be finite (the API boundary checks configurations).
//
// early_exit = false: exact per-lane masks (for FindFirstConflict).
// early_exit = true: empty iff the exact mask is empty, otherwise a non-empty
// subset of it.

#if defined(VAMRMP_ROBOTS_COLLISION_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VAMRMP_ROBOTS_COLLISION_INL_H_
#undef VAMRMP_ROBOTS_COLLISION_INL_H_
#else
#define VAMRMP_ROBOTS_COLLISION_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include "geometry/collision-inl.h"
#include "geometry/environment_view.h"
#include "geometry/sphere_set.h"
#include "hwy/highway.h"
#include "robots/kinematics-inl.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"
#include "simd/batch-inl.h"
#include "simd/width.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace robots_collision_internal {

using FB = FloatBatch<kBatchWidth>;
using MB = MaskBatch<kBatchWidth>;

// Lanes where two spheres (centres a, b; radii ra, rb per lane) are provably
// apart. Only a culling test, so its rounding need not match the reference:
// the bounds' margins absorb it.
HWY_INLINE MB Apart(const FB& ax, const FB& ay, const FB& az, const FB& bx, const FB& by,
                    const FB& bz, const FB& rr) {
  const FB dx = ax - bx, dy = ay - by, dz = az - bz;
  return MulAdd(dx, dx, MulAdd(dy, dy, dz * dz)) > rr * rr;
}

HWY_INLINE SphereSetLanes GroupSpheres(const RobotLayout& L, const SphereBatch& s, std::size_t g) {
  return s.Spheres(L, L.group_begin[g], L.group_begin[g + 1]);
}

HWY_INLINE bool Done(const MB& hit, bool early_exit) {
  return early_exit ? hit.AnyTrue() : hit.AllTrue();
}

}  // namespace robots_collision_internal

// Self-collision over the model's group pairs.
HWY_INLINE MaskBatch<kBatchWidth> SelfCollisionKernel(const RobotLayout& L, const SphereBatch& s,
                                                      bool early_exit) {
  namespace rci = robots_collision_internal;
  using FB = rci::FB;
  rci::MB hit = rci::MB::None();
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
    const std::size_t oa = a * kBatchWidth, ob = b * kBatchWidth;
    const rci::MB apart =
        rci::Apart(FB::Load(s.gx() + oa), FB::Load(s.gy() + oa), FB::Load(s.gz() + oa),
                   FB::Load(s.gx() + ob), FB::Load(s.gy() + ob), FB::Load(s.gz() + ob),
                   FB::Broadcast(L.group_radius[a] + L.group_radius[b]));
    if (apart.AllTrue()) continue;
    hit |= SphereSetsOverlap(rci::GroupSpheres(L, s, a), rci::GroupSpheres(L, s, b), early_exit);
    if (rci::Done(hit, early_exit)) return hit;
  }
  return hit;
}

namespace robots_collision_internal {

// One obstacle of a type, as a view of count 1 (pointers offset to it), so
// geometry's typed kernels test a group's spheres against just the
// obstacles its bound touches.
HWY_INLINE SphereObstacles One(const SphereObstacles& o, std::size_t i) {
  return {o.cx + i, o.cy + i, o.cz + i, o.radius + i, 1};
}
HWY_INLINE CapsuleObstacles One(const CapsuleObstacles& o, std::size_t i) {
  return {o.p0x + i, o.p0y + i,         o.p0z + i,    o.dx + i, o.dy + i,
          o.dz + i,  o.inv_length2 + i, o.radius + i, 1};
}
HWY_INLINE CylinderObstacles One(const CylinderObstacles& o, std::size_t i) {
  return {o.cx + i, o.cy + i,          o.cz + i,     o.ux + i, o.uy + i,
          o.uz + i, o.half_length + i, o.radius + i, 1};
}
HWY_INLINE CuboidObstacles One(const CuboidObstacles& o, std::size_t i) {
  CuboidObstacles r;
  for (int k = 0; k < 9; ++k) r.rot[k] = o.rot[k] + i;
  r.tx = o.tx + i;
  r.ty = o.ty + i;
  r.tz = o.tz + i;
  r.hx = o.hx + i;
  r.hy = o.hy + i;
  r.hz = o.hz + i;
  r.count = 1;
  return r;
}

HWY_INLINE MB Overlaps(const FB& x, const FB& y, const FB& z, float r, const SphereObstacles& o) {
  return SphereVsSpheres(x, y, z, r, o);
}
HWY_INLINE MB Overlaps(const FB& x, const FB& y, const FB& z, float r, const CapsuleObstacles& o) {
  return SphereVsCapsules(x, y, z, r, o);
}
HWY_INLINE MB Overlaps(const FB& x, const FB& y, const FB& z, float r, const CylinderObstacles& o) {
  return SphereVsCylinders(x, y, z, r, o);
}
HWY_INLINE MB Overlaps(const FB& x, const FB& y, const FB& z, float r, const CuboidObstacles& o) {
  return SphereVsCuboids(x, y, z, r, o);
}

// Obstacle by obstacle: skipped if no lane's whole-robot bound (centre c,
// radius the largest of the lanes') touches it; else every group bound
// against it, and the members of the groups whose bound some lane touches.
// Returns true when done.
template <class Obstacles>
HWY_INLINE bool AccumulateObstacles(const RobotLayout& L, const SphereBatch& s, const FB* c,
                                    float bound_radius, const Obstacles& all, bool early_exit,
                                    MB& hit) {
  for (std::size_t i = 0; i < all.count; ++i) {
    const Obstacles one = One(all, i);
    if (Overlaps(c[0], c[1], c[2], bound_radius, one).NoneTrue()) continue;
    for (std::size_t g = 0; g < L.num_groups; ++g) {
      const std::size_t o = g * kBatchWidth;
      if (Overlaps(FB::Load(s.gx() + o), FB::Load(s.gy() + o), FB::Load(s.gz() + o),
                   L.group_radius[g], one)
              .NoneTrue()) {
        continue;
      }
      for (uint32_t k = L.group_begin[g]; k < L.group_begin[g + 1]; ++k) {
        const std::size_t ok = k * kBatchWidth;
        hit |= Overlaps(FB::Load(s.x() + ok), FB::Load(s.y() + ok), FB::Load(s.z() + ok),
                        L.sphere_radius[k], one);
        if (early_exit && hit.AnyTrue()) return true;
      }
      if (hit.AllTrue()) return true;
    }
  }
  return false;
}

}  // namespace robots_collision_internal

// The robot's spheres (base frame) against an environment expressed in the
// same base frame. Obstacle by obstacle, so a group whose bound touches one
// post tests its spheres against that post only.
HWY_INLINE MaskBatch<kBatchWidth> EnvironmentCollisionKernel(const RobotLayout& L,
                                                             const SphereBatch& s,
                                                             const EnvironmentView& env,
                                                             bool early_exit) {
  namespace rci = robots_collision_internal;
  rci::MB hit = rci::MB::None();
  if (env.empty()) return hit;
  rci::FB c[3], r;
  if (L.num_groups > 1) {
    LaneBound(L, s.gx(), s.gy(), s.gz(), c, &r);
  } else {  // the group bound is the lane bound
    c[0] = rci::FB::Load(s.gx());
    c[1] = rci::FB::Load(s.gy());
    c[2] = rci::FB::Load(s.gz());
    r = rci::FB::Broadcast(L.group_radius[0]);
  }
  const float rmax = ReduceMax(r);
  if (rci::AccumulateObstacles(L, s, c, rmax, env.spheres, early_exit, hit) ||
      rci::AccumulateObstacles(L, s, c, rmax, env.capsules, early_exit, hit) ||
      rci::AccumulateObstacles(L, s, c, rmax, env.cylinders, early_exit, hit)) {
    return hit;
  }
  rci::AccumulateObstacles(L, s, c, rmax, env.cuboids, early_exit, hit);
  return hit;
}

// Two robots, both in the world frame (after SpheresToWorld, which also
// fills the lane bounds).
HWY_INLINE MaskBatch<kBatchWidth> RobotRobotCollisionKernel(const RobotLayout& La,
                                                            const SphereBatch& a,
                                                            const RobotLayout& Lb,
                                                            const SphereBatch& b, bool early_exit) {
  namespace rci = robots_collision_internal;
  using FB = rci::FB;
  rci::MB hit = rci::MB::None();
  const FB bbx = FB::Load(b.bx()), bby = FB::Load(b.by()), bbz = FB::Load(b.bz());
  const FB bbr = FB::Load(b.br());
  if (rci::Apart(FB::Load(a.bx()), FB::Load(a.by()), FB::Load(a.bz()), bbx, bby, bbz,
                 FB::Load(a.br()) + bbr)
          .AllTrue()) {
    return hit;
  }
  for (std::size_t ga = 0; ga < La.num_groups; ++ga) {
    const std::size_t oa = ga * kBatchWidth;
    const FB ax = FB::Load(a.gx() + oa), ay = FB::Load(a.gy() + oa), az = FB::Load(a.gz() + oa);
    const FB ar = FB::Broadcast(La.group_radius[ga]);
    if (rci::Apart(ax, ay, az, bbx, bby, bbz, ar + bbr).AllTrue()) continue;
    for (std::size_t gb = 0; gb < Lb.num_groups; ++gb) {
      const std::size_t ob = gb * kBatchWidth;
      if (rci::Apart(ax, ay, az, FB::Load(b.gx() + ob), FB::Load(b.gy() + ob),
                     FB::Load(b.gz() + ob), ar + FB::Broadcast(Lb.group_radius[gb]))
              .AllTrue()) {
        continue;
      }
      hit |=
          SphereSetsOverlap(rci::GroupSpheres(La, a, ga), rci::GroupSpheres(Lb, b, gb), early_exit);
      if (rci::Done(hit, early_exit)) return hit;
    }
  }
  return hit;
}

}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
