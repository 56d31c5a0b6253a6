#include "primitives/baselines/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "geometry/mesh_checks.h"

namespace vamrmp {
namespace {

double MaxAbs(const std::vector<Point3d>& points) {
  double m = 0;
  for (const Point3d& p : points) m = std::max({m, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return m;
}

// det[b - a, c - a, p - a] in double, with a bound on its rounding error
// (a few ulps of the Hadamard bound |b - a| |c - a| |p - a|). Slivers of the
// exact hull have planes too ill-conditioned for a fixed distance tolerance;
// the determinant with its own error bound is a fair independent test.
struct Orientation {
  double det, error_bound, cross_norm;
};
Orientation Orient(const Point3d& a, const Point3d& b, const Point3d& c, const Point3d& p) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double wx = p.x - a.x, wy = p.y - a.y, wz = p.z - a.z;
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const double norm_u = std::sqrt(ux * ux + uy * uy + uz * uz);
  const double norm_v = std::sqrt(vx * vx + vy * vy + vz * vz);
  const double norm_w = std::sqrt(wx * wx + wy * wy + wz * wz);
  return {nx * wx + ny * wy + nz * wz, 1e-14 * norm_u * norm_v * norm_w,
          std::sqrt(nx * nx + ny * ny + nz * nz)};
}

// Closed and outward; convex (no vertex above a face) and every input point
// below every face up to its own rounding to the grid (0.87 pitch), both up
// to the determinant's rounding; every vertex a rounded input point.
void ExpectValidHull(const std::vector<Point3d>& points, const TriangleMesh& hull) {
  const double pitch = ConvexHullGridPitch(MaxAbs(points));
  EXPECT_TRUE(CheckClosedOriented(hull).ok()) << CheckClosedOriented(hull).message();
  for (const auto& [a, b, c] : hull.triangles) {
    const Point3d &pa = hull.vertices[a], &pb = hull.vertices[b], &pc = hull.vertices[c];
    for (const Point3d& v : hull.vertices) {
      const Orientation o = Orient(pa, pb, pc, v);
      ASSERT_LE(o.det, o.error_bound);
    }
    for (const Point3d& p : points) {
      const Orientation o = Orient(pa, pb, pc, p);
      ASSERT_LE(o.det, 0.87 * pitch * o.cross_norm + o.error_bound);
    }
  }
  for (const Point3d& v : hull.vertices) {
    double nearest = INFINITY;
    for (const Point3d& p : points) {
      nearest = std::min(nearest, std::hypot(v.x - p.x, v.y - p.y, v.z - p.z));
    }
    ASSERT_LE(nearest, 0.87 * pitch);
  }
}

TEST(ConvexHullTest, CubeCorners) {
  std::vector<Point3d> points;
  for (int i = 0; i < 8; ++i)
    points.push_back({double(i & 1), double((i >> 1) & 1), double(i >> 2)});
  const absl::StatusOr<TriangleMesh> hull = ConvexHull(points);
  ASSERT_TRUE(hull.ok()) << hull.status();
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_EQ(hull->triangles.size(), 12u);
  EXPECT_NEAR(SignedVolume(*hull), 1.0, 1e-12);
  ExpectValidHull(points, *hull);
}

// A lattice: many exactly coplanar and collinear points, and interior ones.
TEST(ConvexHullTest, LatticeWithCoplanarPoints) {
  std::vector<Point3d> points;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      for (int k = 0; k < 5; ++k) points.push_back({0.25 * i, 0.5 * j - 1, 0.1 * k + 3});
    }
  }
  const absl::StatusOr<TriangleMesh> hull = ConvexHull(points);
  ASSERT_TRUE(hull.ok()) << hull.status();
  EXPECT_NEAR(SignedVolume(*hull), 1.0 * 2.0 * 0.4, 1e-9);
  ExpectValidHull(points, *hull);
}

TEST(ConvexHullTest, DuplicatesAreIgnored) {
  const std::vector<Point3d> tetra = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Point3d> points;
  for (int copy = 0; copy < 3; ++copy) points.insert(points.end(), tetra.begin(), tetra.end());
  points.push_back({0.1, 0.1, 0.1});  // interior
  const absl::StatusOr<TriangleMesh> hull = ConvexHull(points);
  ASSERT_TRUE(hull.ok()) << hull.status();
  EXPECT_EQ(hull->vertices.size(), 4u);
  EXPECT_EQ(hull->triangles.size(), 4u);
  ExpectValidHull(points, *hull);
}

TEST(ConvexHullTest, RandomCloudsAndSpheres) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 4 + trial * 10;
    std::vector<Point3d> points;
    for (int i = 0; i < n; ++i) {
      Point3d p{normal(rng), normal(rng), normal(rng)};
      if (trial % 2 == 1) {  // all on a sphere: every point is extreme
        const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        p = {p.x / len + 2, p.y / len, p.z / len};
      }
      points.push_back(p);
    }
    const absl::StatusOr<TriangleMesh> hull = ConvexHull(points);
    ASSERT_TRUE(hull.ok()) << hull.status();
    ExpectValidHull(points, *hull);
    if (trial % 2 == 1) {
      EXPECT_EQ(hull->vertices.size(), points.size());
    }
  }
}

