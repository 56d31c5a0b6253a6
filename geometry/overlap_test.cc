// The scalar overlap tests against an independent reference: exact distances
// in double computed with Eigen by different formulas (local frames built by
// Eigen, 2-D distance to a rectangle for the cylinder), the references
// themselves checked against dense sampling of the shapes' surfaces.
#include "geometry/overlap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "Eigen/Dense"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

using Eigen::Vector3d;

Vector3d D(const Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Isometry3d D(const Pose& X) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = X.rotation().r[i][j];
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = R;
  out.translation() = D(X.translation());
  return out;
}

// Distance from p to each solid shape (0 inside), in double.
double RefDistance(const Vector3d& p, const Sphere& s) {
  return std::max((p - D(s.center)).norm() - s.radius, 0.0);
}

double RefDistance(const Vector3d& p, const Capsule& c) {
  const Vector3d a = D(c.p0), b = D(c.p1);
  Vector3d closest = a;
  if ((b - a).squaredNorm() > 0) {
    const auto line = Eigen::ParametrizedLine<double, 3>::Through(a, b);
    const Vector3d proj = line.projection(p);
    // Clamp to the segment by comparing with the end points along the line.
    const double s = (proj - a).dot(line.direction());
    const double len = (b - a).norm();
    closest = s <= 0 ? a : (s >= len ? b : proj);
  }
  return std::max((p - closest).norm() - c.radius, 0.0);
}

double RefDistance(const Vector3d& p, const Cylinder& c) {
  const Vector3d a = D(c.p0), b = D(c.p1);
  // Local frame: z along the axis, origin at p0.
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(b - a, Vector3d::UnitZ());
  const Vector3d local = q * (p - a);
  const double len = (b - a).norm();
  const double radial = std::hypot(local.x(), local.y());
  // 2-D distance from (radial, axial) to the rectangle [0, R] x [0, len].
  const double dr = std::max(radial - c.radius, 0.0);
  const double dz = std::max({-local.z(), local.z() - len, 0.0});
  return std::hypot(dr, dz);
}

double RefDistance(const Vector3d& p, const Cuboid& b) {
  const Vector3d local = D(b.X_WC).inverse() * p;
  return (local.cwiseAbs() - D(b.half_extents)).cwiseMax(0.0).norm();
}

// Dense sampling of the boundary of a solid cylinder / cuboid: the minimum
// distance from an outside point to the samples over-estimates the distance
// by at most the sampling spacing.
double SampledDistance(const Vector3d& p, const Cylinder& c, int n) {
  const Vector3d a = D(c.p0), b = D(c.p1), axis = (b - a).normalized();
  const Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const double angle = 2 * M_PI * i / n;
    const Vector3d dir = std::cos(angle) * e1 + std::sin(angle) * e2;
    for (int j = 0; j <= n; ++j) {
      const double f = static_cast<double>(j) / n;
      best = std::min(best, (p - (a + f * (b - a) + c.radius * dir)).norm());  // side
      best = std::min(best, (p - (a + f * c.radius * dir)).norm());            // caps
      best = std::min(best, (p - (b + f * c.radius * dir)).norm());
    }
  }
  return best;
}

double SampledDistance(const Vector3d& p, const Cuboid& b, int n) {
  const Eigen::Isometry3d X = D(b.X_WC);
  const Vector3d h = D(b.half_extents);
  double best = std::numeric_limits<double>::infinity();
  for (int face = 0; face < 6; ++face) {
    const int k = face / 2, u = (k + 1) % 3, v = (k + 2) % 3;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        Vector3d q;
        q[k] = face % 2 ? h[k] : -h[k];
        q[u] = -h[u] + 2 * h[u] * i / n;
        q[v] = -h[v] + 2 * h[v] * j / n;
        best = std::min(best, (p - X * q).norm());
      }
    }
  }
  return best;
}

Vector3 RandomPoint(std::mt19937& rng, float extent) {
  std::uniform_real_distribution<float> u(-extent, extent);
  return {u(rng), u(rng), u(rng)};
}

