// A triangle mesh that encloses a set of spheres: the convex hull of
// slightly inflated geodesic spheres, for the FCL baseline's per-link meshes
// (the FCL side then collides a mesh that contains the sphere model, so it
// never misses a collision the spheres would report).
//
//   const std::vector<Sphere> link3 = {{{0, 0, -0.1f}, 0.06f}, {{0, 0, -0.06f}, 0.06f}};
//   absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(link3, /*resolution=*/1);
//   if (!mesh.ok()) return mesh.status();
//
// Construction: each sphere (c, r) is sampled at the vertices u_j of a unit
// geodesic sphere (an icosahedron whose triangles are split in 4,
// `resolution` times, new vertices pushed onto the sphere) placed at radius
//   R = (r + margin) / cos(theta_max),
// where cos(theta_max) is the smallest distance from the centre to the plane
// of a geodesic triangle (SphereHullCosThetaMax). Those triangles cover every
// direction, so conv{c + R u_j} contains the ball of radius r + margin; the
// hull of all samples contains every such polytope. The hull rounds its
// points to a grid of about 2^-31 of the coordinates' magnitude (exact
// predicates, see convex_hull.h); `margin`, 4 grid pitches (~2e-9 of the
// magnitude: 2 nm for a link within 1 m of its frame), outgrows that
// rounding, so the containment is strict. It is also checked on the result
// before returning.
//
// Tightness: every mesh vertex is a (rounded) sample, at
// R - r = (1 / cos(theta_max) - 1) r + margin / cos(theta_max) (+ rounding)
// from its sphere's surface.
//
// | resolution | samples per sphere | 1 / cos(theta_max) | excess for r = 0.06 m |
// |------------|--------------------|--------------------|-----------------------|
// | 0          | 12                 | 1.2584             | 15.5 mm               |
// | 1          | 42                 | 1.0705             | 4.2 mm                |
// | 2          | 162                | 1.0181             | 1.1 mm                |
// | 3          | 642                | 1.0045             | 0.27 mm               |
// | 4          | 2562               | 1.0011             | 0.07 mm               |
//
// Triangles in the result for Panda-like links (sphere_hull_mesh_test,
// TriangleCounts, prints them); a single sphere gives 20 * 4^resolution:
//
// | link                                | res 0 | res 1 | res 2 | res 3 | res 4 |
// |-------------------------------------|-------|-------|-------|-------|-------|
// | 4 spheres r 0.06 in a line, 5 cm    | 30    | 104   | 384   | 1408  | 5418  |
// | 4 spheres r 0.06-0.08, elbow        | 44    | 124   | 414   | 1446  | 5456  |
// | 6 spheres r 0.04-0.07, zig-zag      | 48    | 130   | 406   | 1460  | 5474  |
//
// Resolution 1 or 2 (about 100-400 triangles, 4 mm or 1 mm of excess at
// r = 0.06 m) is the sensible range for the FCL baseline.
//
// Deterministic: same spheres in the same order give the same mesh.
#ifndef VAMRMP_PRIMITIVES_BASELINES_SPHERE_HULL_MESH_H_
#define VAMRMP_PRIMITIVES_BASELINES_SPHERE_HULL_MESH_H_

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/shapes.h"
#include "geometry/triangle_mesh.h"

namespace vamrmp {

// Resolutions 0..kMaxSphereHullResolution are accepted; above it the sample
// count (10 * 4^res + 2 per sphere) only slows the hull for sub-0.1 mm gains.
inline constexpr int kMaxSphereHullResolution = 4;

// Points sampled per sphere: 10 * 4^resolution + 2. Precondition: resolution
// in [0, kMaxSphereHullResolution].
int SphereHullSamplesPerSphere(int resolution);

// The smallest distance from the origin to the plane of a triangle of the
// unit geodesic sphere of `resolution`: the sample radius is
// (r + margin) / SphereHullCosThetaMax(resolution). Same precondition.
double SphereHullCosThetaMax(int resolution);

// The enclosing hull mesh of `spheres`, in their frame. kInvalidArgument
// (naming the index and value) for an empty span, a resolution outside
// [0, kMaxSphereHullResolution], a non-finite centre or a radius that is not
// positive and finite. Radius 0 is valid for a geometry::Sphere, but a hull
// of points alone can be flat, and no link has a sphere of radius 0.
absl::StatusOr<TriangleMesh> SphereHullMesh(absl::Span<const Sphere> spheres, int resolution);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_SPHERE_HULL_MESH_H_
