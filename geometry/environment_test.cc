#include "geometry/environment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "geometry/collision.h"
#include "geometry/collision_scalar.h"
#include "geometry/overlap.h"
#include "geometry/scene_layouts.h"
#include "gtest/gtest.h"
#include "simd/width.h"

namespace vamrmp {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

float Uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}
Vector3 RandomPoint(std::mt19937& rng, float extent) {
  return {Uniform(rng, -extent, extent), Uniform(rng, -extent, extent),
          Uniform(rng, -extent, extent)};
}
Pose RandomPose(std::mt19937& rng) {
  return Pose::FromRpy(Uniform(rng, -kPi, kPi), Uniform(rng, -kPi, kPi), Uniform(rng, -kPi, kPi),
                       RandomPoint(rng, 2));
}

Environment RandomEnvironment(std::mt19937& rng, int per_type) {
  Environment env;
  for (int i = 0; i < per_type; ++i) {
    EXPECT_TRUE(env.AddSphere({RandomPoint(rng, 1), Uniform(rng, 0, 0.3f)}).ok());
    EXPECT_TRUE(
        env.AddCapsule({RandomPoint(rng, 1), RandomPoint(rng, 1), Uniform(rng, 0, 0.2f)}).ok());
    EXPECT_TRUE(
        env.AddCylinder({RandomPoint(rng, 1), RandomPoint(rng, 1), Uniform(rng, 0.01f, 0.2f)})
            .ok());
    EXPECT_TRUE(
        env.AddCuboid({RandomPose(rng),
                       {Uniform(rng, 0, 0.3f), Uniform(rng, 0, 0.3f), Uniform(rng, 0, 0.3f)}})
            .ok());
  }
  return env;
}

// The Panda Cage scene: 4 posts, 8 rails.
Environment Cage() { return CageObstacles(); }

TEST(EnvironmentTest, EmptyAndCounts) {
  Environment env;
  EXPECT_TRUE(env.empty());
  EXPECT_EQ(env.size(), 0u);
  EXPECT_TRUE(env.view().empty());
  ASSERT_TRUE(env.AddSphere({{0, 0, 0}, 1}).ok());
  ASSERT_TRUE(env.AddCapsule({{0, 0, 0}, {1, 0, 0}, 1}).ok());
  ASSERT_TRUE(env.AddCapsule({{0, 0, 0}, {0, 0, 0}, 1}).ok());
  ASSERT_TRUE(env.AddCylinder({{0, 0, 0}, {0, 0, 2}, 1}).ok());
  ASSERT_TRUE(env.AddCuboid({Pose(), {1, 1, 1}}).ok());
  EXPECT_FALSE(env.empty());
  EXPECT_EQ(env.num_spheres(), 1u);
  EXPECT_EQ(env.num_capsules(), 2u);
  EXPECT_EQ(env.num_cylinders(), 1u);
  EXPECT_EQ(env.num_cuboids(), 1u);
  EXPECT_EQ(env.size(), 5u);
  const EnvironmentView v = env.view();
  EXPECT_EQ(v.size(), 5u);
  EXPECT_EQ(v.capsules.count, 2u);
  EXPECT_EQ(Cage().num_cylinders(), 12u);
}

TEST(EnvironmentTest, PrecomputesWhatTheKernelsNeed) {
  Environment env;
  ASSERT_TRUE(env.AddCapsule({{1, 2, 3}, {1, 2, 5}, 0.5f}).ok());
  ASSERT_TRUE(env.AddCapsule({{1, 2, 3}, {1, 2, 3}, 0.5f}).ok());
  ASSERT_TRUE(env.AddCylinder({{0, 0, 1}, {0, 4, 1}, 0.25f}).ok());
  const EnvironmentView v = env.view();
  EXPECT_EQ(v.capsules.dz[0], 2.0f);
  EXPECT_EQ(v.capsules.inv_length2[0], 0.25f);
  EXPECT_EQ(v.capsules.inv_length2[1], 0.0f);  // degenerate: a sphere, no division
  EXPECT_EQ(v.cylinders.cy[0], 2.0f);
  EXPECT_EQ(v.cylinders.uy[0], 1.0f);
  EXPECT_EQ(v.cylinders.ux[0], 0.0f);
  EXPECT_EQ(v.cylinders.half_length[0], 2.0f);
  EXPECT_EQ(v.cylinders.radius[0], 0.25f);
}

// A unit vector in double precision, uniform on the sphere.
std::array<double, 3> UnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  for (;;) {
    const std::array<double, 3> v = {n(rng), n(rng), n(rng)};
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 1e-6) return {v[0] / len, v[1] / len, v[2] / len};
  }
}