Cylinder RandomCylinder(std::mt19937& rng) {
  std::uniform_real_distribution<float> r(0.01f, 0.4f);
  Vector3 p0 = RandomPoint(rng, 1), p1 = RandomPoint(rng, 1);
  while ((p1 - p0).Norm() < 0.05f) p1 = RandomPoint(rng, 1);
  return {p0, p1, r(rng)};
}

Cuboid RandomCuboid(std::mt19937& rng) {
  std::uniform_real_distribution<float> angle(-kPi, kPi), h(0.0f, 0.5f);
  return {Pose::FromRpy(angle(rng), angle(rng), angle(rng), RandomPoint(rng, 1)),
          {h(rng), h(rng), h(rng)}};
}

TEST(OverlapReferenceTest, ReferencesAgreeWithDenseSampling) {
  std::mt19937 rng(11);
  const int kN = 120;
  for (int c = 0; c < 25; ++c) {
    const Cylinder cyl = RandomCylinder(rng);
    const Cuboid box = RandomCuboid(rng);
    const Vector3d p = D(RandomPoint(rng, 2));
    const double ref_c = RefDistance(p, cyl), ref_b = RefDistance(p, box);
    if (ref_c > 0) {
      const double spacing = 2 * M_PI * cyl.radius / kN + (D(cyl.p1) - D(cyl.p0)).norm() / kN;
      const double sampled = SampledDistance(p, cyl, kN);
      EXPECT_GE(sampled, ref_c - 1e-6);
      EXPECT_LE(sampled, ref_c + spacing);
    }
    if (ref_b > 0) {
      const double spacing = 2 * D(box.half_extents).maxCoeff() / kN * std::sqrt(2.0);
      const double sampled = SampledDistance(p, box, kN);
      EXPECT_GE(sampled, ref_b - 1e-6);
      EXPECT_LE(sampled, ref_b + spacing);
    }
  }
}

// ---- Analytic cases: exactly representable, exactly touching ------------

TEST(OverlapTest, SphereSphere) {
  const Sphere a{{0, 0, 0}, 0.5f};
  EXPECT_TRUE(SphereSphereOverlap(a, {{0.75f, 0, 0}, 0.25f}));  // touching: 0.75^2 exact
  EXPECT_FALSE(SphereSphereOverlap(a, {{0.7501f, 0, 0}, 0.25f}));
  EXPECT_TRUE(SphereSphereOverlap(a, {{0.7499f, 0, 0}, 0.25f}));
  EXPECT_TRUE(SphereSphereOverlap(a, {{0.1f, 0.1f, 0}, 0.01f}));  // inside
  EXPECT_TRUE(SphereSphereOverlap(a, {{0, 0, 0}, 0.0f}));         // concentric point
  EXPECT_TRUE(SphereSphereOverlap(a, a));
}

TEST(OverlapTest, SphereCapsule) {
  const Capsule c{{0, 0, -1}, {0, 0, 1}, 0.5f};
  EXPECT_TRUE(SphereCapsuleOverlap({{0.75f, 0, 0.3f}, 0.25f}, c));  // side, touching
  EXPECT_FALSE(SphereCapsuleOverlap({{0.7501f, 0, 0.3f}, 0.25f}, c));
  EXPECT_TRUE(SphereCapsuleOverlap({{0, 0, 1.75f}, 0.25f}, c));  // beyond the end, touching
  EXPECT_FALSE(SphereCapsuleOverlap({{0, 0, 1.7501f}, 0.25f}, c));
  EXPECT_FALSE(SphereCapsuleOverlap({{0.6f, 0, 1.6f}, 0.25f}, c));  // off the rounded end
  EXPECT_TRUE(SphereCapsuleOverlap({{0, 0.2f, 0.9f}, 0.0f}, c));    // inside
}

TEST(OverlapTest, DegenerateCapsuleIsASphere) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> r(0.0f, 0.5f);
  for (int i = 0; i < 20000; ++i) {
    const Vector3 c = RandomPoint(rng, 1);
    const float rc = r(rng);
    const Sphere s{RandomPoint(rng, 1), r(rng)};
    ASSERT_EQ(SphereCapsuleOverlap(s, {c, c, rc}), SphereSphereOverlap(s, {c, rc}));
  }
}

