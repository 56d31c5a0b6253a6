#include "planners/st_cbs.h"

#include <set>
#include <vector>

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace {

using planners_testing::CheckWithSs;
using planners_testing::DiscSwap;
using planners_testing::PandaRing;
using planners_testing::RandomProblem;

PlannerOptions Options(uint64_t seed) { return planners_testing::CappedOptions(seed, 400000); }

StCbsParams Range(double range) {
  StCbsParams p;
  p.range = range;
  return p;
}

// Brute force with the scalar "ss" backend on a two-robot team: robot
// `robot` at `q` and robot `other` at `q_other` touch.
bool Touch(const PlanningProblem& p, int robot, const float* q, int other, const float* q_other) {
  EXPECT_EQ(p.team->size(), 2u);
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", p.team);
  PathSet states;
  for (int i = 0; i < 2; ++i) {
    RobotPath s(p.team->dimensions()[i]);
    s.Append(i == robot ? q : q_other);
    states.push_back(std::move(s));
  }
  EXPECT_NE(robot, other);
  MvOptions o;
  o.check_environment = false;
  return !*ss->MotionValidation(states, o);
}

// Every timestep of every constraint on `robot`, checked one by one against
// `path` (padded) with Touch.
int ViolatedTimesteps(const PlanningProblem& p, int robot, const RobotPath& path,
                      const std::vector<StConstraint>& constraints) {
  int violated = 0;
  for (const StConstraint& c : constraints) {
    if (c.robot != robot) continue;
    for (std::size_t t = c.lo; t <= c.hi(); ++t) {
      violated += Touch(p, robot, path.StateAt(t), c.other, c.states.StateAt(t - c.lo));
    }
  }
  return violated;
}

RobotPath Straight(const std::vector<float>& a, const std::vector<float>& b) {
  RobotPath path(static_cast<int>(a.size()));
  path.Append(a.data());
  path.AppendMotion(b.data(), MotionTimesteps(a, b));
  return path;
}

void ExpectSolvedIdentically(const PlanningProblem& p, const StCbsParams& params, uint64_t seed) {
  planners_testing::SphereBackends b(p.team);
  StCbsPlanner planner(params);
  planners_testing::ExpectSolvedIdentically(planner, p, Options(seed), *b.vamrmp, *b.ss);
}

TEST(StCbsTest, SolvesDiscSwapsIdentically) {
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 5u); ++seed) {
    ExpectSolvedIdentically(DiscSwap(2), Range(3.0), seed);
    ExpectSolvedIdentically(DiscSwap(4, /*obstacle=*/true), Range(3.0), seed);
  }
}

TEST(StCbsTest, SolvesPandas) {
  const std::shared_ptr<const Team> team = PandaRing(3);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", team);
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 3u); ++seed) {
    ExpectSolvedIdentically(RandomProblem(team, seed, *mv), {}, seed);
  }
}

TEST(StCbsTest, SolvesWithFcl) {
  const PlanningProblem p = DiscSwap(2);
  std::unique_ptr<ValidationBackend> fcl = *MakeValidationBackend("fcl", p.team);
  StCbsPlanner planner(Range(3.0));
  const PlanResult r = planner.Plan(p, Options(3), *fcl);
  ASSERT_TRUE(r.solved()) << r.status;
  EXPECT_TRUE(CheckWithSs(p, r.paths).ok()) << CheckWithSs(p, r.paths);
  EXPECT_GT(r.stats.primitives.ffc_calls, 1u);
  EXPECT_GE(planner.last_run().ct_nodes_expanded, 2u);
}

TEST(StCbsTest, BranchesOnASwapAndTheConstrainedRobotAvoidsTheConstraint) {
  // Two discs head-on: each alone goes straight, so the root's paths
  // collide and only a constraint can separate them.
  const PlanningProblem p = DiscSwap(2);
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
    StCbsPlanner planner(Range(3.0));
    const PlanResult r = planner.Plan(p, Options(seed), *mv);
    ASSERT_TRUE(r.solved()) << r.status;
    EXPECT_TRUE(CheckWithSs(p, r.paths).ok()) << CheckWithSs(p, r.paths);
    const StCbsTrace& trace = planner.last_run();
    EXPECT_GE(trace.ct_nodes_expanded, 2u);
    EXPECT_GE(trace.ct_nodes_generated, 3u);
    ASSERT_FALSE(trace.solution_constraints.empty());
    // The first constraint came from the root's straight paths: the
    // constrained robot's straight path breaks it (so the check below can
    // fail), its planned path does not, nor does it break any other.
    const StConstraint& first = trace.solution_constraints[0];
    const int k = first.robot;
    EXPECT_EQ(first.other, 1 - k);
    EXPECT_GT(ViolatedTimesteps(p, k, Straight(p.start[k], p.goal[k]), {first}), 0);
    for (int robot = 0; robot < 2; ++robot) {
      EXPECT_EQ(ViolatedTimesteps(p, robot, r.paths[robot], trace.solution_constraints), 0)
          << "robot " << robot << ", seed " << seed;
      EXPECT_TRUE(*PathClearsConstraints(robot, r.paths[robot], trace.solution_constraints, *mv));
    }
    EXPECT_FALSE(*PathClearsConstraints(k, Straight(p.start[k], p.goal[k]), {first}, *mv));
  }
}

