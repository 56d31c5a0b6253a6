#include "planners/ompl/ompl_planner.h"

#include <algorithm>
#include <memory>

#include "experiments/timing.h"
#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/solution_checker.h"
#include "primitives/baselines/sequential_sphere.h"
#include "primitives/backends.h"
#include "primitives/motion_validation.h"

namespace vamrmp {
namespace {

using planners_testing::CheckWithSs;
using planners_testing::DiscSwap;
using planners_testing::PandaRing;
using planners_testing::RandomProblem;
using planners_testing::WalledDiscSwap;

TEST(OmplPlannerTest, EveryAlgorithmSolvesASinglePandaProblemThatPassesTheChecker) {
  const std::shared_ptr<const Team> team = PandaRing(1);
  const PlanningProblem p = RandomProblem(team, 4, **MakeValidationBackend("ss", team));
  for (OmplAlgorithm a : {OmplAlgorithm::kRrtConnect, OmplAlgorithm::kPrm, OmplAlgorithm::kKpiece1}) {
    OmplPlanner planner({.algorithm = a});
    std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(p.team);
    const PlanResult r = planner.Plan(p, {.seed = 2, .time_limit_seconds = 20}, *mv);
    ASSERT_TRUE(r.solved()) << OmplAlgorithmName(a) << ": " << r.status;
    EXPECT_TRUE(CheckWithSs(p, r.paths).ok()) << OmplAlgorithmName(a) << ": "
                                                << CheckWithSs(p, r.paths);
    EXPECT_GT(r.stats.primitives.total_calls(), 0u);
  }
}

TEST(OmplPlannerTest, RrtConnectIsReproducibleAndIdenticalOnBothSphereBackends) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  const PlanningProblem p = RandomProblem(team, 9, **MakeValidationBackend("ss", team));
  OmplPlanner planner;
  std::unique_ptr<ValidationBackend> vamrmp = MakeVamrmpBackend(p.team);
  std::unique_ptr<ValidationBackend> ss = MakeSequentialSphereBackend(p.team);
  const PlannerOptions o{.seed = 5, .time_limit_seconds = 60};
  const PlanResult a = planner.Plan(p, o, *vamrmp);
  ASSERT_TRUE(a.solved()) << a.status;
  EXPECT_TRUE(CheckWithSs(p, a.paths).ok()) << CheckWithSs(p, a.paths);
  const PlanResult b = planner.Plan(p, o, *ss);
  ASSERT_TRUE(b.solved()) << b.status;
  EXPECT_TRUE(IdenticalPaths(a.paths, b.paths));
  EXPECT_EQ(a.stats.primitives.total_calls(), b.stats.primitives.total_calls());
}

TEST(OmplPlannerTest, ATeamPlansInTheCompoundSpace) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  OmplPlanner planner;
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(p.team);
  const PlanResult r = planner.Plan(p, {.seed = 1, .time_limit_seconds = 30}, *mv);
  ASSERT_TRUE(r.solved()) << r.status;
  EXPECT_TRUE(CheckWithSs(p, r.paths).ok()) << CheckWithSs(p, r.paths);
  EXPECT_GT(r.stats.primitives.mv_calls, 0u);
}

TEST(OmplPlannerTest, HonoursTheTimeLimitOnAnUnsolvableProblem) {
  const PlanningProblem p = WalledDiscSwap(2);
  OmplPlanner planner;
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(p.team);
  const double cpu_start = ThreadCpuSeconds();
  const PlanResult r = planner.Plan(p, {.seed = 1, .time_limit_seconds = 0.3}, *mv);
  const double cpu_seconds = ThreadCpuSeconds() - cpu_start;
  EXPECT_FALSE(r.solved());
  EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
  // An overrun counts only if the planner also spent it on the CPU: wall
  // time alone grows whenever a busy machine (CI runs tests in parallel on
  // two cores) takes the core away (0.66 s of wall time in one CI run).
  EXPECT_LT(std::min(r.stats.wall_seconds, cpu_seconds), 0.3 + 0.2)
      << "wall " << r.stats.wall_seconds << " s, CPU " << cpu_seconds << " s";
}

TEST(OmplPlannerTest, RejectsAnInvalidStartBeforeSearching) {
  PlanningProblem p = DiscSwap(2);
  p.start[1] = p.start[0];  // two discs in one place
  OmplPlanner planner;
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(p.team);
  const PlanResult r = planner.Plan(p, {.seed = 1}, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument) << r.status;
  EXPECT_EQ(r.stats.nodes, 0u);
  OmplPlanner kpiece({.algorithm = OmplAlgorithm::kKpiece1});
  const PlanningProblem team = DiscSwap(2);
  std::unique_ptr<ValidationBackend> team_mv = MakeVamrmpBackend(team.team);
  const PlanResult k = kpiece.Plan(team, {}, *team_mv);
  EXPECT_EQ(k.status.code(), absl::StatusCode::kInvalidArgument) << k.status;
  EXPECT_NE(k.status.message().find("single robots only"), absl::string_view::npos) << k.status;
  OmplPlanner bad({.range = -1});
  EXPECT_EQ(bad.Plan(DiscSwap(2), {}, *mv).status.code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace vamrmp
