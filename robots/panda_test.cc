// The Panda model: scalar FK against an independent Eigen chain of the DH
// table, the sphere model's invariants (bounds contain spheres, adjacent
// groups untested, pruned pairs stay clear), the required self-collision
// cases, and the input checks.
#include "robots/panda.h"

#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "robots/internal/panda_spheres.h"

namespace vamrmp {
namespace {

namespace pi = panda_internal;

#ifdef NDEBUG
constexpr int kRandomConfigs = 20000;
constexpr int kClearanceSamples = 400000;
#else  // sanitizer / debug builds are ~10x slower
constexpr int kRandomConfigs = 2000;
constexpr int kClearanceSamples = 40000;
#endif

std::array<float, kPandaDof> RandomConfig(std::mt19937& rng) {
  std::array<float, kPandaDof> q;
  for (std::size_t j = 0; j < kPandaDof; ++j) {
    q[j] = std::uniform_real_distribution<float>(kPandaLower[j], kPandaUpper[j])(rng);
  }
  return q;
}

// The DH table of docs/architecture.md as numbers, independent of panda_spheres.h:
// Rot_x(alpha) Trans_x(a) Rot_z(q) Trans_z(d), in double.
Eigen::Isometry3d DhLink(double a, double d, double alpha, double q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  T.translate(Eigen::Vector3d(a, 0, 0));
  T.rotate(Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, d));
  return T;
}

// X_0f for frames 0..7 and 8 (flange orientation rotated -pi/4, at o7).
std::vector<Eigen::Isometry3d> EigenFrames(const std::array<float, kPandaDof>& q) {
  const double kA[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double kD[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double kAlpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  std::vector<Eigen::Isometry3d> X(9, Eigen::Isometry3d::Identity());
  for (int i = 0; i < 7; ++i) X[i + 1] = X[i] * DhLink(kA[i], kD[i], kAlpha[i], q[i]);
  X[8] = X[7] * Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ());
  return X;
}

Eigen::Vector3d ToEigen(const Vector3& v) { return {v.x, v.y, v.z}; }

TEST(PandaTest, ScalarFkMatchesEigenDhChain) {
  std::mt19937 rng(7);
  const RobotModel panda = PandaModel();
  Vector3 spheres[kPandaNumSpheres], groups[kPandaNumGroups];
  double worst = 0;
  for (int n = 0; n < kRandomConfigs; ++n) {
    const auto q = RandomConfig(rng);
    PandaSpheresScalar(q.data(), spheres, groups);
    const auto X = EigenFrames(q);
    for (std::size_t i = 0; i < kPandaNumSpheres; ++i) {
      const LinkSphere& s = panda.description().spheres[i];
      const double e = (X[s.frame] * ToEigen(s.p_F) - ToEigen(spheres[i])).norm();
      worst = std::max(worst, e);
      ASSERT_LT(e, 1e-5) << "sphere " << i;
    }
    for (std::size_t g = 0; g < kPandaNumGroups; ++g) {
      const SphereGroup& b = panda.description().groups[g];
      ASSERT_LT((X[b.frame] * ToEigen(b.center_F) - ToEigen(groups[g])).norm(), 1e-5);
    }
  }
  std::printf("worst scalar-vs-Eigen sphere error: %.3g m\n", worst);
}

TEST(PandaTest, TcpPoseMatchesEigen) {
  std::mt19937 rng(8);
  for (int n = 0; n < 1000; ++n) {
    const auto q = RandomConfig(rng);
    const auto X = EigenFrames(q);
    const Eigen::Isometry3d X_0T = X[8] * Eigen::Translation3d(0, 0, 0.107 + 0.1034);
    const Pose P = PandaTcpPoseScalar(q.data());
    ASSERT_LT((X_0T.translation() - ToEigen(P.translation())).norm(), 1e-5);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        ASSERT_NEAR(X_0T.linear()(i, j), P.rotation().r[i][j], 1e-5);
      }
    }
    const Pose H = PandaHandPoseScalar(q.data());
    ASSERT_LT(((X[8] * Eigen::Translation3d(0, 0, 0.107)).translation() - ToEigen(H.translation()))
                  .norm(),
              1e-5);
  }
}

