#include "experiments/single_robot_benchmark_lib.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gtest/gtest.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"

namespace vamrmp {
namespace {

TEST(CageQueriesTest, AreFixedBySeedAndValid) {
  absl::StatusOr<SingleRobotQueries> a =
      CageQueries(4, 7, /*motions_per_query=*/3, CageEndpoints::kTcpInCage);
  absl::StatusOr<SingleRobotQueries> b = CageQueries(4, 7, 3, CageEndpoints::kTcpInCage);
  absl::StatusOr<SingleRobotQueries> c = CageQueries(4, 8, 3, CageEndpoints::kTcpInCage);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok()) << a.status();
  ASSERT_EQ(a->problems.size(), 4u);
  ASSERT_EQ(a->motions.size(), 12u);
  ASSERT_EQ(a->team->size(), 1u);
  EXPECT_FALSE(a->team->world().empty());  // the cage's cylinders
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", a->team);
  for (std::size_t k = 0; k < a->problems.size(); ++k) {
    EXPECT_EQ(a->problems[k].start, b->problems[k].start);
    EXPECT_EQ(a->problems[k].goal, b->problems[k].goal);
    EXPECT_NE(a->problems[k].start, c->problems[k].start);
    EXPECT_NE(a->problems[k].start, a->problems[k].goal);
    EXPECT_TRUE(ValidateProblem(a->problems[k], *ss).ok()) << k;
  }
  for (const auto& [qa, qb] : a->motions) {
    EXPECT_TRUE(*ss->StateValid(0, qa));
    EXPECT_TRUE(*ss->StateValid(0, qb));
  }
  EXPECT_EQ(a->motions, b->motions);
}

TEST(CageQueriesTest, AnyValidEndpointsAreValidAndDifferFromTheScenarioRule) {
  const SingleRobotQueries any = *CageQueries(3, 7, 2, CageEndpoints::kAnyValid);
  const SingleRobotQueries tcp = *CageQueries(3, 7, 2, CageEndpoints::kTcpInCage);
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", any.team);
  for (std::size_t k = 0; k < any.problems.size(); ++k) {
    EXPECT_TRUE(ValidateProblem(any.problems[k], *ss).ok()) << k;
    EXPECT_NE(any.problems[k].start, tcp.problems[k].start);
  }
  EXPECT_EQ(any.motions.size(), 6u);
  EXPECT_EQ(*ParseCageEndpoints("any_valid"), CageEndpoints::kAnyValid);
  EXPECT_EQ(ParseCageEndpoints("inside").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(CageQueriesTest, RejectsBadCounts) {
  EXPECT_EQ(CageQueries(0, 1).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(CageQueries(1, 1, -1).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(TimeRrtConnectTest, SolvesTheQueriesAlikeOnBothSphereBackends) {
  const SingleRobotQueries q = *CageQueries(3, 1, 0);
  PlannerOptions o;
  o.time_limit_seconds = 30;
  absl::StatusOr<std::vector<QueryTiming>> v = TimeRrtConnect(q.problems, {}, o, "vamrmp", 2);
  absl::StatusOr<std::vector<QueryTiming>> s = TimeRrtConnect(q.problems, {}, o, "ss", 1);
  ASSERT_TRUE(v.ok() && s.ok()) << v.status() << s.status();
  ASSERT_EQ(v->size(), 3u);
  for (std::size_t k = 0; k < v->size(); ++k) {
    const QueryTiming& t = (*v)[k];
    ASSERT_TRUE(t.solved) << t.status;
    EXPECT_GT(t.seconds, 0);
    EXPECT_GT(t.cpu_seconds, 0);
    EXPECT_GT(t.validity_checks, 0u);
    EXPECT_GT(t.states_checked, 0u);
    EXPECT_EQ(t.path_timesteps, t.paths[0].size());
    std::unique_ptr<ValidationBackend> checker = *MakeValidationBackend("ss", q.team);
    EXPECT_TRUE(CheckSolution(q.problems[k], t.paths, *checker).ok());
    EXPECT_TRUE(IdenticalPaths(t.paths, (*s)[k].paths)) << k;
    // The same decisions (the states each backend checks differ: "ss" stops
    // at a collision state by state, "vamrmp" batch by batch).
    EXPECT_EQ(t.validity_checks, (*s)[k].validity_checks);
  }
}

TEST(TimeMotionsTest, CountsTheValidMotionsAsTheDiscretisedCheckDoes) {
  const SingleRobotQueries q = *CageQueries(5, 3, 4);
  absl::StatusOr<MotionTiming> v = TimeMotions(q.team, q.motions, "vamrmp", 2);
  ASSERT_TRUE(v.ok()) << v.status();
  // Reference: the scalar checker on the discretised path of each motion.
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", q.team);
  int valid = 0;
  for (const auto& [a, b] : q.motions) {
    const PathSet path = *DiscretiseCompositeMotion({a}, {b});
    valid += *ss->RobotMotionValid(0, path[0]);
  }
  EXPECT_EQ(v->valid, valid);
  EXPECT_GT(valid, 0);                                 // both answers occur
  EXPECT_LT(valid, static_cast<int>(q.motions.size()));
  EXPECT_GT(v->mean_seconds, 0);
}

TEST(TimeMotionsTest, ACoarserGridChecksThePathsItNames) {
  const SingleRobotQueries q = *CageQueries(5, 3, 4);
  absl::StatusOr<MotionTiming> v = TimeMotions(q.team, q.motions, "vamrmp", 1, 32);
  ASSERT_TRUE(v.ok()) << v.status();
  // Reference: the scalar checker state by state on the 32-per-unit grid
  // (a + (t / T)(b - a) in float, b itself at t = T).
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", q.team);
  int valid = 0;
  double states = 0;
  for (const auto& [a, b] : q.motions) {
    double d = 0;
    for (std::size_t j = 0; j < a.size(); ++j) d += (double(b[j]) - a[j]) * (double(b[j]) - a[j]);
    const int steps = std::max(1, static_cast<int>(std::ceil(32 * std::sqrt(d))));
    bool free = true;
    std::vector<float> s(a.size());
    for (int t = 0; t <= steps && free; ++t) {
      const float f = static_cast<float>(t) / static_cast<float>(steps);
      for (std::size_t j = 0; j < a.size(); ++j) {
        s[j] = t == steps ? b[j] : a[j] + f * (b[j] - a[j]);
      }
      free = *ss->StateValid(0, s);
    }
    valid += free;
    states += steps + 1;
  }
  EXPECT_EQ(v->valid, valid);
  EXPECT_DOUBLE_EQ(v->mean_states, states / q.motions.size());
  // The paper's grid has about 4x the states.
  absl::StatusOr<MotionTiming> fine = TimeMotions(q.team, q.motions, "vamrmp", 1);
  ASSERT_TRUE(fine.ok()) << fine.status();
  EXPECT_GT(fine->mean_states, 3.5 * v->mean_states);
}

TEST(TimeMotionsTest, RejectsBadInput) {
  const SingleRobotQueries q = *CageQueries(1, 3, 1);
  EXPECT_EQ(TimeMotions(q.team, q.motions, "gpu", 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(TimeMotions(q.team, q.motions, "vamrmp", 0).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(TimeMotions(q.team, {}, "vamrmp", 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(TimeMotions(q.team, q.motions, "vamrmp", 1, -1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(TimeMotions(q.team, q.motions, "vamrmp", 1, std::nan("")).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(TimeMotions(q.team, q.motions, "vamrmp", 1, 1e12).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(TimeMotions(q.team, q.motions, "vamrmp", 1, HUGE_VAL).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(TimeRrtConnect(q.problems, {.range = 0}, {}, "vamrmp", 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace vamrmp