TEST(StCbsTest, ARobotAtItsGoalMustClearLaterConstraints) {
  // Robot 0 goes (0, -3) -> (0, 3) in 768 timesteps. Robot 1 sits on that
  // goal during [900, 910]: a path that arrives first and waits there
  // breaks the constraint although its own states end before it.
  const PlanningProblem p = DiscSwap(2);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  StConstraint on_goal;
  on_goal.robot = 0;
  on_goal.other = 1;
  on_goal.lo = 900;
  on_goal.states = RobotPath(2);
  for (int k = 0; k <= 10; ++k) on_goal.states.Append(p.goal[0].data());
  StConstraint far_away = on_goal;
  far_away.states = RobotPath(2);
  const float corner[2] = {4.5f, 4.5f};
  for (int k = 0; k <= 10; ++k) far_away.states.Append(corner);

  const RobotPath straight = Straight(p.start[0], p.goal[0]);
  ASSERT_EQ(straight.size(), 769u);
  EXPECT_FALSE(*PathClearsConstraints(0, straight, {on_goal}, *mv));
  EXPECT_TRUE(*PathClearsConstraints(0, straight, {far_away}, *mv));
  EXPECT_GT(ViolatedTimesteps(p, 0, straight, {on_goal}), 0);

  for (uint64_t seed = 1; seed <= 3; ++seed) {
    PlannerStats stats;
    MeteredBackend metered(*mv, &stats.primitives);
    Rng rng(seed);
    const PlannerOptions o = Options(seed);
    const SearchContext ctx(o, Deadline(60), metered, rng, stats);
    RobotPath found(2);
    const absl::Status s =
        PlanRobotUnderConstraints(ctx, 0, p.start[0], p.goal[0], {on_goal}, Range(3.0), 0, &found);
    ASSERT_TRUE(s.ok()) << s;
    const RobotPath* path = &found;
    EXPECT_GT(path->size(), 911u);  // arrives after the window
    EXPECT_EQ(ViolatedTimesteps(p, 0, *path, {on_goal}), 0);
    const float* last = path->StateAt(path->size() - 1);
    EXPECT_EQ(std::vector<float>(last, last + 2), p.goal[0]);
  }
}

TEST(StCbsTest, DeterministicPerSeed) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  std::vector<PathSet> results;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    StCbsPlanner planner(Range(3.0));
    const PlanResult a = planner.Plan(p, Options(seed), *mv);
    const uint64_t expanded = planner.last_run().ct_nodes_expanded;
    const PlanResult b = planner.Plan(p, Options(seed), *mv);
    ASSERT_TRUE(a.solved() && b.solved()) << a.status << b.status;
    EXPECT_TRUE(IdenticalPaths(a.paths, b.paths));
    EXPECT_EQ(a.stats.iterations, b.stats.iterations);
    EXPECT_EQ(planner.last_run().ct_nodes_expanded, expanded);
    results.push_back(a.paths);
  }
  // The seed is used: not every seed gives the same paths.
  bool differ = false;
  for (const PathSet& r : results) differ |= !IdenticalPaths(r, results[0]);
  EXPECT_TRUE(differ);
}

TEST(StCbsTest, AnEmptyOpenListIsAClearFailure) {
  // Two discs on a segment just longer than both together, each against
  // its end of the segment, swap: each alone goes straight, but neither can
  // back away from the other, so every child's re-plan fails.
  const RobotModel disc = *MobileSphereModel(0.25f, {-0.26f, 0.0f}, {0.26f, 0.001f});
  PlanningProblem p;
  p.team = *Team::Create({{disc, Mount()}, {disc, Mount()}}, Environment());
  p.start = {{-0.26f, 0.0f}, {0.26f, 0.0f}};
  p.goal = {{0.26f, 0.0f}, {-0.26f, 0.0f}};
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  StCbsParams params;
  params.replan_samples = 300;
  StCbsPlanner planner(params);
  const PlanResult r = planner.Plan(p, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kNotFound) << r.status;
  EXPECT_NE(r.status.message().find("open list emptied"), absl::string_view::npos) << r.status;
  EXPECT_EQ(planner.last_run().ct_nodes_expanded, 1u);
  EXPECT_EQ(planner.last_run().replans_failed, 2u);
}