TEST(PandaTest, ModelSize) {
  const RobotModel panda = PandaModel();
  EXPECT_EQ(panda.dof(), 7u);
  EXPECT_EQ(panda.num_spheres(), 50u);
  EXPECT_EQ(panda.num_groups(), 11u);
  EXPECT_EQ(panda.description().self_collision_pairs.size(), 24u);
  EXPECT_TRUE(RobotModel::Validate(panda.description()).ok());
  for (const LinkSphere& s : panda.description().spheres) {
    EXPECT_GE(s.radius, 0.012f);
    EXPECT_LE(s.radius, 0.08f);
  }
}

// Sphere-level self-collision of one configuration over the model's pairs.
bool SelfCollides(const RobotModel& m, const Vector3* spheres, std::string* which = nullptr) {
  const auto& d = m.description();
  for (const auto& [a, b] : d.self_collision_pairs) {
    for (uint32_t i = d.groups[a].begin; i < d.groups[a].end; ++i) {
      for (uint32_t j = d.groups[b].begin; j < d.groups[b].end; ++j) {
        const float rr = d.spheres[i].radius + d.spheres[j].radius;
        if ((spheres[i] - spheres[j]).SquaredNorm() <= rr * rr) {
          if (which) *which = d.groups[a].name + "-" + d.groups[b].name;
          return true;
        }
      }
    }
  }
  return false;
}

TEST(PandaTest, ReadyPoseIsFreeOfSelfCollision) {
  const RobotModel panda = PandaModel();
  const auto q = PandaReadyConfiguration();
  Vector3 spheres[kPandaNumSpheres];
  PandaSpheresScalar(q.data(), spheres, nullptr);
  std::string which;
  EXPECT_FALSE(SelfCollides(panda, spheres, &which)) << which;
  // Also clear of every candidate pair, tested or not, except the wrist
  // artefact link5-link7 (see panda_spheres.h).
  for (uint32_t a = 0; a < kPandaNumGroups; ++a) {
    for (uint32_t b = a + 1; b < kPandaNumGroups; ++b) {
      if (std::abs(pi::kGroups[a].body - pi::kGroups[b].body) < 2 || (a == 5 && b == 7)) continue;
      for (uint32_t i = pi::kGroups[a].begin; i < pi::kGroups[a].end; ++i) {
        for (uint32_t j = pi::kGroups[b].begin; j < pi::kGroups[b].end; ++j) {
          EXPECT_GT((spheres[i] - spheres[j]).Norm(), pi::kSpheres[i].r + pi::kSpheres[j].r)
              << pi::kGroups[a].name << "-" << pi::kGroups[b].name;
        }
      }
    }
  }
}

TEST(PandaTest, HandFoldedIntoBaseIsInSelfCollision) {
  // Shoulder swung round and down, elbow fully folded, wrist bent back: the
  // hand ends up ~11 cm deep inside the base block (found by a search over
  // the joint ranges, then rounded).
  const RobotModel panda = PandaModel();
  const std::array<float, kPandaDof> q = {-1.3f, 1.1f, -1.2f, -2.9718f, -2.1f, 3.7f, 1.3f};
  ASSERT_TRUE(panda.CheckConfiguration(q).ok());
  Vector3 spheres[kPandaNumSpheres];
  PandaSpheresScalar(q.data(), spheres, nullptr);
  std::string which;
  ASSERT_TRUE(SelfCollides(panda, spheres, &which));
  bool hand_in_base = false;
  for (uint32_t i = pi::kGroups[8].begin; i < pi::kGroups[8].end; ++i) {
    for (uint32_t j = pi::kGroups[0].begin; j < pi::kGroups[0].end; ++j) {
      hand_in_base |= (spheres[i] - spheres[j]).Norm() <= pi::kSpheres[i].r + pi::kSpheres[j].r;
    }
  }
  EXPECT_TRUE(hand_in_base);
}

TEST(PandaTest, AdjacentGroupsAreNeverTested) {
  const RobotModel panda = PandaModel();
  std::set<std::pair<uint32_t, uint32_t>> seen;
  for (const auto& [a, b] : panda.description().self_collision_pairs) {
    EXPECT_LT(a, b);
    EXPECT_GE(std::abs(pi::kGroups[a].body - pi::kGroups[b].body), 2)
        << pi::kGroups[a].name << "-" << pi::kGroups[b].name;
    EXPECT_TRUE(seen.insert({a, b}).second) << "duplicate pair";
  }
  // Every candidate is either tested or listed as pruned, never both.
  for (uint32_t a = 0; a < kPandaNumGroups; ++a) {
    for (uint32_t b = a + 1; b < kPandaNumGroups; ++b) {
      if (std::abs(pi::kGroups[a].body - pi::kGroups[b].body) < 2) continue;
      int pruned = 0;
      for (const auto& p : pi::kPrunedPairs) pruned += p.a == a && p.b == b;
      EXPECT_EQ(pruned + static_cast<int>(seen.count({a, b})), 1)
          << pi::kGroups[a].name << "-" << pi::kGroups[b].name;
    }
  }
}

