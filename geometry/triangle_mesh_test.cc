#include "geometry/triangle_mesh.h"

#include <cmath>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

// The corner tetrahedron conv{0, a e_x, b e_y, c e_z}, outward: volume
// abc / 6; area ab/2 + bc/2 + ca/2 + |(a, b, c) dual| / 2, where the slanted
// face's doubled area is sqrt((bc)^2 + (ca)^2 + (ab)^2).
TriangleMesh CornerTetrahedron(double a, double b, double c) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {a, 0, 0}, {0, b, 0}, {0, 0, c}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(TriangleMeshTest, TetrahedronMeasures) {
  const double a = 1.5, b = 0.5, c = 2;
  const TriangleMesh m = CornerTetrahedron(a, b, c);
  EXPECT_NEAR(SignedVolume(m), a * b * c / 6, 1e-15);
  const double slanted = 0.5 * std::sqrt(b * c * b * c + c * a * c * a + a * b * a * b);
  EXPECT_NEAR(SurfaceArea(m), (a * b + b * c + c * a) / 2 + slanted, 1e-15);
  const auto [lo, hi] = BoundingBox(m);
  EXPECT_EQ(lo, (Point3d{0, 0, 0}));
  EXPECT_EQ(hi, (Point3d{a, b, c}));

  // Turned inside out, the volume changes sign and the area does not.
  TriangleMesh inverted = m;
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(SignedVolume(inverted), -a * b * c / 6, 1e-15);
  EXPECT_NEAR(SurfaceArea(inverted), SurfaceArea(m), 1e-15);

  // The volume does not depend on where the origin is.
  TriangleMesh moved = m;
  for (Point3d& p : moved.vertices) p = {p.x + 3, p.y - 7, p.z + 0.25};
  EXPECT_NEAR(SignedVolume(moved), a * b * c / 6, 1e-12);
}

TEST(TriangleMeshTest, EmptyMesh) {
  const TriangleMesh empty;
  EXPECT_EQ(SurfaceArea(empty), 0);
  EXPECT_EQ(SignedVolume(empty), 0);
  EXPECT_EQ(BoundingBox(empty)[0], (Point3d{0, 0, 0}));
}

}  // namespace
}  // namespace vamrmp
