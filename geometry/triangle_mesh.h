// A triangle mesh in double precision: the geometry the FCL baseline collides
// (FCL's BVHModel takes doubles, so no rounding sits between the mesh we load
// and check and the mesh FCL sees).
//
//   absl::StatusOr<TriangleMesh> mesh = LoadMesh("link3.stl");   // mesh_loader.h
//   for (const auto& [a, b, c] : mesh->triangles) { ... mesh->vertices[a] ... }
//   const double volume = SignedVolume(*mesh);
//
// Convention: triangles index `vertices`, and for a closed mesh each is
// counter-clockwise seen from outside, so (b - a) x (c - a) points out of the
// solid (as STL, OBJ and DAE files store them).
#ifndef VAMRMP_GEOMETRY_TRIANGLE_MESH_H_
#define VAMRMP_GEOMETRY_TRIANGLE_MESH_H_

#include <array>
#include <cstddef>
#include <vector>

namespace vamrmp {

struct Point3d {
  double x = 0, y = 0, z = 0;

  friend bool operator==(const Point3d& a, const Point3d& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
};

struct TriangleMesh {
  std::vector<Point3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// (b - a) x (c - a) of triangle t = (a, b, c): its outward normal (for a
// closed, outward mesh), twice its area long.
Point3d TriangleNormal(const TriangleMesh& mesh, std::size_t t);

// The sum of the triangles' areas.
double SurfaceArea(const TriangleMesh& mesh);

// The volume enclosed by a closed mesh, positive when its triangles face
// outward (the divergence theorem over the triangles; meaningless for an open
// mesh).
double SignedVolume(const TriangleMesh& mesh);

// The axis-aligned box of the vertices: {min, max}. Both are (0, 0, 0) for a
// mesh without vertices.
std::array<Point3d, 2> BoundingBox(const TriangleMesh& mesh);

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_TRIANGLE_MESH_H_
