#include "geometry/collision_scalar.h"

#include "geometry/overlap_internal.h"
#include "simd/width.h"

namespace vamrmp {

namespace oi = overlap_internal;

bool SphereOverlapsSpheresScalar(const Sphere& s, const SphereObstacles& o) {
  const Vector3& p = s.center;
  for (std::size_t i = 0; i < o.count; ++i) {
    if (oi::SphereSphere(p.x, p.y, p.z, s.radius, o.cx[i], o.cy[i], o.cz[i], o.radius[i])) {
      return true;
    }
  }
  return false;
}

bool SphereOverlapsCapsulesScalar(const Sphere& s, const CapsuleObstacles& o) {
  const Vector3& p = s.center;
  for (std::size_t i = 0; i < o.count; ++i) {
    const oi::PreparedCapsule c{
        {o.p0x[i], o.p0y[i], o.p0z[i]}, {o.dx[i], o.dy[i], o.dz[i]}, o.inv_length2[i], o.radius[i]};
    if (oi::SphereCapsule(p.x, p.y, p.z, s.radius, c)) return true;
  }
  return false;
}

bool SphereOverlapsCylindersScalar(const Sphere& s, const CylinderObstacles& o) {
  const Vector3& p = s.center;
  for (std::size_t i = 0; i < o.count; ++i) {
    const oi::PreparedCylinder c{
        {o.cx[i], o.cy[i], o.cz[i]}, {o.ux[i], o.uy[i], o.uz[i]}, o.half_length[i], o.radius[i]};
    if (oi::SphereCylinder(p.x, p.y, p.z, s.radius, c)) return true;
  }
  return false;
}

bool SphereOverlapsCuboidsScalar(const Sphere& s, const CuboidObstacles& o) {
  const Vector3& p = s.center;
  for (std::size_t i = 0; i < o.count; ++i) {
    Rotation3 R;
    for (int k = 0; k < 9; ++k) R.r[k / 3][k % 3] = o.rot[k][i];
    const Cuboid b{Pose(R, {o.tx[i], o.ty[i], o.tz[i]}), {o.hx[i], o.hy[i], o.hz[i]}};
    if (oi::SphereCuboid(p.x, p.y, p.z, s.radius, b)) return true;
  }
  return false;
}

bool SphereOverlapsEnvironmentScalar(const Sphere& s, const EnvironmentView& env) {
  return SphereOverlapsSpheresScalar(s, env.spheres) ||
         SphereOverlapsCapsulesScalar(s, env.capsules) ||
         SphereOverlapsCylindersScalar(s, env.cylinders) ||
         SphereOverlapsCuboidsScalar(s, env.cuboids);
}

namespace {

template <class F>
uint32_t LaneBits(const float* x, const float* y, const float* z, float radius, F overlaps) {
  uint32_t bits = 0;
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    if (overlaps(Sphere{{x[lane], y[lane], z[lane]}, radius})) bits |= 1u << lane;
  }
  return bits;
}

}  // namespace

uint32_t SphereLanesVsEnvironmentBitsScalar(const float* x, const float* y, const float* z,
                                            float radius, const EnvironmentView& env) {
  return LaneBits(x, y, z, radius,
                  [&](const Sphere& s) { return SphereOverlapsEnvironmentScalar(s, env); });
}
uint32_t SphereLanesVsSpheresBitsScalar(const float* x, const float* y, const float* z,
                                        float radius, const EnvironmentView& env) {
  return LaneBits(x, y, z, radius,
                  [&](const Sphere& s) { return SphereOverlapsSpheresScalar(s, env.spheres); });
}
uint32_t SphereLanesVsCapsulesBitsScalar(const float* x, const float* y, const float* z,
                                         float radius, const EnvironmentView& env) {
  return LaneBits(x, y, z, radius,
                  [&](const Sphere& s) { return SphereOverlapsCapsulesScalar(s, env.capsules); });
}
uint32_t SphereLanesVsCylindersBitsScalar(const float* x, const float* y, const float* z,
                                          float radius, const EnvironmentView& env) {
  return LaneBits(x, y, z, radius,
                  [&](const Sphere& s) { return SphereOverlapsCylindersScalar(s, env.cylinders); });
}
uint32_t SphereLanesVsCuboidsBitsScalar(const float* x, const float* y, const float* z,
                                        float radius, const EnvironmentView& env) {
  return LaneBits(x, y, z, radius,
                  [&](const Sphere& s) { return SphereOverlapsCuboidsScalar(s, env.cuboids); });
}

uint32_t SphereSetVsEnvironmentBitsScalar(const SphereSetLanes& set, const EnvironmentView& env) {
  uint32_t bits = 0;
  for (std::size_t s = 0; s < set.count; ++s) {
    const std::size_t k = s * kBatchWidth;
    bits |= SphereLanesVsEnvironmentBitsScalar(set.x + k, set.y + k, set.z + k, set.r[s], env);
  }
  return bits;
}

uint32_t SphereSetsOverlapBitsScalar(const SphereSetLanes& a, const SphereSetLanes& b) {
  uint32_t bits = 0;
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    for (std::size_t i = 0; i < a.count && !((bits >> lane) & 1u); ++i) {
      const std::size_t ka = i * kBatchWidth + lane;
      for (std::size_t j = 0; j < b.count; ++j) {
        const std::size_t kb = j * kBatchWidth + lane;
        if (oi::SphereSphere(a.x[ka], a.y[ka], a.z[ka], a.r[i], b.x[kb], b.y[kb], b.z[kb],
                             b.r[j])) {
          bits |= 1u << lane;
          break;
        }
      }
    }
  }
  return bits;
}

}  // namespace vamrmp
