// The 3D convex hull of a point set as a closed, outward-oriented triangle
// mesh (quickhull, exact predicates). Written for the few hundred to few thousand
// points of a robot link's sphere samples, not for huge clouds.
//
//   absl::StatusOr<TriangleMesh> hull = ConvexHull(points);
//   if (!hull.ok()) return hull.status();  // e.g. all points coplanar
//
// Robustness: the points are first rounded to a grid (pitch
// ConvexHullGridPitch, about 2^-31 of the largest |coordinate|: 0.5 nm at
// 1 m), and every decision (is a point above a face?) is then an exact
// integer predicate (orientation determinants in 128 bits). So the result is
// the exact convex hull of the rounded points: duplicate, collinear and
// coplanar points need no epsilon and cannot fold the surface. Each result
// vertex is a rounded input point, within sqrt(3)/2 pitch of that input.
//
// Guarantee: for every triangle (a, b, c) of the result, every rounded input
// point p has ((b - a) x (c - a)) . (p - a) <= 0 exactly. Exactly coplanar
// neighbours are kept as separate triangles (a flat region may hold a vertex
// in its middle); the mesh is closed (every edge in exactly two triangles,
// V - E + F = 2), outward oriented, and has no degenerate triangle.
//
// Deterministic: the same input in the same order gives the same output.
// Result vertices are the used points in increasing input order.
#ifndef VAMRMP_PRIMITIVES_BASELINES_CONVEX_HULL_H_
#define VAMRMP_PRIMITIVES_BASELINES_CONVEX_HULL_H_

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/triangle_mesh.h"

namespace vamrmp {

// The rounding grid pitch for points whose largest |coordinate| is
// `max_abs_coordinate` (> 0): the power of two 2^(e - 31) with
// max_abs_coordinate < 2^e, so rounded coordinates fit in 32 bits and the
// determinants in 128. Monotone: a larger bound never gives a smaller pitch.
double ConvexHullGridPitch(double max_abs_coordinate);

// kInvalidArgument if a coordinate is not finite or the rounded points span
// no volume (fewer than 4 points, or all on one point, line or plane; the
// message says which). kInternal only for a broken internal invariant (a
// bug).
absl::StatusOr<TriangleMesh> ConvexHull(absl::Span<const Point3d> points);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_CONVEX_HULL_H_
