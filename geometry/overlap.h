// Scalar sphere-vs-shape overlap tests: the reference the SIMD kernels of
// collision-inl.h are tested against, bit for bit.
//
//   const Sphere s{{0.5f, 0, 1}, 0.05f};
//   if (SphereCylinderOverlap(s, post)) { ... }
//
// Touching counts as overlapping (a distance equal to the sum of radii
// collides). Shapes must be valid (Validate(shape).ok(), see shapes.h); the
// tests check nothing themselves, and an invalid shape gives an unspecified
// answer. A NaN in the query sphere counts as overlapping (conservative: a
// broken configuration is never reported collision-free).
//
// Results are exact functions of the float inputs, independent of the target
// and of the caller's compiler flags: these are out of line, compiled with
// -ffp-contract=off, and perform the same operations as the kernels.
#ifndef VAMRMP_GEOMETRY_OVERLAP_H_
#define VAMRMP_GEOMETRY_OVERLAP_H_

#include "geometry/shapes.h"

namespace vamrmp {

bool SphereSphereOverlap(const Sphere& a, const Sphere& b);
bool SphereCapsuleOverlap(const Sphere& s, const Capsule& c);
bool SphereCylinderOverlap(const Sphere& s, const Cylinder& c);
bool SphereCuboidOverlap(const Sphere& s, const Cuboid& c);

// The same tests by overload, for generic code.
inline bool Overlap(const Sphere& s, const Sphere& o) { return SphereSphereOverlap(s, o); }
inline bool Overlap(const Sphere& s, const Capsule& o) { return SphereCapsuleOverlap(s, o); }
inline bool Overlap(const Sphere& s, const Cylinder& o) { return SphereCylinderOverlap(s, o); }
inline bool Overlap(const Sphere& s, const Cuboid& o) { return SphereCuboidOverlap(s, o); }

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_OVERLAP_H_
