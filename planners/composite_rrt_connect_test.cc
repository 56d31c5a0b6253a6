#include "planners/composite_rrt_connect.h"

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/solution_checker.h"

namespace vamrmp {
namespace {

using planners_testing::DiscSwap;
using planners_testing::PandaRing;
using planners_testing::RandomProblem;

PlannerOptions Options(uint64_t seed) { return planners_testing::CappedOptions(seed, 100000); }

CompositeRrtConnectParams CompositeRange(double range) {
  CompositeRrtConnectParams params;
  params.range = range;
  return params;
}

// Solved, checked, reproducible, identical with both sphere backends, and
// every edge went through MotionValidation.
void ExpectSolvedIdentically(const PlanningProblem& p, const CompositeRrtConnectParams& params,
                             uint64_t seed) {
  CompositeRrtConnectPlanner planner(params);
  planners_testing::SphereBackends be(p.team);
  const PlanResult a =
      planners_testing::ExpectSolvedIdentically(planner, p, Options(seed), *be.vamrmp, *be.ss);
  EXPECT_GT(a.stats.primitives.mv_calls, 0u);
}

TEST(CompositeRrtConnectTest, SolvesADiscSwap) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 5u); ++seed) {
    ExpectSolvedIdentically(p, CompositeRange(4.0), seed);
  }
}

TEST(CompositeRrtConnectTest, SolvesTwoPandas) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  planners_testing::SphereBackends be(team);
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 5u); ++seed) {
    ExpectSolvedIdentically(RandomProblem(team, seed, *be.vamrmp), {}, seed);
  }
}

TEST(CompositeRrtConnectTest, TriesTheDirectEdgeFirst) {
  PlanningProblem p = DiscSwap(2);
  p.goal = {{-1, -3}, {1, 3}};  // a free straight motion
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  const PlanResult r = CompositeRrtConnectPlanner().Plan(p, Options(1), *mv);
  ASSERT_TRUE(r.solved()) << r.status;
  EXPECT_EQ(r.stats.primitives.mv_calls, 2u);  // Plan's endpoint check and the direct edge
  EXPECT_EQ(r.paths[0].size(), 129u);          // |(-1, 0)| = 1 unit = 128 timesteps
  EXPECT_TRUE(IdenticalPaths(r.paths, *DiscretiseCompositeMotion(p.start, p.goal)));
}

TEST(CompositeRrtConnectTest, HonoursTheTimeLimit) {
  const PlanningProblem p = planners_testing::WalledDiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerOptions o;
  o.time_limit_seconds = 0.2;
  PlanResult r;
  const double cpu =
      planners_testing::CpuSecondsOf([&] { r = CompositeRrtConnectPlanner().Plan(p, o, *mv); });
  EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
  EXPECT_LT(cpu, 0.2 + 0.05);
  EXPECT_GT(r.stats.iterations, 10u);
}

TEST(CompositeRrtConnectTest, RejectsInvalidInputBeforeAnySearch) {
  PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  CompositeRrtConnectPlanner planner;
  PlanningProblem bad = p;
  bad.goal[0] = {0.2f, 0.1f};  // in the obstacle
  PlanResult r = planner.Plan(bad, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status.message().find("goal: robot 0"), absl::string_view::npos) << r.status;
  EXPECT_EQ(r.stats.iterations, 0u);
  bad = p;
  bad.start[3] = {6, 0};
  r = planner.Plan(bad, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(r.stats.iterations, 0u);
  bad = p;
  bad.start[3] = {1};
  r = planner.Plan(bad, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(r.stats.primitives.mv_calls, 0u);
  r = CompositeRrtConnectPlanner(CompositeRange(-1)).Plan(p, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
}

TEST(CompositeRrtConnectTest, ReportsTheIterationCap) {
  const PlanningProblem p = planners_testing::WalledDiscSwap(2);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerOptions o = Options(1);
  o.max_iterations = 50;
  const PlanResult r = CompositeRrtConnectPlanner().Plan(p, o, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kResourceExhausted) << r.status;
  EXPECT_EQ(r.stats.iterations, 50u);
}

// The way ARC calls it: robots {1, 2} of a four-disc team as a sub-team,
// inside the outer search's context (same generator and statistics), with
// an iteration budget of their own.
TEST(CompositeRrtConnectTest, PlansASubTeamInsideAnotherSearch) {
  const PlanningProblem full = DiscSwap(4, /*obstacle=*/true);
  PlanningProblem sub;
  std::vector<TeamMember> members;
  for (const int i : {1, 2}) {
    members.push_back({full.team->model(i), full.team->mount(i)});
    sub.start.push_back(full.start[i]);
    sub.goal.push_back(full.goal[i]);
  }
  Environment env;
  ASSERT_TRUE(env.AddSphere({{0, 0, 0}, 0.5f}).ok());
  sub.team = *Team::Create(std::move(members), std::move(env));

  planners_testing::SphereBackends outer(full.team), inner(sub.team);
  PlannerStats stats;
  MeteredBackend metered(*outer.vamrmp, &stats.primitives);
  MeteredBackend sub_metered(*inner.vamrmp, &stats.primitives);
  Rng rng(3);
  const PlannerOptions o = Options(3);
  const SearchContext ctx(o, Deadline(60), metered, rng, stats);
  stats.iterations = 7;  // what the outer search had spent
  PathSet local;
  const absl::Status s = PlanCompositeRrtConnect(ctx.WithBackend(sub_metered), sub.start, sub.goal,
                                                 CompositeRange(4.0), &local);
  ASSERT_TRUE(s.ok()) << s;
  ASSERT_EQ(local.size(), 2u);
  EXPECT_EQ(local[0].size(), local[1].size());
  const absl::Status check = CheckSolution(sub, local, *inner.ss);
  EXPECT_TRUE(check.ok()) << check;
  EXPECT_GT(stats.iterations, 7u);
  EXPECT_GT(stats.primitives.mv_calls, 0u);

  // Robots 0 and 1 of a walled swap cannot meet their goals: the budget ends it.
  const PlanningProblem walled = planners_testing::WalledDiscSwap(2);
  planners_testing::SphereBackends wall(walled.team);
  MeteredBackend wall_metered(*wall.vamrmp, &stats.primitives);
  const uint64_t before = stats.iterations;
  const absl::Status budget = PlanCompositeRrtConnect(
      ctx.WithBackend(wall_metered).WithIterationBudget(40), walled.start, walled.goal, {}, &local);
  EXPECT_EQ(budget.code(), absl::StatusCode::kResourceExhausted) << budget;
  EXPECT_EQ(stats.iterations, before + 40);
}

}  // namespace
}  // namespace vamrmp
