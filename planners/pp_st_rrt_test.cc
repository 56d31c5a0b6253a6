#include "planners/pp_st_rrt.h"

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/solution_checker.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace {

using planners_testing::DiscSwap;
using planners_testing::PandaRing;
using planners_testing::RandomProblem;

PlannerOptions Options(uint64_t seed) { return planners_testing::CappedOptions(seed, 200000); }

PpStRrtParams Range(double range) {
  PpStRrtParams p;
  p.range = range;
  return p;
}

void ExpectSolvedIdentically(const PlanningProblem& p, const PpStRrtParams& params, uint64_t seed) {
  PpStRrtPlanner planner(params);
  planners_testing::SphereBackends be(p.team);
  planners_testing::ExpectSolvedIdentically(planner, p, Options(seed), *be.vamrmp, *be.ss);
}

TEST(PpStRrtTest, SolvesDiscSwaps) {
  // Head-on swaps: every robot after the first must dodge or wait.
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 6u); ++seed) {
    ExpectSolvedIdentically(DiscSwap(4, /*obstacle=*/true), Range(3.0), seed);
    ExpectSolvedIdentically(DiscSwap(2), Range(3.0), seed);
  }
}

TEST(PpStRrtTest, SolvesPandas) {
  const std::shared_ptr<const Team> team = PandaRing(3);
  planners_testing::SphereBackends be(team);
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 4u); ++seed) {
    ExpectSolvedIdentically(RandomProblem(team, seed, *be.vamrmp), {}, seed);
  }
}

TEST(PpStRrtTest, WaitsAtTheGoalOnlyWhereItIsSafe) {
  // Robot 0's goal lies on robot 1's straight route. Whatever the order,
  // the solution must not park a robot in the other's way while it moves.
  PlanningProblem p = DiscSwap(2);
  p.start = {{-2, 0}, {0, -3}};
  p.goal = {{0, 0}, {0, 3}};
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
    const PlanResult r = PpStRrtPlanner(Range(3.0)).Plan(p, Options(seed), *mv);
    ASSERT_TRUE(r.solved()) << r.status;
    EXPECT_TRUE(planners_testing::CheckWithSs(p, r.paths).ok())
        << planners_testing::CheckWithSs(p, r.paths);
  }
}

TEST(PpStRrtTest, PriorityOrderPutsPandasFirst) {
  std::vector<TeamMember> robots;
  const RobotModel ball = *FlyingSphereModel(0.06f);
  for (int k = 0; k < 3; ++k) robots.push_back({ball, Mount()});
  robots.push_back({PandaModel(), Mount::Floor({0, 0.7f, 0})});
  robots.push_back({ball, Mount()});
  robots.push_back({PandaModel(), Mount::Floor({0, -0.7f, 0})});
  const std::shared_ptr<const Team> team = *Team::Create(std::move(robots), Environment());
  bool saw_both_panda_orders[2] = {false, false};
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    const std::vector<int> order = SamplePriorityOrder(*team, rng);
    ASSERT_EQ(order.size(), 6u);
    EXPECT_TRUE((order[0] == 3 && order[1] == 5) || (order[0] == 5 && order[1] == 3));
    saw_both_panda_orders[order[0] == 3] = true;
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  }
  EXPECT_TRUE(saw_both_panda_orders[0] && saw_both_panda_orders[1]);
}

TEST(PpStRrtTest, HonoursTheTimeLimit) {
  const PlanningProblem p = planners_testing::WalledDiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerOptions o;
  o.time_limit_seconds = 0.2;
  PlanResult r;
  const double cpu = planners_testing::CpuSecondsOf([&] { r = PpStRrtPlanner().Plan(p, o, *mv); });
  EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
  EXPECT_LT(cpu, 0.2 + 0.05);
}

TEST(PpStRrtTest, RejectsInvalidInputBeforeAnySearch) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlanningProblem bad = p;
  bad.start[2] = {0, 0.3f};
  PlanResult r = PpStRrtPlanner().Plan(bad, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status.message().find("start: robot 2"), absl::string_view::npos) << r.status;
  EXPECT_EQ(r.stats.iterations, 0u);
  bad = p;
  bad.goal[0] = {1, 2, 3};
  r = PpStRrtPlanner().Plan(bad, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  PpStRrtParams params;
  params.bound_growth = 1.0;
  r = PpStRrtPlanner(params).Plan(p, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace vamrmp