TEST(OverlapTest, SphereCylinderSideCapsAndRims) {
  const Cylinder c{{0, 0, -1}, {0, 0, 1}, 0.5f};
  // Side: radial excess 0.25.
  EXPECT_TRUE(SphereCylinderOverlap({{0.75f, 0, 0.5f}, 0.25f}, c));
  EXPECT_FALSE(SphereCylinderOverlap({{0.7501f, 0, 0.5f}, 0.25f}, c));
  EXPECT_TRUE(SphereCylinderOverlap({{0, -0.75f, 0}, 0.25f}, c));
  // Caps: axial excess 0.25, flat (unlike a capsule, the corner region is full).
  EXPECT_TRUE(SphereCylinderOverlap({{0.45f, 0, 1.25f}, 0.25f}, c));
  EXPECT_FALSE(SphereCylinderOverlap({{0.45f, 0, 1.2501f}, 0.25f}, c));
  EXPECT_TRUE(SphereCylinderOverlap({{0, 0.3f, -1.25f}, 0.25f}, c));
  EXPECT_FALSE(SphereCylinderOverlap({{0, 0.3f, -1.2501f}, 0.25f}, c));
  // Rim: offsets (3/16 radial, 4/16 axial), distance 5/16, all exact in float.
  EXPECT_TRUE(SphereCylinderOverlap({{0.6875f, 0, 1.25f}, 0.3125f}, c));
  EXPECT_FALSE(SphereCylinderOverlap({{0.6876f, 0, 1.2501f}, 0.3125f}, c));
  // Beyond the rim along the diagonal, within the sphere's box but not its ball.
  EXPECT_FALSE(SphereCylinderOverlap({{0.5f + 0.2f, 0, 1.2f}, 0.25f}, c));
  // Inside, and on the axis (radial distance 0).
  EXPECT_TRUE(SphereCylinderOverlap({{0.1f, 0.1f, 0.9f}, 0.0f}, c));
  EXPECT_TRUE(SphereCylinderOverlap({{0, 0, 0}, 0.0f}, c));
  // A tilted cylinder: the axis along (1, 1, 0).
  const Cylinder t{{0, 0, 0}, {1, 1, 0}, 0.1f};
  EXPECT_TRUE(SphereCylinderOverlap({{0.5f, 0.5f, 0.15f}, 0.0501f}, t));
  EXPECT_FALSE(SphereCylinderOverlap({{0.5f, 0.5f, 0.15f}, 0.0499f}, t));
}

TEST(OverlapTest, SphereCuboidRotated) {
  const Cuboid axis_aligned{Pose::FromTranslation({1, 0, 0}), {0.5f, 0.25f, 0.25f}};
  EXPECT_TRUE(SphereCuboidOverlap({{1.75f, 0, 0}, 0.25f}, axis_aligned));  // face, touching
  EXPECT_FALSE(SphereCuboidOverlap({{1.7501f, 0, 0}, 0.25f}, axis_aligned));
  // Corner (1.5, 0.25, 0.25) + (3, 4, 0)/16 at distance 5/16.
  EXPECT_TRUE(SphereCuboidOverlap({{1.6875f, 0.5f, 0.25f}, 0.3125f}, axis_aligned));
  EXPECT_FALSE(SphereCuboidOverlap({{1.6876f, 0.5001f, 0.25f}, 0.3125f}, axis_aligned));
  EXPECT_TRUE(SphereCuboidOverlap({{1.2f, 0.1f, -0.2f}, 0.0f}, axis_aligned));  // inside

  // Rotated 45 degrees about z: the +x face normal is (1, 1, 0) / sqrt 2.
  const Cuboid rotated{Pose::FromRpy(0, 0, kPi / 4, {0, 0, 0}), {0.5f, 0.1f, 0.1f}};
  const float s = std::sqrt(0.5f);
  EXPECT_TRUE(SphereCuboidOverlap({{s * 0.6f, s * 0.6f, 0}, 0.1001f}, rotated));
  EXPECT_FALSE(SphereCuboidOverlap({{s * 0.6f, s * 0.6f, 0}, 0.0999f}, rotated));
  // The same point misses the unrotated box's extent along y by far.
  EXPECT_FALSE(SphereCuboidOverlap({{0, 0.6f, 0}, 0.0999f}, rotated));
  // A flat box (zero half extent) is a rectangle.
  const Cuboid plate{Pose(), {1, 1, 0}};
  EXPECT_TRUE(SphereCuboidOverlap({{0.5f, 0.5f, 0.25f}, 0.25f}, plate));
  EXPECT_FALSE(SphereCuboidOverlap({{0.5f, 0.5f, 0.2501f}, 0.25f}, plate));
}

