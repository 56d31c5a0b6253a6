// Models' descriptions and the input checks at the API boundary.
#include "robots/robot_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "robots/internal/test_models.h"
#include "robots/kinematics.h"
#include "robots/panda.h"
#include "robots/point_robots.h"
#include "robots/scalar_kinematics.h"
#include "simd/width.h"

namespace vamrmp {
namespace {

bool Contains(const absl::Status& s, const std::string& text) {
  return std::string(s.message()).find(text) != std::string::npos;
}

TEST(RobotModelTest, PointRobots) {
  const auto disc = MobileSphereModel(0.25f);
  ASSERT_TRUE(disc.ok()) << disc.status();
  EXPECT_EQ(disc->dof(), 2u);
  EXPECT_EQ(disc->num_spheres(), 1u);
  EXPECT_EQ(disc->num_groups(), 1u);
  EXPECT_EQ(disc->kind(), RobotKind::kMobileSphere);
  EXPECT_GE(disc->layout().group_radius[0], disc->layout().sphere_radius[0]);
  const auto ball = FlyingSphereModel(0.06f);
  ASSERT_TRUE(ball.ok());
  EXPECT_EQ(ball->dof(), 3u);
  EXPECT_TRUE(ball->CheckConfiguration({0.0f, 0.0f, 0.5f}).ok());

  const auto bad = MobileSphereModel(-0.1f);
  ASSERT_FALSE(bad.ok());
  EXPECT_TRUE(Contains(bad.status(), "radius -0.1")) << bad.status();
  EXPECT_FALSE(FlyingSphereModel(0.1f, {1, 0, 0}, {0, 1, 1}).ok());  // lower > upper
}

TEST(RobotModelTest, ConfigurationChecksNameTheValue) {
  const auto disc = *MobileSphereModel(0.25f);
  absl::Status s = disc.CheckConfiguration({1.0f});
  EXPECT_TRUE(Contains(s, "1 values, expected 2")) << s;
  s = disc.CheckConfiguration({1.0f, 7.5f});
  EXPECT_EQ(s.code(), absl::StatusCode::kOutOfRange);
  EXPECT_TRUE(Contains(s, "y (index 1) = 7.5 is outside [-5, 5]")) << s;
  s = disc.CheckConfiguration({std::nanf(""), 0.0f});
  EXPECT_TRUE(Contains(s, "x (index 0) is nan")) << s;
  s = disc.CheckConfiguration({INFINITY, 0.0f});
  EXPECT_TRUE(Contains(s, "inf")) << s;

  // Batches say which lane is bad.
  std::vector<float> batch(2 * kBatchWidth, 0.0f);
  EXPECT_TRUE(disc.CheckBatch(batch).ok());
  batch[kBatchWidth + 3] = -9.0f;
  s = disc.CheckBatch(batch);
  EXPECT_TRUE(Contains(s, "lane 3")) << s;
  EXPECT_TRUE(Contains(s, "-9")) << s;
  batch.pop_back();
  EXPECT_TRUE(Contains(disc.CheckBatch(batch), "expected 2 x " + std::to_string(kBatchWidth)))
      << disc.CheckBatch(batch);
}

TEST(RobotModelTest, CheckedKinematicsRejectBadInput) {
  const RobotModel panda = PandaModel();
  const RobotModel disc = *MobileSphereModel(0.25f);
  SphereBatch out(panda), wrong(disc);
  std::vector<float> q(kPandaDof * kBatchWidth);
  const auto ready = PandaReadyConfiguration();
  for (std::size_t j = 0; j < kPandaDof; ++j) {
    for (std::size_t lane = 0; lane < kBatchWidth; ++lane) q[j * kBatchWidth + lane] = ready[j];
  }
  EXPECT_TRUE(ComputeSpheresChecked(panda, q, &out).ok());
  absl::Status s = ComputeSpheresChecked(panda, q, &wrong);
  EXPECT_TRUE(Contains(s, "holds 1 spheres")) << s;
  q[5 * kBatchWidth + 2] = 4.0f;  // joint 6 upper limit is 3.7525
  s = ComputeSpheresChecked(panda, q, &out);
  EXPECT_TRUE(Contains(s, "lane 2: panda: panda_joint6 (index 5) = 4")) << s;
  EXPECT_FALSE(SpheresToWorldChecked(panda, Mount(), wrong, &out).ok());
}

TEST(RobotModelTest, ValidateRejectsInconsistentDescriptions) {
  RobotDescription d = PandaModel().description();
  EXPECT_TRUE(RobotModel::Validate(d).ok());
  RobotDescription gap = d;
  gap.groups[1].begin += 1;
  EXPECT_TRUE(Contains(RobotModel::Validate(gap), "group panda_link1")) << RobotModel::Validate(gap);
  RobotDescription pair = d;
  pair.self_collision_pairs.push_back({3, 3});
  EXPECT_TRUE(Contains(RobotModel::Validate(pair), "bad self-collision pair (3, 3)"));
  RobotDescription radius = d;
  radius.spheres[4].radius = 0;
  EXPECT_TRUE(Contains(RobotModel::Validate(radius), "sphere 4 has radius 0"));
}

TEST(RobotModelTest, CopiesKeepTheirOwnLayout) {
  const RobotModel a = PandaModel();
  RobotModel b = a;
  EXPECT_NE(a.layout().sphere_radius, b.layout().sphere_radius);
  EXPECT_EQ(b.layout().num_self_pairs, a.layout().num_self_pairs);
  EXPECT_EQ(b.layout().chain, a.layout().chain);  // the FK program is shared, immutable
  EXPECT_EQ(b.layout().sphere_radius[0], a.layout().sphere_radius[0]);
}

// LinkPosesFrom(q, first) with the poses of another configuration that
// differs only in joints of links `first` and after gives LinkPoses(q), bit
// for bit, for every first link of a joint on every test arm.
TEST(RobotModelTest, LinkPosesFromRecomputesTheLinksFromFirstOn) {
  std::mt19937 rng(9);
  for (const RobotModel& m : test_models::Arms()) {
    SCOPED_TRACE(m.name());
    const RobotDescription& d = m.description();
    std::vector<std::size_t> first_link(m.dof(), d.links.size());  // per joint
    for (std::size_t i = 0; i < d.links.size(); ++i) {
      if (d.links[i].dof >= 0) first_link[d.links[i].dof] = std::min(first_link[d.links[i].dof], i);
    }
    auto draw = [&](std::size_t j) {
      return std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
    };
    for (std::size_t first = 1; first < d.links.size(); ++first) {
      // (A mimic joint's link follows a joint that moves an earlier link.)
      const int dof = d.links[first].dof;
      if (dof < 0 || first_link[dof] != first) continue;
      std::vector<float> q(m.dof());
      for (std::size_t j = 0; j < m.dof(); ++j) q[j] = draw(j);
      std::vector<LinkPose> X = m.LinkPoses(q);
      int changed = 0;
      for (std::size_t j = 0; j < m.dof(); ++j) {
        if (first_link[j] >= first) q[j] = draw(j), ++changed;
      }
      ASSERT_GT(changed, 0);
      m.LinkPosesFrom(q, first, &X);
      const std::vector<LinkPose> want = m.LinkPoses(q);
      for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_EQ(std::memcmp(&X[i], &want[i], sizeof(LinkPose)), 0)
            << "link " << d.links[i].name << " after LinkPosesFrom from " << d.links[first].name;
      }
    }
  }
}

// RobotModel::reach holds every sphere of the float FK (what the kernels
// compute) in random configurations, half of the joints at a bound (where
// an arm reaches farthest), on every test model; and it is tight enough to
// drop obstacles: the Panda's is within 20 cm of the farthest sphere seen.
TEST(RobotModelTest, ReachHoldsEverySphere) {
  std::vector<RobotModel> models = test_models::Arms();
  for (RobotModel& m : test_models::PointRobots()) models.push_back(std::move(m));
  std::mt19937 rng(5);
  for (const RobotModel& m : models) {
    SCOPED_TRACE(m.name());
    const Sphere& reach = m.reach();
    ASSERT_TRUE(Validate(reach).ok());
    const RobotDescription& d = m.description();
    std::vector<float> q(m.dof());
    std::vector<Vector3> s(m.num_spheres()), g(m.num_groups());
    double farthest = 0;
    for (int n = 0; n < 20000; ++n) {
      for (std::size_t j = 0; j < m.dof(); ++j) {
        const int pick = std::uniform_int_distribution<int>(0, 3)(rng);
        q[j] = pick == 0   ? d.lower[j]
               : pick == 1 ? d.upper[j]
                           : std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
      }
      RobotSpheresScalar(m, q.data(), s.data(), g.data());
      for (std::size_t k = 0; k < s.size(); ++k) {
        const double far = (s[k] - reach.center).Norm() + d.spheres[k].radius;
        farthest = std::max(farthest, far);
        ASSERT_LE(far, reach.radius) << "sphere " << k << " at configuration " << n;
      }
    }
    std::printf("%s: reach %.3f m about (%.3f, %.3f, %.3f), farthest sphere surface seen %.3f m\n",
                m.name().c_str(), reach.radius, reach.center.x, reach.center.y, reach.center.z,
                farthest);
    if (m.name() == PandaModel().name() && m.num_groups() == PandaModel().num_groups()) {
      EXPECT_LT(reach.radius, farthest + 0.2) << "farthest sphere surface seen " << farthest;
    }
  }
}

}  // namespace
}  // namespace vamrmp
