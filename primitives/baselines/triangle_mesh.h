// A closed triangle mesh in double precision: the geometry the FCL baseline
// collides (FCL's BVHModel takes doubles, so no rounding sits between the
// mesh we verify and the mesh FCL sees).
//
//   TriangleMesh mesh = SphereHullMesh(link_spheres, 1).value();
//   for (const auto& [a, b, c] : mesh.triangles) { ... mesh.vertices[a] ... }
//
// Convention: triangles index `vertices`, and each is counter-clockwise seen
// from outside, so (b - a) x (c - a) points out of the solid.
#ifndef VAMRMP_PRIMITIVES_BASELINES_TRIANGLE_MESH_H_
#define VAMRMP_PRIMITIVES_BASELINES_TRIANGLE_MESH_H_

#include <array>
#include <vector>

namespace vamrmp {

struct Point3d {
  double x = 0, y = 0, z = 0;
};

struct TriangleMesh {
  std::vector<Point3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_TRIANGLE_MESH_H_