// Every box of the view (ObstacleBoxes) holds its obstacle: points of each
// solid, drawn in double precision from the shapes as added (surface points
// of spheres and capsules, rim points of cylinders, the corners of boxes),
// lie inside it; a box's corner reaches the cuboid's, so the boxes are not
// merely large.
TEST(EnvironmentTest, ObstacleBoxesHoldTheirObstacles) {
  std::mt19937 rng(7);
  const Environment env = RandomEnvironment(rng, 50);
  const EnvironmentView v = env.view();
  auto expect_inside = [](const ObstacleBoxes& box, std::size_t i, const std::array<double, 3>& p,
                          const char* what) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(box.lo[k][i], p[k]) << what << " " << i << " axis " << k;
      EXPECT_GE(box.hi[k][i], p[k]) << what << " " << i << " axis " << k;
    }
  };
  auto at = [](const Vector3& a, const Vector3& b, double t, double r,
               const std::array<double, 3>& u) {
    const double pa[3] = {a.x, a.y, a.z}, pb[3] = {b.x, b.y, b.z};
    std::array<double, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = pa[k] + t * (pb[k] - pa[k]) + r * u[k];
    return p;
  };
  for (std::size_t i = 0; i < env.num_spheres(); ++i) {
    const Sphere& s = env.spheres()[i];
    for (int n = 0; n < 200; ++n) {
      expect_inside(v.spheres.box, i, at(s.center, s.center, 0, s.radius, UnitVector(rng)),
                    "sphere");
    }
  }
  for (std::size_t i = 0; i < env.num_capsules(); ++i) {
    const Capsule& c = env.capsules()[i];
    for (int n = 0; n < 200; ++n) {
      const double t = std::uniform_real_distribution<double>(0, 1)(rng);
      expect_inside(v.capsules.box, i, at(c.p0, c.p1, t, c.radius, UnitVector(rng)), "capsule");
    }
  }
  for (std::size_t i = 0; i < env.num_cylinders(); ++i) {
    const Cylinder& c = env.cylinders()[i];
    const double a[3] = {double(c.p1.x) - c.p0.x, double(c.p1.y) - c.p0.y,
                         double(c.p1.z) - c.p0.z};
    const double len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (int n = 0; n < 200; ++n) {
      // A rim point: a unit vector with its component along the axis removed.
      std::array<double, 3> u = UnitVector(rng);
      const double along = (u[0] * a[0] + u[1] * a[1] + u[2] * a[2]) / (len * len);
      for (int k = 0; k < 3; ++k) u[k] -= along * a[k];
      const double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (norm < 1e-6) continue;
      for (int k = 0; k < 3; ++k) u[k] /= norm;
      const double t = n % 4 == 0   ? 0.0  // on a cap's rim
                       : n % 4 == 1 ? 1.0
                                    : std::uniform_real_distribution<double>(0, 1)(rng);
      expect_inside(v.cylinders.box, i, at(c.p0, c.p1, t, c.radius, u), "cylinder");
    }
  }
  for (std::size_t i = 0; i < env.num_cuboids(); ++i) {
    const Cuboid& c = env.cuboids()[i];
    const Rotation3& R = c.X_WC.rotation();
    const Vector3& t = c.X_WC.translation();
    const double h[3] = {c.half_extents.x, c.half_extents.y, c.half_extents.z};
    const double o[3] = {t.x, t.y, t.z};
    double reach[3] = {-1e30, -1e30, -1e30};
    for (int corner = 0; corner < 8; ++corner) {
      std::array<double, 3> p;
      for (int k = 0; k < 3; ++k) {
        p[k] = o[k];
        for (int j = 0; j < 3; ++j) p[k] += double(R.r[k][j]) * ((corner >> j) & 1 ? h[j] : -h[j]);
        reach[k] = std::max(reach[k], p[k]);
      }
      expect_inside(v.cuboids.box, i, p, "cuboid");
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(v.cuboids.box.hi[k][i] - reach[k], kObstacleBoxMargin + 1e-5) << "cuboid " << i;
    }
  }
}

TEST(EnvironmentTest, BadObstaclesAreRejectedWithTheValue) {
  Environment env;
  absl::Status s = env.AddSphere({{0, 0, 0}, -0.5f});
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("-0.5"), std::string::npos) << s;
  s = env.AddCylinder({{1, 1, 1}, {1, 1, 1}, 0.1f});
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("axis"), std::string::npos) << s;
  s = env.AddCapsule({{kNaN, 0, 0}, {1, 1, 1}, 0.1f});
  EXPECT_NE(s.message().find("nan"), std::string::npos) << s;
  Rotation3 sheared;
  sheared.r[0][1] = 0.5f;
  s = env.AddCuboid({Pose(sheared, {}), {1, 1, 1}});
  EXPECT_NE(s.message().find("orthonormal"), std::string::npos) << s;
  EXPECT_TRUE(env.empty());  // nothing half-added
}

