// A read-only, plain-old-data view of an Environment's obstacles, in
// structure-of-arrays form, for the SIMD kernels (collision-inl.h).
//
// Field k of obstacle i is `view.<type>.<field>[i]`. The arrays hold the
// shapes already prepared for the kernels (unit axes, reciprocal lengths, a
// bounding box per obstacle), so a kernel broadcasts a few floats per
// obstacle and never divides.
//
//   const EnvironmentView view = env.view();  // valid while env is unchanged
//   for (std::size_t i = 0; i < view.cylinders.count; ++i) use(view.cylinders.radius[i]);
#ifndef VAMRMP_GEOMETRY_ENVIRONMENT_VIEW_H_
#define VAMRMP_GEOMETRY_ENVIRONMENT_VIEW_H_

#include <cstddef>
#include <cstdint>

namespace vamrmp {

// Margin of ObstacleBoxes: far above the float rounding of the boxes (of
// obstacles and of what is tested against them) at coordinates of a few
// metres, so a box test that says "apart" is never wrong.
inline constexpr float kObstacleBoxMargin = 1e-5f;

// Per obstacle of a type, an axis-aligned box that holds it with
// kObstacleBoxMargin to spare: [lo[k][i], hi[k][i]] along axis k (x, y, z).
// Computed once when the obstacle is added, for culling in the kernels.
struct ObstacleBoxes {
  const float* lo[3];
  const float* hi[3];
};

struct SphereObstacles {
  const float* cx;  // centre
  const float* cy;
  const float* cz;
  const float* radius;
  std::size_t count;
  ObstacleBoxes box;
};

// Segment p0 + t d, t in [0, 1]. inv_length2 = 1 / |d|^2 (0 if p0 == p1).
struct CapsuleObstacles {
  const float* p0x;
  const float* p0y;
  const float* p0z;
  const float* dx;
  const float* dy;
  const float* dz;
  const float* inv_length2;
  const float* radius;
  std::size_t count;
  ObstacleBoxes box;
};

// Centre c (midpoint of p0 and p1), unit axis u, caps at c +- half_length u.
struct CylinderObstacles {
  const float* cx;
  const float* cy;
  const float* cz;
  const float* ux;
  const float* uy;
  const float* uz;
  const float* half_length;
  const float* radius;
  std::size_t count;
  ObstacleBoxes box;
  // k in 0..2 iff the axis is exactly +-e_k (its other two entries exactly
  // 0), else kNoAlignedAxis: the kernels then drop the products with the
  // zero entries (geometry/collision-inl.h).
  const uint8_t* axis;
};

// CylinderObstacles::axis of a cylinder not along a coordinate axis.
inline constexpr uint8_t kNoAlignedAxis = 3;

// Pose X_WC of the box frame C: rotation r[i][j] (row i, column j of R_WC)
// is `rot[3 * i + j]`; translation t. Half extents hx, hy, hz in C.
struct CuboidObstacles {
  const float* rot[9];
  const float* tx;
  const float* ty;
  const float* tz;
  const float* hx;
  const float* hy;
  const float* hz;
  std::size_t count;
  ObstacleBoxes box;
  // 1 iff the box turns about z only: the third row and column of R_WC are
  // exactly (0, 0, 1) (as a quaternion (0, 0, z, w) gives them).
  const uint8_t* upright;
};

struct EnvironmentView {
  SphereObstacles spheres;
  CapsuleObstacles capsules;
  CylinderObstacles cylinders;
  CuboidObstacles cuboids;

  std::size_t size() const {
    return spheres.count + capsules.count + cylinders.count + cuboids.count;
  }
  bool empty() const { return size() == 0; }
};

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_ENVIRONMENT_VIEW_H_
