// Independent checks of a TriangleMesh for the tests: written from the
// definitions (edges, planes, volumes), sharing no code with the hull.
//
//   EXPECT_TRUE(CheckClosedOriented(mesh).ok());
//   EXPECT_TRUE(CheckConvex(mesh, 1e-9).ok());
#ifndef VAMRMP_PRIMITIVES_BASELINES_MESH_CHECKS_H_
#define VAMRMP_PRIMITIVES_BASELINES_MESH_CHECKS_H_

#include <vector>

#include "absl/status/status.h"
#include "primitives/baselines/triangle_mesh.h"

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

// OK iff every vertex is at most `tolerance` above every triangle's plane,
// and every triangle's normal points away from the vertex centroid.
absl::Status CheckConvex(const TriangleMesh& mesh, double tolerance);

// The signed volume (positive for an outward mesh).
double SignedVolume(const TriangleMesh& mesh);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_MESH_CHECKS_H_
