#include "geometry/mesh_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "geometry/mesh_checks.h"
#include "geometry/triangle_mesh.h"

namespace vamrmp {
namespace {

const std::string kTestdata = "geometry/testdata/";

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TEST_TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/" + name;
}

// The unit cube [0, 1]^3's 12 outward triangles, corner by corner.
std::vector<std::array<Point3d, 3>> CubeTriangles() {
  const TriangleMesh box = BoxMesh({0.5, 0.5, 0.5});
  std::vector<std::array<Point3d, 3>> t;
  for (const auto& [a, b, c] : box.triangles) {
    std::array<Point3d, 3> corners = {box.vertices[a], box.vertices[b], box.vertices[c]};
    for (Point3d& p : corners) p = {p.x + 0.5, p.y + 0.5, p.z + 0.5};
    t.push_back(corners);
  }
  return t;
}

// A binary STL: 80-byte header, triangle count, then per triangle a normal
// and three corners as float32 and a 2-byte attribute.
void WriteBinaryStl(const std::string& path, const std::vector<std::array<Point3d, 3>>& triangles,
                    std::size_t truncate_to = 0) {
  std::string bytes(80, ' ');
  const uint32_t n = static_cast<uint32_t>(triangles.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : triangles) {
    float values[12] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      values[3 + 3 * c] = static_cast<float>(t[c].x);
      values[4 + 3 * c] = static_cast<float>(t[c].y);
      values[5 + 3 * c] = static_cast<float>(t[c].z);
    }
    bytes.append(reinterpret_cast<const char*>(values), sizeof(values));
    bytes.append(2, '\0');
  }
  if (truncate_to > 0) bytes.resize(truncate_to);
  std::ofstream(path, std::ios::binary) << bytes;
}