void ExpectNear(const Vector3& a, const Vector3& b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(EnvironmentTest, InFrameRoundTrip) {
  std::mt19937 rng(1);
  const Environment env = RandomEnvironment(rng, 5);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose X_FW = RandomPose(rng);
    const Environment back = env.InFrame(X_FW).InFrame(X_FW.Inverse());
    ASSERT_EQ(back.num_spheres(), env.num_spheres());
    ASSERT_EQ(back.num_cuboids(), env.num_cuboids());
    const float kTol = 1e-5f;
    for (std::size_t i = 0; i < env.num_spheres(); ++i) {
      ExpectNear(back.spheres()[i].center, env.spheres()[i].center, kTol);
      EXPECT_EQ(back.spheres()[i].radius, env.spheres()[i].radius);
    }
    for (std::size_t i = 0; i < env.num_capsules(); ++i) {
      ExpectNear(back.capsules()[i].p0, env.capsules()[i].p0, kTol);
      ExpectNear(back.capsules()[i].p1, env.capsules()[i].p1, kTol);
    }
    for (std::size_t i = 0; i < env.num_cylinders(); ++i) {
      ExpectNear(back.cylinders()[i].p0, env.cylinders()[i].p0, kTol);
      ExpectNear(back.cylinders()[i].p1, env.cylinders()[i].p1, kTol);
    }
    for (std::size_t i = 0; i < env.num_cuboids(); ++i) {
      const Pose& a = back.cuboids()[i].X_WC;
      const Pose& b = env.cuboids()[i].X_WC;
      ExpectNear(a.translation(), b.translation(), kTol);
      for (int j = 0; j < 3; ++j) {
        ExpectNear(a.rotation().Column(j), b.rotation().Column(j), kTol);
      }
      EXPECT_EQ(back.cuboids()[i].half_extents, env.cuboids()[i].half_extents);
    }
  }
}

// A sphere expressed in F against env.InFrame(X_FW) collides iff the same
// sphere in W collides with env, wherever the answer is not decided by
// rounding (the sphere clears or overlaps by more than 1e-4).
TEST(EnvironmentTest, OverlapIsInvariantUnderInFrame) {
  std::mt19937 rng(2);
  int robust = 0, hits = 0;
  for (int e = 0; e < 20; ++e) {
    const Environment env_W = RandomEnvironment(rng, 2);
    const Pose X_FW = RandomPose(rng);
    const Environment env_F = env_W.InFrame(X_FW);
    for (int c = 0; c < 200; ++c) {
      float x_F[kBatchWidth], y_F[kBatchWidth], z_F[kBatchWidth];
      float x_W[kBatchWidth], y_W[kBatchWidth], z_W[kBatchWidth];
      const float r = Uniform(rng, 0.001f, 0.2f);
      uint32_t robust_lanes = 0;
      for (std::size_t i = 0; i < kBatchWidth; ++i) {
        const Vector3 p_W = RandomPoint(rng, 1.2f);
        const Vector3 p_F = X_FW * p_W;
        x_W[i] = p_W.x, y_W[i] = p_W.y, z_W[i] = p_W.z;
        x_F[i] = p_F.x, y_F[i] = p_F.y, z_F[i] = p_F.z;
        const bool lo = SphereOverlapsEnvironmentScalar({p_W, r - 1e-4f}, env_W.view());
        const bool hi = SphereOverlapsEnvironmentScalar({p_W, r + 1e-4f}, env_W.view());
        if (lo == hi) robust_lanes |= 1u << i;
      }
      const uint32_t in_W = SphereLanesVsEnvironmentBits(x_W, y_W, z_W, r, env_W.view());
      const uint32_t in_F = SphereLanesVsEnvironmentBits(x_F, y_F, z_F, r, env_F.view());
      ASSERT_EQ(in_F & robust_lanes, in_W & robust_lanes);
      ASSERT_EQ(SphereLanesVsEnvironmentBitsScalar(x_F, y_F, z_F, r, env_F.view()), in_F);
      robust += __builtin_popcount(robust_lanes);
      hits += __builtin_popcount(in_W & robust_lanes);
    }
  }
  EXPECT_GT(robust, 20 * 200 * 8 * 99 / 100);
  EXPECT_GT(hits, robust / 20);
  EXPECT_LT(hits, robust * 19 / 20);
}

