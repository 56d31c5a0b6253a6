// Points on and inside a triangle mesh, for measuring how well a set of
// spheres covers it (robots/sphere_coverage_lib.h) and for building spheres
// that do (robots/spherize_lib.h).
//
//   std::vector<Point3d> on = SampleSurface(mesh, 10000, /*seed=*/1);  // area-weighted
//   const bool in = MeshContains(mesh, {0, 0, 0.1});                   // winding number >= 1/2
//   const double d = DistanceToSurface(mesh, p);                        // exact, to the triangles
//
// Sampling is deterministic for a seed (a 64-bit Mersenne twister mapped to
// [0, 1) by its top 53 bits, no library distribution). Inside means a
// generalised winding number of at least 1/2 (the sum of the solid angles of
// the triangles seen from the point, over 4 pi): exact parity for a closed
// mesh and a graceful answer for one with small holes. Several closed
// meshes merged into one count as their union.
#ifndef VAMRMP_GEOMETRY_MESH_SAMPLING_H_
#define VAMRMP_GEOMETRY_MESH_SAMPLING_H_

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "geometry/triangle_mesh.h"

namespace vamrmp {

// Uniform in [0, 1) from the top 53 bits of one draw (library independent).
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

// `n` points uniform over the surface (a triangle is chosen with
// probability proportional to its area, a point uniform in it). Empty for a
// mesh without area.
std::vector<Point3d> SampleSurface(const TriangleMesh& mesh, std::size_t n, uint64_t seed);

// The generalised winding number of the mesh around p (1 inside a closed
// outward mesh, 0 outside, 1/2 on the surface up to rounding).
double WindingNumber(const TriangleMesh& mesh, const Point3d& p);

// WindingNumber(mesh, p) >= 0.5, answered false at once outside the box.
bool MeshContains(const TriangleMesh& mesh, const std::array<Point3d, 2>& box, const Point3d& p);

// The distance from p to the nearest point of any triangle.
double DistanceToSurface(const TriangleMesh& mesh, const Point3d& p);

// A mesh in another frame: p' = R p + t for every vertex (R row-major).
TriangleMesh TransformMesh(const TriangleMesh& mesh, const double R[3][3], const double t[3]);

// `b` appended to `a` (indices shifted): the union of two closed meshes
// for MeshContains.
void AppendMesh(const TriangleMesh& b, TriangleMesh* a);

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_MESH_SAMPLING_H_
