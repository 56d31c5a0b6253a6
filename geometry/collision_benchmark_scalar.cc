#include "geometry/collision_benchmark_scalar.h"

#include "geometry/overlap_internal.h"
#include "simd/width.h"

namespace vamrmp {
namespace bench {

namespace oi = overlap_internal;

namespace {

bool Overlaps(float x, float y, float z, float r, const EnvironmentView& env) {
  const SphereObstacles& s = env.spheres;
  for (std::size_t i = 0; i < s.count; ++i) {
    if (oi::SphereSphere(x, y, z, r, s.cx[i], s.cy[i], s.cz[i], s.radius[i])) return true;
  }
  const CapsuleObstacles& c = env.capsules;
  for (std::size_t i = 0; i < c.count; ++i) {
    const oi::PreparedCapsule p{
        {c.p0x[i], c.p0y[i], c.p0z[i]}, {c.dx[i], c.dy[i], c.dz[i]}, c.inv_length2[i], c.radius[i]};
    if (oi::SphereCapsule(x, y, z, r, p)) return true;
  }
  const CylinderObstacles& y_ = env.cylinders;
  for (std::size_t i = 0; i < y_.count; ++i) {
    const oi::PreparedCylinder p{{y_.cx[i], y_.cy[i], y_.cz[i]},
                                 {y_.ux[i], y_.uy[i], y_.uz[i]},
                                 y_.half_length[i],
                                 y_.radius[i]};
    if (oi::SphereCylinder(x, y, z, r, p)) return true;
  }
  const CuboidObstacles& b = env.cuboids;
  for (std::size_t i = 0; i < b.count; ++i) {
    Rotation3 R;
    for (int k = 0; k < 9; ++k) R.r[k / 3][k % 3] = b.rot[k][i];
    const Cuboid box{Pose(R, {b.tx[i], b.ty[i], b.tz[i]}), {b.hx[i], b.hy[i], b.hz[i]}};
    if (oi::SphereCuboid(x, y, z, r, box)) return true;
  }
  return false;
}

}  // namespace

void SphereBatchesVsEnvironmentScalar(const float* x, const float* y, const float* z,
                                      std::size_t batches, float radius, const EnvironmentView& env,
                                      uint32_t* bits) {
  for (std::size_t b = 0; b < batches; ++b) {
    uint32_t out = 0;
    for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
      const std::size_t k = b * kBatchWidth + lane;
      if (Overlaps(x[k], y[k], z[k], radius, env)) out |= 1u << lane;
    }
    bits[b] = out;
  }
}

}  // namespace bench
}  // namespace vamrmp