TEST(OverlapTest, NaNQueriesCountAsOverlapping) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Sphere bad{{nan, 0, 0}, 0.1f};
  EXPECT_TRUE(SphereSphereOverlap(bad, {{5, 5, 5}, 0.1f}));
  EXPECT_TRUE(SphereCapsuleOverlap(bad, {{5, 5, 5}, {6, 6, 6}, 0.1f}));
  EXPECT_TRUE(SphereCylinderOverlap(bad, {{5, 5, 5}, {6, 6, 6}, 0.1f}));
  EXPECT_TRUE(SphereCuboidOverlap(bad, {Pose::FromTranslation({5, 5, 5}), {0.1f, 0.1f, 0.1f}}));
  EXPECT_TRUE(SphereSphereOverlap({{0, 0, 0}, nan}, {{5, 5, 5}, 0.1f}));
}

// ---- Random cases against the reference ----------------------------------

// Compares wherever the reference distance is clear of the radius by more
// than float rounding can move it; counts both outcomes so the test cannot
// pass vacuously.
template <class Shape, class MakeShape>
void CompareWithReference(uint32_t seed, MakeShape make_shape,
                          bool (*overlap)(const Sphere&, const Shape&)) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> r(0.0f, 0.3f);
  int hits = 0, misses = 0, skipped = 0;
  const int kCases = 100000;
  for (int i = 0; i < kCases; ++i) {
    const Shape shape = make_shape(rng);
    const Sphere s{RandomPoint(rng, 1.0f), r(rng)};
    const double gap = RefDistance(D(s.center), shape) - s.radius;
    // Coordinates are O(1): float rounding moves distances by ~1e-6.
    if (std::fabs(gap) < 1e-5) {
      ++skipped;
      continue;
    }
    ASSERT_EQ(overlap(s, shape), gap < 0) << "case " << i << " gap " << gap;
    (gap < 0 ? hits : misses)++;
  }
  EXPECT_GT(hits, kCases / 40);
  EXPECT_GT(misses, kCases / 10);
  EXPECT_LT(skipped, kCases / 1000);
}

TEST(OverlapTest, RandomSpheresMatchReference) {
  CompareWithReference<Sphere>(
      21,
      [](std::mt19937& rng) {
        std::uniform_real_distribution<float> r(0.0f, 0.6f);
        return Sphere{RandomPoint(rng, 1), r(rng)};
      },
      &SphereSphereOverlap);
}

TEST(OverlapTest, RandomCapsulesMatchReference) {
  CompareWithReference<Capsule>(
      22,
      [](std::mt19937& rng) {
        std::uniform_real_distribution<float> r(0.0f, 0.4f);
        return Capsule{RandomPoint(rng, 1), RandomPoint(rng, 1), r(rng)};
      },
      &SphereCapsuleOverlap);
}

TEST(OverlapTest, RandomCylindersMatchReference) {
  CompareWithReference<Cylinder>(23, RandomCylinder, &SphereCylinderOverlap);
}

TEST(OverlapTest, RandomCuboidsMatchReference) {
  CompareWithReference<Cuboid>(24, RandomCuboid, &SphereCuboidOverlap);
}

}  // namespace
}  // namespace vamrmp
