#include "planners/sampler.h"

#include <vector>

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/random.h"

namespace vamrmp {
namespace {

TEST(ConfigurationSamplerTest, SamplesWithinBoundsAndCoversThem) {
  const ConfigurationSampler space({-1, 0, 5}, {1, 0.5f, 5});
  Rng rng(1);
  std::vector<float> lo(3, 1e9f), hi(3, -1e9f);
  for (int k = 0; k < 20000; ++k) {
    float q[3];
    space.Sample(rng, q);
    ASSERT_TRUE(space.Contains(q));
    for (int j = 0; j < 3; ++j) {
      lo[j] = std::min(lo[j], q[j]);
      hi[j] = std::max(hi[j], q[j]);
    }
  }
  EXPECT_LT(lo[0], -0.99f);
  EXPECT_GT(hi[0], 0.99f);
  EXPECT_LT(lo[1], 0.01f);
  EXPECT_GT(hi[1], 0.49f);
  EXPECT_EQ(lo[2], 5.0f);  // a degenerate bound gives its value
  EXPECT_EQ(hi[2], 5.0f);
  const float outside[] = {0, 0.6f, 5};
  EXPECT_FALSE(space.Contains(outside));
}

TEST(ConfigurationSamplerTest, IsDeterministicPerSeedAndDrawsInCoordinateOrder) {
  const ConfigurationSampler space({-1, -2}, {1, 2});
  Rng a(42), b(42), c(43), reference(42);
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    float qa[2], qb[2], qc[2];
    space.Sample(a, qa);
    space.Sample(b, qb);
    space.Sample(c, qc);
    EXPECT_EQ(qa[0], qb[0]);
    EXPECT_EQ(qa[1], qb[1]);
    differ += qa[0] != qc[0];
    // One Rng::Uniform per coordinate, in order.
    EXPECT_EQ(qa[0], reference.Uniform(-1, 1));
    EXPECT_EQ(qa[1], reference.Uniform(-2, 2));
  }
  EXPECT_GT(differ, 90);
}

TEST(ConfigurationSamplerTest, ConcatenatesTheBoundsOfChosenRobots) {
  // Two Pandas and one disc: robots {2, 0} give the disc's 2 then 7 joints.
  const PlanningProblem discs = planners_testing::DiscSwap(2);
  const std::shared_ptr<const Team> pandas = planners_testing::PandaRing(2);
  const ConfigurationSampler one = ConfigurationSampler::ForRobot(pandas->model(1));
  EXPECT_EQ(one.dimension(), 7);
  EXPECT_EQ(one.lower(), pandas->model(1).description().lower);
  const ConfigurationSampler team = ConfigurationSampler::ForTeam(*pandas);
  EXPECT_EQ(team.dimension(), 14);
  const ConfigurationSampler subset = ConfigurationSampler::ForRobots(*discs.team, {1});
  EXPECT_EQ(subset.dimension(), 2);
  EXPECT_EQ(subset.upper(), discs.team->model(1).description().upper);
  const ConfigurationSampler both = ConfigurationSampler::ForRobots(*pandas, {1, 0});
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(both.lower()[j], pandas->model(1).description().lower[j]);
    EXPECT_EQ(both.upper()[7 + j], pandas->model(0).description().upper[j]);
  }
}

}  // namespace
}  // namespace vamrmp
