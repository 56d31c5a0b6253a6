// The float operations every sphere-vs-shape test performs, in one place.
//
// The scalar tests (overlap.cc, collision_scalar.cc) and the SIMD kernels
// (collision-inl.h) must agree bit for bit, also on exactly touching cases.
// So both use the precomputed forms below (made once, at Add time) and the
// same operations in the same order, with no fused multiply-add: FMA exists
// on AVX2 but not on SSE4 or the portable targets, and mixing would flip
// touching cases between targets. The .cc files that include this header are
// compiled with -ffp-contract=off so GCC does not fuse `a * b + c` itself.
//
//   const overlap_internal::PreparedCylinder c = overlap_internal::Prepare(cylinder);
//   bool hit = overlap_internal::SphereCylinder(x, y, z, r, c);
#ifndef VAMRMP_GEOMETRY_OVERLAP_INTERNAL_H_
#define VAMRMP_GEOMETRY_OVERLAP_INTERNAL_H_

#include <cfloat>
#include <cmath>

#include "geometry/shapes.h"

namespace vamrmp {
namespace overlap_internal {

// Segment p0 + t d, t in [0, 1]; inv_length2 = 1 / |d|^2, or 0 for a
// degenerate capsule (then t = 0 and it is a sphere at p0).
struct PreparedCapsule {
  Vector3 p0, d;
  float inv_length2;
  float radius;
};

// Axis through `center` along the unit vector `axis`, caps at
// +-half_length along it.
struct PreparedCylinder {
  Vector3 center, axis;
  float half_length;
  float radius;
};

inline PreparedCapsule Prepare(const Capsule& c) {
  const Vector3 d = c.p1 - c.p0;
  const float length2 = d.SquaredNorm();
  // Below FLT_MIN the reciprocal may overflow to inf; such a capsule is a
  // sphere for every practical purpose.
  return {c.p0, d, length2 >= FLT_MIN ? 1.0f / length2 : 0.0f, c.radius};
}

// Requires Validate(c).ok() (a nonzero axis).
inline PreparedCylinder Prepare(const Cylinder& c) {
  const Vector3 d = c.p1 - c.p0;
  const float length = d.Norm();
  return {
      0.5f * (c.p0 + c.p1), {d.x / length, d.y / length, d.z / length}, 0.5f * length, c.radius};
}

// (a*a + b*b) + c*c: the summation order the kernels use.
inline float SquaredNorm3(float a, float b, float c) { return (a * a + b * b) + c * c; }

// max(e, 0) and clamp(t, 0, 1) by comparison and select, so NaN maps to 0
// the same way on every target (SIMD Min/Max differ there).
inline float PositivePart(float e) { return e > 0.0f ? e : 0.0f; }
inline float ClampUnit(float t) {
  t = t > 0.0f ? t : 0.0f;
  return t < 1.0f ? t : 1.0f;
}

// Overlap iff NOT (squared distance > squared threshold): touching counts
// as overlapping, and a NaN anywhere counts as overlapping too (a broken
// configuration is never reported free). The kernels accumulate the same
// "apart" comparison.
inline bool Apart(float d2, float threshold2) { return d2 > threshold2; }

inline bool SphereSphere(float x, float y, float z, float r, float cx, float cy, float cz,
                         float radius) {
  const float rr = r + radius;
  return !Apart(SquaredNorm3(x - cx, y - cy, z - cz), rr * rr);
}

inline bool SphereCapsule(float x, float y, float z, float r, const PreparedCapsule& c) {
  const float vx = x - c.p0.x, vy = y - c.p0.y, vz = z - c.p0.z;
  float t = ((vx * c.d.x + vy * c.d.y) + vz * c.d.z) * c.inv_length2;
  t = ClampUnit(t);
  const float rr = r + c.radius;
  return !Apart(SquaredNorm3(vx - t * c.d.x, vy - t * c.d.y, vz - t * c.d.z), rr * rr);
}

// Distance to the solid cylinder from its axial excess (beyond a cap) and
// radial excess (beyond the side): a cap, the side or a rim circle is closest.
inline bool SphereCylinder(float x, float y, float z, float r, const PreparedCylinder& c) {
  const float vx = x - c.center.x, vy = y - c.center.y, vz = z - c.center.z;
  const float h = (vx * c.axis.x + vy * c.axis.y) + vz * c.axis.z;
  // The radial vector itself, not |v|^2 - h^2, which cancels badly near the axis.
  const float rho =
      std::sqrt(SquaredNorm3(vx - h * c.axis.x, vy - h * c.axis.y, vz - h * c.axis.z));
  const float axial = PositivePart(std::fabs(h) - c.half_length);
  const float radial = PositivePart(rho - c.radius);
  return !Apart(axial * axial + radial * radial, r * r);
}

// The sphere centre is taken into the box frame C with R_WC^T (rows of
// R^T = columns of R), then clamped per axis.
inline bool SphereCuboid(float x, float y, float z, float r, const Cuboid& b) {
  const Rotation3& R = b.X_WC.rotation();
  const Vector3& p = b.X_WC.translation();
  const float dx = x - p.x, dy = y - p.y, dz = z - p.z;
  const float qx = (R.r[0][0] * dx + R.r[1][0] * dy) + R.r[2][0] * dz;
  const float qy = (R.r[0][1] * dx + R.r[1][1] * dy) + R.r[2][1] * dz;
  const float qz = (R.r[0][2] * dx + R.r[1][2] * dy) + R.r[2][2] * dz;
  const float ex = PositivePart(std::fabs(qx) - b.half_extents.x);
  const float ey = PositivePart(std::fabs(qy) - b.half_extents.y);
  const float ez = PositivePart(std::fabs(qz) - b.half_extents.z);
  return !Apart(SquaredNorm3(ex, ey, ez), r * r);
}

}  // namespace overlap_internal
}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_OVERLAP_INTERNAL_H_
