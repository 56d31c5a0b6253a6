// Primitive shapes in float, as plain structs, and their validation.
//
// Shapes are aggregates so they can be written inline; whoever accepts them
// from outside (an Environment, a scenario file) validates them once:
//
//   const Cylinder post{{0.45f, 0.45f, 0.0f}, {0.45f, 0.45f, 1.8f}, 0.025f};
//   if (absl::Status s = Validate(post); !s.ok()) return s;
//   env.AddCylinder(post).IgnoreError();  // AddCylinder validates too
//
// Error convention (project-wide): fallible validation and construction
// return absl::Status / absl::StatusOr with kInvalidArgument and a message
// that names the shape, the field and the bad value. Nothing here throws.
//
// What is valid, and why:
//   - Every coordinate and radius is finite; radii and half extents are >= 0
//     (radius 0 is a point or a segment: harmless and sometimes useful).
//   - A capsule may have p0 == p1: it is then a sphere, and the overlap tests
//     handle it without a division by zero.
//   - A cylinder must have p0 != p1: a flat cylinder has no axis direction,
//     so "flat caps" would be undefined. Use a cuboid for a disc-like plate.
//   - A cuboid's rotation must be orthonormal with determinant +1 within
//     kRotationTolerance (float poses composed from several rotations drift
//     by a few 1e-7; anything beyond 1e-4 is a bug upstream, not rounding).
#ifndef VAMRMP_GEOMETRY_SHAPES_H_
#define VAMRMP_GEOMETRY_SHAPES_H_

#include "absl/status/status.h"
#include "geometry/pose.h"

namespace vamrmp {

// Solid ball: all points within `radius` of `center`.
struct Sphere {
  Vector3 center;
  float radius = 0;
};

// Solid capsule: all points within `radius` of the segment p0-p1.
struct Capsule {
  Vector3 p0, p1;
  float radius = 0;
};

// Solid finite cylinder with flat caps: the axis is the segment p0-p1 (any
// direction), the caps are the discs of `radius` through p0 and p1
// perpendicular to it.
struct Cylinder {
  Vector3 p0, p1;
  float radius = 0;
};

// Solid oriented box: in its own frame C it is
// |x| <= half_extents.x, |y| <= half_extents.y, |z| <= half_extents.z;
// X_WC places it in the frame W the environment is expressed in.
struct Cuboid {
  Pose X_WC;
  Vector3 half_extents;
};

// Largest |R^T R - I| entry (and |det R - 1|) accepted as a rotation.
inline constexpr float kRotationTolerance = 1e-4f;

absl::Status Validate(const Sphere& sphere);
absl::Status Validate(const Capsule& capsule);
absl::Status Validate(const Cylinder& cylinder);
absl::Status Validate(const Cuboid& cuboid);

// OK iff every entry is finite and the rotation is proper and orthonormal
// within kRotationTolerance. `what` names the pose in the message.
absl::Status ValidateRigidPose(const Pose& pose, const char* what = "pose");

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_SHAPES_H_