std::vector<Point3d> SortedVertices(const TriangleMesh& mesh) {
  std::vector<Point3d> v = mesh.vertices;
  std::sort(v.begin(), v.end(), [](const Point3d& a, const Point3d& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  return v;
}

// The 8 corners of the box [lo, lo + size], sorted as SortedVertices.
std::vector<Point3d> BoxCorners(const Point3d& lo, const Point3d& size) {
  std::vector<Point3d> v;
  for (int k = 0; k < 8; ++k) {
    v.push_back({lo.x + ((k >> 2) & 1) * size.x, lo.y + ((k >> 1) & 1) * size.y,
                 lo.z + (k & 1) * size.z});
  }
  return v;
}

void ExpectUnitCube(const TriangleMesh& mesh, const Point3d& lo = {0, 0, 0}) {
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(SortedVertices(mesh), BoxCorners(lo, {1, 1, 1}));
  EXPECT_NEAR(SurfaceArea(mesh), 6.0, 1e-12);
  EXPECT_NEAR(SignedVolume(mesh), 1.0, 1e-12);
  EXPECT_TRUE(CheckClosedOriented(mesh).ok()) << CheckClosedOriented(mesh);
}

TEST(MeshLoaderTest, AsciiStlCube) {
  const absl::StatusOr<TriangleMesh> mesh = LoadMesh(kTestdata + "cube.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  ExpectUnitCube(*mesh);
}

TEST(MeshLoaderTest, BinaryStlCubeMovedAndScaled) {
  std::vector<std::array<Point3d, 3>> moved = CubeTriangles();
  for (auto& t : moved) {
    for (Point3d& p : t) p = {p.x + 0.25, p.y - 0.5, p.z + 2};
  }
  const std::string path = TempPath("moved_cube.stl");
  WriteBinaryStl(path, moved);
  const absl::StatusOr<TriangleMesh> mesh = LoadMesh(path);
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  ExpectUnitCube(*mesh, {0.25, -0.5, 2});

  // Scale per axis, one of them mirroring: the triangles are turned back
  // outward (positive volume), the box is 2 x 3 x 1.
  const absl::StatusOr<TriangleMesh> scaled = LoadMesh(path, {2, 3, -1});
  ASSERT_TRUE(scaled.ok()) << scaled.status();
  EXPECT_EQ(SortedVertices(*scaled), BoxCorners({0.5, -1.5, -3}, {2, 3, 1}));
  EXPECT_NEAR(SignedVolume(*scaled), 6.0, 1e-12);
  EXPECT_NEAR(SurfaceArea(*scaled), 2 * (2 * 3 + 2 * 1 + 3 * 1), 1e-12);
  EXPECT_TRUE(CheckClosedOriented(*scaled).ok()) << CheckClosedOriented(*scaled);
}

TEST(MeshLoaderTest, ObjQuadsAreSplit) {
  const absl::StatusOr<TriangleMesh> mesh = LoadMesh(kTestdata + "cube.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  ExpectUnitCube(*mesh);
}

TEST(MeshLoaderTest, DaeNodeTransformAndUnitAreApplied) {
  const absl::StatusOr<TriangleMesh> mesh = LoadMesh(kTestdata + "cube.dae");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  // Side 2 at 0.5 m per unit, node at (2, 4, 6) units, no Z-up -> Y-up turn.
  ASSERT_EQ(mesh->vertices.size(), 8u);
  const std::vector<Point3d> got = SortedVertices(*mesh);
  const std::vector<Point3d> want = BoxCorners({0.5, 1.5, 2.5}, {1, 1, 1});
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(got[k].x, want[k].x, 1e-6) << k;
    EXPECT_NEAR(got[k].y, want[k].y, 1e-6) << k;
    EXPECT_NEAR(got[k].z, want[k].z, 1e-6) << k;
  }
  EXPECT_NEAR(SignedVolume(*mesh), 1.0, 1e-5);
}

TEST(MeshLoaderTest, ErrorsNameTheFile) {
  const std::string missing = kTestdata + "no_such_mesh.stl";
  EXPECT_EQ(LoadMesh(missing).status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(LoadMesh(missing).status().message().find(missing), std::string::npos);

  EXPECT_EQ(LoadMesh("geometry/testdata").status().code(), absl::StatusCode::kNotFound);

  const std::string malformed = kTestdata + "malformed.stl";
  const absl::Status bad = LoadMesh(malformed).status();
  EXPECT_EQ(bad.code(), absl::StatusCode::kInvalidArgument) << bad;
  EXPECT_NE(bad.message().find(malformed), std::string::npos) << bad;

  // A binary STL that promises 12 triangles and holds 3.
  const std::string truncated = TempPath("truncated.stl");
  WriteBinaryStl(truncated, CubeTriangles(), 84 + 3 * 50);
  const absl::Status cut = LoadMesh(truncated).status();
  EXPECT_EQ(cut.code(), absl::StatusCode::kInvalidArgument) << cut;
  EXPECT_NE(cut.message().find(truncated), std::string::npos) << cut;

  const std::string empty = TempPath("empty.obj");
  std::ofstream(empty) << "# nothing\n";
  const absl::Status none = LoadMesh(empty).status();
  EXPECT_EQ(none.code(), absl::StatusCode::kInvalidArgument) << none;
  EXPECT_NE(none.message().find(empty), std::string::npos) << none;

  std::vector<std::array<Point3d, 3>> nan_cube = CubeTriangles();
  nan_cube[5][1].y = std::nan("");
  const std::string with_nan = TempPath("nan.stl");
  WriteBinaryStl(with_nan, nan_cube);
  const absl::Status nan = LoadMesh(with_nan).status();
  EXPECT_EQ(nan.code(), absl::StatusCode::kInvalidArgument) << nan;
  EXPECT_NE(nan.message().find(with_nan), std::string::npos) << nan;

  EXPECT_EQ(LoadMesh("").status().code(), absl::StatusCode::kInvalidArgument);
  const std::string cube = kTestdata + "cube.stl";
  for (const Point3d& scale : {Point3d{0, 1, 1}, Point3d{1, std::nan(""), 1},
                               Point3d{1, 1, INFINITY}}) {
    const absl::Status s = LoadMesh(cube, scale).status();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
    EXPECT_NE(s.message().find(cube), std::string::npos) << s;
  }
}

}  // namespace
}  // namespace vamrmp
