// The endpoint forms of MotionValidation and RobotMotionValid of the
// scanning baselines ("ss", "fcl") against their path forms on the
// discretised motion: same answers, same effort, both answers occurring.
#include "primitives/baselines/sequential_scan.h"

#include <random>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "primitives/baselines/fcl_backend.h"
#include "primitives/baselines/sequential_sphere.h"
#include "primitives/path.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

// Two Pandas facing each other across 0.9 m, a post between them.
std::shared_ptr<const Team> TwoPandasAndAPost() {
  Environment env;
  EXPECT_TRUE(env.AddCylinder({{0.0f, 0.3f, 0.0f}, {0.0f, 0.3f, 1.2f}, 0.03f}).ok());
  return *Team::Create({{PandaModel(), Mount::Floor({-0.45f, 0, 0})},
                        {PandaModel(), Mount::Floor({0.45f, 0, 0}, kPi)}},
                       std::move(env));
}

std::vector<float> RandomPanda(std::mt19937& rng) {
  static const RobotModel panda = PandaModel();
  const RobotDescription& d = panda.description();
  std::vector<float> q(d.dof());
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
  }
  return q;
}

TEST(SequentialScanTest, EndpointFormsMatchPathForms) {
  const std::shared_ptr<const Team> team = TwoPandasAndAPost();
  for (const std::string name : {"ss", "fcl"}) {
    std::unique_ptr<ValidationBackend> mv =
        name == "ss" ? MakeSequentialSphereBackend(team) : *MakeFclBackend(team);
    std::mt19937 rng(11);
    int valid = 0, robot_valid = 0;
    constexpr int kCases = 60;
    for (int c = 0; c < kCases; ++c) {
      const std::vector<std::vector<float>> a = {RandomPanda(rng), RandomPanda(rng)};
      std::vector<std::vector<float>> b = {RandomPanda(rng), RandomPanda(rng)};
      if (c % 3 == 0) b[1] = a[1];  // one robot stays put
      std::vector<float> qa = a[0], qb = b[0];
      qa.insert(qa.end(), a[1].begin(), a[1].end());
      qb.insert(qb.end(), b[1].begin(), b[1].end());
      const PathSet paths = *DiscretiseCompositeMotion(a, b);
      for (const bool check_env : {true, false}) {
        for (const bool early : {true, false}) {
          const MvOptions o{MvOrder::kCombined, Packing::kRake, check_env, early};
          Effort from_paths, from_ends;
          const bool p = *mv->MotionValidation(paths, o, &from_paths);
          const absl::StatusOr<bool> e = mv->MotionValidation(qa, qb, o, &from_ends);
          ASSERT_TRUE(e.ok()) << e.status();
          ASSERT_EQ(*e, p) << name << " case " << c;
          ASSERT_EQ(from_ends.executed, from_paths.executed) << name << " case " << c;
          ASSERT_EQ(from_ends.available, from_paths.available) << name << " case " << c;
          if (check_env && early) valid += p;
        }
      }
      const int robot = c % 2;
      const RobotPath alone = (*DiscretiseCompositeMotion({a[robot]}, {b[robot]}))[0];
      Effort from_path, from_ends;
      const bool p = *mv->RobotMotionValid(robot, alone, &from_path);
      ASSERT_EQ(*mv->RobotMotionValid(robot, a[robot], b[robot], &from_ends), p) << name << c;
      ASSERT_EQ(from_ends.executed, from_path.executed) << name << " case " << c;
      ASSERT_EQ(from_ends.available, from_path.available) << name << " case " << c;
      robot_valid += p;
    }
    EXPECT_GT(valid, 0) << name;
    EXPECT_LT(valid, kCases) << name;
    EXPECT_GT(robot_valid, 0) << name;
    EXPECT_LT(robot_valid, kCases) << name;
  }
}

}  // namespace
}  // namespace vamrmp
