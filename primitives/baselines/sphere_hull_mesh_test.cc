#include "primitives/baselines/sphere_hull_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "geometry/mesh_checks.h"

namespace vamrmp {
namespace {

// Rounding allowance of the independent checks (double, coordinates < 10).
constexpr double kTiny = 1e-12;

double Distance(const Point3d& p, const Vector3& c) {
  const double dx = p.x - c.x, dy = p.y - c.y, dz = p.z - c.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Everything the header promises, checked from the definitions.
void ExpectEnclosingHull(const std::vector<Sphere>& spheres, int resolution,
                         const TriangleMesh& mesh) {
  ASSERT_TRUE(CheckClosedOriented(mesh).ok()) << CheckClosedOriented(mesh).message();
  // Exact hull of rounded points: convex up to the checks' own rounding.
  ASSERT_TRUE(CheckConvex(mesh, kTiny).ok()) << CheckConvex(mesh, kTiny).message();
  // Every sphere entirely inside every face plane.
  for (const FacePlane& plane : FacePlanes(mesh)) {
    for (const Sphere& s : spheres) {
      const Point3d c{s.center.x, s.center.y, s.center.z};
      ASSERT_LE(SignedDistance(plane, c), -static_cast<double>(s.radius) + kTiny);
    }
  }
  // Tight: every vertex near some sphere's surface.
  float r_max = 0;
  for (const Sphere& s : spheres) r_max = std::max(r_max, s.radius);
  const double bound = (1 / SphereHullCosThetaMax(resolution) - 1) * r_max + 1e-7;
  for (const Point3d& v : mesh.vertices) {
    double nearest = INFINITY;
    for (const Sphere& s : spheres) nearest = std::min(nearest, Distance(v, s.center) - s.radius);
    // A point strictly inside a sphere is strictly inside that sphere's
    // polytope, so never a vertex.
    ASSERT_GE(nearest, 0);
    ASSERT_LE(nearest, bound);
  }
}

TEST(SphereHullMeshTest, SamplesAndInflationPerResolution) {
  const int samples[] = {12, 42, 162, 642, 2562};
  for (int res = 0; res <= kMaxSphereHullResolution; ++res) {
    EXPECT_EQ(SphereHullSamplesPerSphere(res), samples[res]);
    std::printf("resolution %d: %d samples, 1/cos(theta_max) = %.4f\n", res, samples[res],
                1 / SphereHullCosThetaMax(res));
  }
  // Level 0 is the icosahedron: inradius / circumradius.
  const double icosahedron =
      std::sqrt(3.0) / 12 * (3 + std::sqrt(5.0)) / (std::sqrt(10 + 2 * std::sqrt(5.0)) / 4);
  EXPECT_NEAR(SphereHullCosThetaMax(0), icosahedron, 1e-11);
  for (int res = 1; res <= kMaxSphereHullResolution; ++res) {
    EXPECT_GT(SphereHullCosThetaMax(res), SphereHullCosThetaMax(res - 1));
  }
}

TEST(SphereHullMeshTest, SingleSphere) {
  const std::vector<Sphere> spheres = {{{0.1f, -0.2f, 0.3f}, 0.05f}};
  for (int res = 0; res <= 3; ++res) {
    const absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, res);
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    ExpectEnclosingHull(spheres, res, *mesh);
    // The hull of a geodesic sphere's vertices is that geodesic sphere.
    EXPECT_EQ(mesh->vertices.size(), static_cast<std::size_t>(SphereHullSamplesPerSphere(res)));
    EXPECT_EQ(mesh->triangles.size(), 20u << (2 * res));
  }
}

TEST(SphereHullMeshTest, IdenticalAndNestedSpheresAddNothing) {
  const Sphere s{{0.5f, 0.5f, 1.0f}, 0.07f};
  const Sphere inner{{0.51f, 0.5f, 1.0f}, 0.03f};
  for (int res = 0; res <= 2; ++res) {
    const TriangleMesh one = SphereHullMesh({&s, 1}, res).value();
    const std::vector<Sphere> spheres = {s, s, inner, s};
    const absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, res);
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    ExpectEnclosingHull(spheres, res, *mesh);
    EXPECT_EQ(mesh->triangles.size(), one.triangles.size());
  }
}

TEST(SphereHullMeshTest, CollinearCentres) {
  // Equal radii along a line: the hull's side is a prism of exactly
  // coplanar sample quads; unequal radii: a cone.
  const std::vector<std::vector<Sphere>> cases = {
      {{{0, 0, 0}, 0.06f}, {{0, 0, 0.05f}, 0.06f}, {{0, 0, 0.1f}, 0.06f}, {{0, 0, 0.15f}, 0.06f}},
      {{{0.1f, 0.2f, 0.3f}, 0.05f}, {{0.2f, 0.3f, 0.4f}, 0.05f}, {{0.3f, 0.4f, 0.5f}, 0.05f}},
      {{{0, 0, 0}, 0.08f}, {{0.1f, 0, 0}, 0.06f}, {{0.2f, 0, 0}, 0.04f}, {{0.3f, 0, 0}, 0.02f}},
  };
  for (const auto& spheres : cases) {
    for (int res = 0; res <= 3; ++res) {
      const absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, res);
      ASSERT_TRUE(mesh.ok()) << mesh.status();
      ExpectEnclosingHull(spheres, res, *mesh);
    }
  }
}