TEST(EnvironmentTest, InFrameRejectsNonRigidPoses) {
  const Environment env = Cage();
  Rotation3 scaled;
  scaled.r[1][1] = 2;
  const absl::StatusOr<Environment> bad = env.TryInFrame(Pose(scaled, {}));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("InFrame X_FW"), std::string::npos) << bad.status();
  EXPECT_TRUE(env.TryInFrame(Pose::FromRpy(0, 0, 1, {1, 2, 3})).ok());
  EXPECT_DEATH(env.InFrame(Pose(scaled, {})), "InFrame X_FW rotation must be orthonormal");
}

absl::Status AddTo(Environment& e, const Sphere& x) { return e.AddSphere(x); }
absl::Status AddTo(Environment& e, const Capsule& x) { return e.AddCapsule(x); }
absl::Status AddTo(Environment& e, const Cylinder& x) { return e.AddCylinder(x); }
absl::Status AddTo(Environment& e, const Cuboid& x) { return e.AddCuboid(x); }

// Near keeps the obstacles within the region (to its margin): the
// reference is the exact scalar overlap test of each obstacle alone. A
// dropped one must be apart from the region's ball; a kept one must touch
// the ball grown by twice the margin.
TEST(EnvironmentTest, NearKeepsTheObstaclesWithinTheRegionInOrder) {
  std::mt19937 rng(11);
  const Environment env = RandomEnvironment(rng, 40);
  auto overlaps = [](const Sphere& ball, const auto& obstacle) {
    Environment one;
    EXPECT_TRUE(AddTo(one, obstacle).ok());
    return SphereOverlapsEnvironmentScalar(ball, one.view());
  };
  int dropped = 0, kept = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Sphere region{RandomPoint(rng, 1.5f), Uniform(rng, 0, 1)};
    const Sphere grown{region.center, region.radius + 2 * Environment::kNearMargin};
    const Environment near = env.Near(region);
    auto check = [&](const auto& all, const auto& got, const char* what) {
      std::size_t next = 0;  // kept ones come in the original order
      for (std::size_t i = 0; i < all.size(); ++i) {
        if (next < got.size() && std::memcmp(&got[next], &all[i], sizeof(all[i])) == 0) {
          ++next, ++kept;
          EXPECT_TRUE(overlaps(grown, all[i])) << what << " " << i << " kept but far";
        } else {
          ++dropped;
          EXPECT_FALSE(overlaps(region, all[i])) << what << " " << i << " dropped but near";
        }
      }
      EXPECT_EQ(next, got.size()) << what;
    };
    check(env.spheres(), near.spheres(), "sphere");
    check(env.capsules(), near.capsules(), "capsule");
    check(env.cylinders(), near.cylinders(), "cylinder");
    check(env.cuboids(), near.cuboids(), "cuboid");
  }
  // Both outcomes were exercised (of 60 x 160).
  EXPECT_GT(dropped, 1000);
  EXPECT_GT(kept, 500);
  EXPECT_DEATH(env.Near({{0, 0, kNaN}, 1}), "Near: Sphere center");
  EXPECT_DEATH(env.Near({{0, 0, 0}, -1}), "Near: Sphere radius");
}

TEST(EnvironmentTest, CopiesOwnTheirArrays) {
  Environment a = Cage();
  const Environment b = a;
  ASSERT_TRUE(a.AddSphere({{0, 0, 1}, 0.1f}).ok());
  EXPECT_EQ(b.size(), 12u);
  EXPECT_NE(a.view().cylinders.cx, b.view().cylinders.cx);
  EXPECT_EQ(b.view().spheres.count, 0u);
}

TEST(EnvironmentFrameCacheTest, ComputesEachFrameOnce) {
  EnvironmentFrameCache cache(Cage());
  EXPECT_EQ(cache.world().size(), 12u);
  const Pose X_WB = Pose::FromRpy(0, 0, kPi, {0.6f, 0, 0});
  const Environment& e1 = cache.InFrame(X_WB.Inverse());
  const Environment& e2 = cache.InFrame(Pose::FromTranslation({0, 0, -1.8f}));
  const Environment& e1_again = cache.InFrame(X_WB.Inverse());
  EXPECT_EQ(&e1, &e1_again);
  EXPECT_NE(&e1, &e2);
  EXPECT_EQ(cache.size(), 2u);
  // The first post, seen from a base at (0.6, 0, 0) facing -x.
  const Vector3 p_B = X_WB.Inverse() * CageCylinders()[0].p0;
  ExpectNear(e1.cylinders()[0].p0, p_B, 1e-6f);
  EXPECT_NEAR(e2.cylinders()[0].p1.z, 0.0f, 1e-6f);
}

}  // namespace
}  // namespace vamrmp
