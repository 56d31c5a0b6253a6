// Independent checks of a TriangleMesh for the tests, written from the
// definitions (edges, planes), and a box mesh to test with.
//
//   const TriangleMesh box = BoxMesh({0.05, 0.08, 0.12});
//   EXPECT_TRUE(CheckClosedOriented(mesh).ok());
#ifndef VAMRMP_GEOMETRY_MESH_CHECKS_H_
#define VAMRMP_GEOMETRY_MESH_CHECKS_H_

#include <vector>

#include "absl/status/status.h"
#include "geometry/triangle_mesh.h"

namespace vamrmp {

// n . p - d is the signed distance of p (positive outside).
struct FacePlane {
  Point3d n;
  double d = 0;
};

// Planes of the triangles, n = normalize((b - a) x (c - a)), d = n . a.
std::vector<FacePlane> FacePlanes(const TriangleMesh& mesh);

double SignedDistance(const FacePlane& plane, const Point3d& p);

// OK iff indices are in range, every vertex is used, no triangle repeats a
// vertex, every directed edge occurs exactly once and its reverse exactly
// once (closed, consistently oriented 2-manifold), V - E + F = 2, and the
// enclosed signed volume is positive (outward orientation).
absl::Status CheckClosedOriented(const TriangleMesh& mesh);

// The box [-h, h] (per axis) as 12 outward triangles on its 8 corners.
TriangleMesh BoxMesh(const Point3d& half_extents);

// A closed outward capsule along z: the points within `radius` of the
// segment z in [-half_length, half_length], as `segments` vertices around
// (on the circle of that radius) at `bands` + 1 evenly spaced cylinder rings
// (z = -half_length + k * 2 half_length / bands) and segments / 4 latitude
// rings per hemispherical cap plus its pole; segments >= 8, bands >= 1.
TriangleMesh CapsuleMesh(double radius, double half_length, int segments, int bands);

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_MESH_CHECKS_H_