TEST(PandaTest, EverySphereIsInsideItsGroupBound) {
  std::mt19937 rng(9);
  const RobotModel panda = PandaModel();
  const auto& d = panda.description();
  Vector3 spheres[kPandaNumSpheres], groups[kPandaNumGroups];
  float worst_margin = 1;
  for (int n = 0; n < kRandomConfigs; ++n) {
    const auto q = RandomConfig(rng);
    PandaSpheresScalar(q.data(), spheres, groups);
    for (std::size_t g = 0; g < kPandaNumGroups; ++g) {
      for (uint32_t i = d.groups[g].begin; i < d.groups[g].end; ++i) {
        const float margin =
            d.groups[g].radius - ((spheres[i] - groups[g]).Norm() + d.spheres[i].radius);
        worst_margin = std::min(worst_margin, margin);
        // The 1 mm pad must survive the FK's rounding nearly whole.
        ASSERT_GT(margin, 0.9f * pi::kBoundPad) << d.groups[g].name << " sphere " << i;
      }
    }
  }
  std::printf("smallest bound margin: %.3g m\n", worst_margin);
}

TEST(PandaTest, PrunedPairsKeepClear) {
  std::mt19937 rng(10);
  Vector3 spheres[kPandaNumSpheres];
  float closest[sizeof(pi::kPrunedPairs) / sizeof(pi::kPrunedPairs[0])];
  for (float& c : closest) c = 1e9f;
  for (int n = 0; n < kClearanceSamples; ++n) {
    auto q = RandomConfig(rng);
    if (n % 8 == 0) q[3] = kPandaLower[3];  // the elbow's tightest fold
    PandaSpheresScalar(q.data(), spheres, nullptr);
    for (std::size_t k = 0; k < std::size(closest); ++k) {
      const auto& p = pi::kPrunedPairs[k];
      if (p.sampled_clearance < 0) continue;
      for (uint32_t i = pi::kGroups[p.a].begin; i < pi::kGroups[p.a].end; ++i) {
        for (uint32_t j = pi::kGroups[p.b].begin; j < pi::kGroups[p.b].end; ++j) {
          closest[k] = std::min(
              closest[k], (spheres[i] - spheres[j]).Norm() - pi::kSpheres[i].r - pi::kSpheres[j].r);
        }
      }
    }
  }
  for (std::size_t k = 0; k < std::size(closest); ++k) {
    const auto& p = pi::kPrunedPairs[k];
    if (p.sampled_clearance < 0) continue;
    EXPECT_GT(closest[k], 0.5f * p.sampled_clearance)
        << pi::kGroups[p.a].name << "-" << pi::kGroups[p.b].name;
  }
}

TEST(PandaTest, BadInputGivesClearErrors) {
  const std::vector<float> six(6, 0.0f);
  auto r = PandaSpheres(six);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("6 values, expected 7"), std::string::npos) << r.status();

  auto q = PandaReadyConfiguration();
  q[2] = std::nanf("");
  r = PandaSpheres(q);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("panda_joint3"), std::string::npos) << r.status();
  EXPECT_NE(r.status().message().find("nan"), std::string::npos) << r.status();

  q = PandaReadyConfiguration();
  q[3] = 0.5f;  // joint 4 must be negative
  const auto pose = PandaTcpPose(q);
  ASSERT_FALSE(pose.ok());
  EXPECT_EQ(pose.status().code(), absl::StatusCode::kOutOfRange);
  EXPECT_NE(pose.status().message().find("panda_joint4"), std::string::npos) << pose.status();
  EXPECT_NE(pose.status().message().find("0.5"), std::string::npos) << pose.status();

  EXPECT_TRUE(PandaSpheres(PandaReadyConfiguration()).ok());
}

}  // namespace
}  // namespace vamrmp
