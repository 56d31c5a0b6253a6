#include "planners/rrt_connect.h"

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/solution_checker.h"

namespace vamrmp {
namespace {

using planners_testing::PandaRing;
using planners_testing::RandomProblem;

TEST(RrtConnectTest, SolvesSinglePandaQueriesDeterministically) {
  const int queries = planners_testing::kSanitizer ? 3 : 20;
  const std::shared_ptr<const Team> team = PandaRing(1);
  std::unique_ptr<ValidationBackend> vamrmp = *MakeValidationBackend("vamrmp", team);
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", team);
  RrtConnectPlanner planner;
  PlannerOptions o;
  o.time_limit_seconds = 20;
  o.max_iterations = 200000;
  for (int q = 0; q < queries; ++q) {
    const PlanningProblem p = RandomProblem(team, 100 + q, *vamrmp);
    o.seed = q;
    const PlanResult a = planner.Plan(p, o, *vamrmp);
    ASSERT_TRUE(a.solved()) << a.status;
    const absl::Status check = CheckSolution(p, a.paths, *ss);
    EXPECT_TRUE(check.ok()) << check;
    const PlanResult again = planner.Plan(p, o, *vamrmp);
    EXPECT_TRUE(IdenticalPaths(a.paths, again.paths));
    const PlanResult b = planner.Plan(p, o, *ss);
    ASSERT_TRUE(b.solved()) << b.status;
    EXPECT_TRUE(IdenticalPaths(a.paths, b.paths)) << "query " << q;
    EXPECT_EQ(a.stats.iterations, b.stats.iterations);
    EXPECT_GT(a.stats.primitives.robot_motion_calls, 0u);
  }
}

TEST(RrtConnectTest, RejectsTeamsOfMoreThanOneRobot) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", team);
  const PlanningProblem p = RandomProblem(team, 1, *mv);
  const PlanResult r = RrtConnectPlanner().Plan(p, {}, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
}

TEST(RrtConnectTest, PlansOneRobotOfATeam) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", team);
  const PlanningProblem p = RandomProblem(team, 3, *mv);
  PlannerStats stats;
  MeteredBackend metered(*mv, &stats.primitives);
  Rng rng(5);
  const PlannerOptions o;
  const SearchContext ctx(o, Deadline(10), metered, rng, stats);
  RobotPath path(7);
  const absl::Status s = PlanRobotRrtConnect(ctx, 1, p.start[1], p.goal[1], {}, &path);
  ASSERT_TRUE(s.ok()) << s;
  EXPECT_GT(stats.iterations, 0u);
  EXPECT_GT(stats.primitives.robot_motion_calls, 0u);
  EXPECT_EQ(path.StateAt(0)[0], p.start[1][0]);
  for (std::size_t t = 0; t < path.size(); ++t) {
    EXPECT_TRUE(*mv->StateValid(1, {path.StateAt(t), 7}));
  }
  EXPECT_EQ(path.StateAt(path.size() - 1)[6], p.goal[1][6]);
}

}  // namespace
}  // namespace vamrmp