TEST(StCbsTest, CapsTheConstraintTree) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  StCbsParams params = Range(3.0);
  params.max_ct_nodes = 1;  // the root only: its conflict cannot branch
  const PlanResult r = StCbsPlanner(params).Plan(p, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kResourceExhausted) << r.status;
  EXPECT_NE(r.status.message().find("constraint-tree node cap 1"), absl::string_view::npos)
      << r.status;
}

TEST(StCbsTest, HonoursTheTimeLimit) {
  const PlanningProblem p = planners_testing::WalledDiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerOptions o;
  o.time_limit_seconds = 0.2;
  PlanResult r;
  const double cpu = planners_testing::CpuSecondsOf([&] { r = StCbsPlanner().Plan(p, o, *mv); });
  EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
  EXPECT_LT(cpu, 0.2 + 0.05);
}

TEST(StCbsTest, HonoursTheTimeLimitInsideTheConstraintTree) {
  // Sixteen discs swapping rows: the root is planned at once, so the limit
  // falls while the constraint tree is searched.
  const PlanningProblem p = DiscSwap(16);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  for (const double limit : {0.05, 0.2}) {
    PlannerOptions o;
    o.time_limit_seconds = limit;
    StCbsPlanner planner(Range(3.0));
    PlanResult r;
    const double cpu = planners_testing::CpuSecondsOf([&] { r = planner.Plan(p, o, *mv); });
    EXPECT_LT(cpu, limit + 0.05);
    if (!r.solved()) {
      EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
      EXPECT_GE(planner.last_run().ct_nodes_expanded, 1u);
    }
  }
}

TEST(StCbsTest, RejectsInvalidInputBeforeAnySearch) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlanningProblem bad = p;
  bad.start[2] = {0, 0.3f};
  PlanResult r = StCbsPlanner().Plan(bad, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status.message().find("start: robot 2"), absl::string_view::npos) << r.status;
  EXPECT_EQ(r.stats.iterations, 0u);
  // Found by Plan's endpoint check, one MotionValidation, before any search.
  EXPECT_EQ(r.stats.primitives.total_calls(), 1u);
  EXPECT_EQ(r.stats.primitives.mv_calls, 1u);
  bad = p;
  bad.goal[0] = {1, 2, 3};
  r = StCbsPlanner().Plan(bad, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(r.stats.iterations, 0u);
  StCbsParams params;
  params.window = -1;
  r = StCbsPlanner(params).Plan(p, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status.message().find("window"), absl::string_view::npos) << r.status;
  params.window = 1 << 20;
  EXPECT_EQ(StCbsPlanner(params).Plan(p, Options(1), *mv).status.code(),
            absl::StatusCode::kInvalidArgument);
  StConstraint self;
  self.robot = 1;
  self.other = 1;
  self.states = RobotPath(2);
  self.states.Append(p.start[1].data());
  PlannerStats stats;
  MeteredBackend metered(*mv, &stats.primitives);
  Rng rng(1);
  const PlannerOptions o = Options(1);
  const SearchContext ctx(o, Deadline(60), metered, rng, stats);
  RobotPath path(2);
  EXPECT_EQ(PlanRobotUnderConstraints(ctx, 1, p.start[1], p.goal[1], {self}, {}, 0, &path).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(PathClearsConstraints(7, Straight(p.start[1], p.goal[1]), {}, *mv).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(StCbsTest, TheRegistryMakesIt) {
  absl::StatusOr<std::unique_ptr<Planner>> made = MakePlanner("st_cbs", {{"window", 4}});
  ASSERT_TRUE(made.ok()) << made.status();
  EXPECT_EQ((*made)->name(), "st_cbs");
  const PlanningProblem p = DiscSwap(2);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  const PlanResult r = (*made)->Plan(p, Options(2), *mv);
  ASSERT_TRUE(r.solved()) << r.status;
  EXPECT_TRUE(CheckWithSs(p, r.paths).ok());
  EXPECT_FALSE(MakePlanner("st_cbs", {{"window", 2.5}}).ok());
  EXPECT_FALSE(MakePlanner("st_cbs", {{"goal_roots_per_batch", 2}}).ok());
}

}  // namespace
}  // namespace vamrmp