TEST(SphereHullMeshTest, RandomSphereSets) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<float> centre(-0.3f, 0.3f), radius(0.01f, 0.1f);
  std::uniform_int_distribution<int> count(1, 8);
  for (int trial = 0; trial < 60; ++trial) {
    const Vector3 offset{centre(rng) * 5, centre(rng) * 5, centre(rng) * 5};
    std::vector<Sphere> spheres(count(rng));
    for (Sphere& s : spheres) {
      s = {offset + Vector3{centre(rng), centre(rng), centre(rng)}, radius(rng)};
    }
    const int res = trial % 4;
    const absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, res);
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    ExpectEnclosingHull(spheres, res, *mesh);
  }
}

// Exactly and nearly degenerate layouts (float centres on a line or in a
// plane, equal radii): the cases that fold an epsilon-based quickhull.
TEST(SphereHullMeshTest, CollinearAndCoplanarStress) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1), radius(0.01f, 0.1f);
  for (int trial = 0; trial < 240; ++trial) {
    const int kind = trial % 3, res = (trial / 3) % 4, n = 2 + trial % 5;
    const Vector3 origin{u(rng), u(rng), u(rng)};
    const Vector3 d = trial % 2 ? Vector3{u(rng), u(rng), u(rng)} : Vector3{0, 0, u(rng)};
    const Vector3 e{u(rng), u(rng), u(rng)};
    const float r = radius(rng);
    std::vector<Sphere> spheres;
    for (int i = 0; i < n; ++i) {
      if (kind == 0) spheres.push_back({origin + (0.1f * i) * d, r});
      if (kind == 1) spheres.push_back({origin + (0.1f * i) * d, radius(rng)});
      if (kind == 2) {
        spheres.push_back({origin + (0.1f * (i % 2)) * d + (0.1f * (i / 2)) * e, r});
      }
    }
    const absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, res);
    ASSERT_TRUE(mesh.ok()) << "trial " << trial << ": " << mesh.status();
    ExpectEnclosingHull(spheres, res, *mesh);
  }
}

TEST(SphereHullMeshTest, Deterministic) {
  const std::vector<Sphere> spheres = {
      {{0, 0, 0}, 0.06f}, {{0.02f, 0.01f, 0.08f}, 0.05f}, {{0.05f, 0, 0.15f}, 0.07f}};
  const TriangleMesh a = SphereHullMesh(spheres, 2).value();
  const TriangleMesh b = SphereHullMesh(spheres, 2).value();
  ASSERT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].x, b.vertices[i].x);
    EXPECT_EQ(a.vertices[i].y, b.vertices[i].y);
    EXPECT_EQ(a.vertices[i].z, b.vertices[i].z);
  }
}

// Panda-like links (DESIGN: 4-5 spheres of radius 0.04-0.08 per link).
TEST(SphereHullMeshTest, TriangleCounts) {
  const std::vector<std::pair<const char*, std::vector<Sphere>>> links = {
      {"line of 4 (r 0.06, 5 cm apart)",
       {{{0, 0, 0}, 0.06f}, {{0, 0, 0.05f}, 0.06f}, {{0, 0, 0.1f}, 0.06f}, {{0, 0, 0.15f}, 0.06f}}},
      {"elbow of 4 (r 0.06-0.08)",
       {{{0, 0, -0.1f}, 0.08f},
        {{0, 0, -0.05f}, 0.06f},
        {{0.04f, 0.02f, 0}, 0.06f},
        {{0.08f, 0.04f, 0.02f}, 0.07f}}},
      {"zig-zag of 6 (r 0.04-0.07)",
       {{{0, 0, 0}, 0.07f},
        {{0.03f, 0.02f, 0.06f}, 0.05f},
        {{0, 0.04f, 0.12f}, 0.06f},
        {{0.03f, 0.06f, 0.18f}, 0.04f},
        {{0, 0.08f, 0.24f}, 0.05f},
        {{0.03f, 0.1f, 0.3f}, 0.06f}}},
  };
  for (const auto& [name, spheres] : links) {
    std::printf("%-32s", name);
    for (int res = 0; res <= kMaxSphereHullResolution; ++res) {
      const absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, res);
      ASSERT_TRUE(mesh.ok()) << mesh.status();
      ExpectEnclosingHull(spheres, res, *mesh);
      // Never more than the spheres' own geodesic triangles.
      EXPECT_LE(mesh->triangles.size(), spheres.size() * (20u << (2 * res)));
      std::printf(" res %d: %5zu", res, mesh->triangles.size());
    }
    std::printf("\n");
  }
}

void ExpectInvalid(const std::vector<Sphere>& spheres, int resolution, const char* what) {
  const absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, resolution);
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(mesh.status().message().find(what), absl::string_view::npos) << mesh.status();
}

TEST(SphereHullMeshTest, BadInputsAreErrors) {
  const Sphere ok{{0, 0, 0}, 0.05f};
  ExpectInvalid({}, 1, "no spheres");
  ExpectInvalid({ok}, -1, "resolution -1");
  ExpectInvalid({ok}, kMaxSphereHullResolution + 1, "resolution 5");
  ExpectInvalid({ok, {{0, 0, 0}, 0.0f}}, 1, "sphere 1 has radius 0");
  ExpectInvalid({ok, {{0, 0, 0}, -0.1f}}, 1, "sphere 1");
  ExpectInvalid({{{0, NAN, 0}, 0.1f}}, 1, "sphere 0");
  ExpectInvalid({{{0, 0, 0}, INFINITY}}, 1, "sphere 0");
}

}  // namespace
}  // namespace vamrmp