TEST(ConvexHullTest, Deterministic) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point3d> points;
  for (int i = 0; i < 300; ++i) points.push_back({u(rng), u(rng), u(rng)});
  const TriangleMesh a = ConvexHull(points).value();
  const TriangleMesh b = ConvexHull(points).value();
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].x, b.vertices[i].x);
    EXPECT_EQ(a.vertices[i].y, b.vertices[i].y);
    EXPECT_EQ(a.vertices[i].z, b.vertices[i].z);
  }
}

void ExpectInvalid(const std::vector<Point3d>& points, const char* what) {
  const absl::StatusOr<TriangleMesh> hull = ConvexHull(points);
  ASSERT_FALSE(hull.ok());
  EXPECT_EQ(hull.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(hull.status().message().find(what), absl::string_view::npos) << hull.status();
}

TEST(ConvexHullTest, NoVolumeIsAnError) {
  ExpectInvalid({}, "at least 4");
  ExpectInvalid({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "at least 4");
  ExpectInvalid({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, "one point");
  ExpectInvalid({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {0.5, 0.5, 0.5}}, "one line");
  ExpectInvalid({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.3, 0.2, 0}}, "one plane");
  ExpectInvalid({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}}, "not finite");
}

// Near-degenerate inputs that defeat epsilon-based quickhulls: points of a
// lattice and collinear runs, each displaced by float-sized noise.
TEST(ConvexHullTest, NoisyCoplanarAndCollinearPoints) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::uniform_real_distribution<double> noise(-1e-8, 1e-8), u(-1, 1);
    const Point3d d{u(rng), u(rng), u(rng)}, e{u(rng), u(rng), u(rng)}, f{u(rng), u(rng), u(rng)};
    std::vector<Point3d> points;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        for (int k = 0; k < 3; ++k) {
          const double a = 0.1 * i, b = 0.1 * j, c = (trial % 2 == 0) ? 0.1 * k : 0.02 * k;
          points.push_back({a * d.x + b * e.x + c * f.x + noise(rng),
                            a * d.y + b * e.y + c * f.y + noise(rng),
                            a * d.z + b * e.z + c * f.z + noise(rng)});
        }
      }
    }
    const absl::StatusOr<TriangleMesh> hull = ConvexHull(points);
    ASSERT_TRUE(hull.ok()) << hull.status();
    ExpectValidHull(points, *hull);
  }
}

TEST(ConvexHullTest, GridPitch) {
  EXPECT_EQ(ConvexHullGridPitch(1.0), std::ldexp(1.0, -30));  // 1 < 2^1
  EXPECT_EQ(ConvexHullGridPitch(0.75), std::ldexp(1.0, -31));
  EXPECT_EQ(ConvexHullGridPitch(3.0), std::ldexp(1.0, -29));
  EXPECT_LE(ConvexHullGridPitch(0.5), ConvexHullGridPitch(0.51));
}

}  // namespace
}  // namespace vamrmp
