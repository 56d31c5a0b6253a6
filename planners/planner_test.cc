#include "planners/planner.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace {

using planners_testing::DiscSwap;

TEST(ValidateProblemTest, AcceptsAValidProblem) {
  const PlanningProblem p = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  EXPECT_TRUE(ValidateProblem(p, *mv).ok());
}

TEST(ValidateProblemTest, RejectsWrongDimensionNanAndBounds) {
  PlanningProblem p = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlanningProblem bad = p;
  bad.start[2] = {1.0f, 2.0f, 3.0f};
  absl::Status s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("start"), absl::string_view::npos) << s;
  bad = p;
  bad.goal[1][0] = std::numeric_limits<float>::quiet_NaN();
  s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("goal"), absl::string_view::npos) << s;
  bad = p;
  bad.goal[3][1] = 7.5f;  // bounds are [-5, 5]
  s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("7.5"), absl::string_view::npos) << s;
  bad = p;
  bad.start.pop_back();
  EXPECT_EQ(ValidateProblem(bad, *mv).code(), absl::StatusCode::kInvalidArgument);
}

// Start and goal are checked together first (ValidateProblem's fast path);
// the message still names the first failure in the order start (robots,
// then pairs), goal (robots, then pairs), on every backend.
TEST(ValidateProblemTest, RejectsCollisions) {
  PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  for (const char* backend : {"vamrmp", "ss"}) {
    SCOPED_TRACE(backend);
    std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend(backend, p.team);
    EXPECT_TRUE(ValidateProblem(p, *mv).ok());
    auto expect_error = [&](const PlanningProblem& bad, const std::string& text) {
      const absl::Status s = ValidateProblem(bad, *mv);
      EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << text;
      EXPECT_NE(s.message().find(text), absl::string_view::npos) << s;
    };
    PlanningProblem bad = p;
    bad.start[1] = {0.1f, 0.0f};  // inside the obstacle at the origin
    expect_error(bad, "start: robot 1");
    bad = p;
    bad.goal[3] = bad.goal[2];  // two discs on the same spot
    expect_error(bad, "goal: robots 2 and 3 collide");
    bad = p;
    bad.goal[0] = {0.0f, 0.1f};
    expect_error(bad, "goal: robot 0");
    bad = p;
    bad.start[1] = bad.start[0];
    expect_error(bad, "start: robots 0 and 1 collide");
    bad.goal[2] = {0.1f, 0.0f};  // the start's pair is still reported first
    expect_error(bad, "start: robots 0 and 1 collide");
  }
}

TEST(ValidateProblemTest, RejectsABackendOfAnotherTeam) {
  const PlanningProblem p = DiscSwap(4);
  const PlanningProblem q = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", q.team);
  EXPECT_EQ(ValidateProblem(p, *mv).code(), absl::StatusCode::kInvalidArgument);
  PlanningProblem none = p;
  none.team = nullptr;
  EXPECT_EQ(ValidateProblem(none, *mv).code(), absl::StatusCode::kInvalidArgument);
}

TEST(ValidateOptionsTest, RejectsNonPositiveLimits) {
  PlannerOptions o;
  EXPECT_TRUE(ValidateOptions(o).ok());
  o.time_limit_seconds = 0;
  EXPECT_FALSE(ValidateOptions(o).ok());
  o.time_limit_seconds = std::nan("");
  EXPECT_FALSE(ValidateOptions(o).ok());
  o.time_limit_seconds = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(ValidateOptions(o).ok());
  EXPECT_FALSE(Deadline(o.time_limit_seconds).Expired());
}

TEST(PadToCommonLengthTest, PadsWithTheLastState) {
  PathSet paths;
  paths.push_back(*RobotPath::FromStates(2, {0, 0, 1, 1}));
  paths.push_back(*RobotPath::FromStates(1, {5, 6, 7, 8}));
  PadToCommonLength(&paths);
  ASSERT_EQ(paths[0].size(), 4u);
  EXPECT_EQ(paths[0].StateAt(3)[0], 1.0f);
  EXPECT_EQ(paths[1].size(), 4u);
}

// A planner whose search is scripted by the test: it records its calls and
// returns the straight motion (or whatever `mangle` makes of it).
class ScriptedPlanner : public Planner {
 public:
  std::string name() const override { return "scripted"; }
  int calls = 0;
  bool bad_params = false;
  float first_draw = -1;
  std::function<void(PathSet*)> mangle = [](PathSet*) {};

 private:
  absl::Status DoCheckParams() const override {
    return bad_params ? absl::InvalidArgumentError("scripted: bad") : absl::OkStatus();
  }
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                      PathSet* paths) override {
    ++calls;
    first_draw = ctx.rng().Uniform01();
    ++ctx.stats().iterations;
    *paths = *DiscretiseCompositeMotion(problem.start, problem.goal);
    paths->back().Append(problem.goal.back().data());  // one longer: Plan pads
    mangle(paths);
    return ctx.CheckLimits(0);
  }
};

TEST(PlannerPlanTest, RunsTheSearchOnlyOnCheckedInputAndPadsItsPaths) {
  PlanningProblem p = DiscSwap(2);
  p.goal = {{-1, -3}, {1, 3}};
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("ss", p.team);
  ScriptedPlanner planner;
  PlannerOptions o;
  o.seed = 77;
  PlanResult r = planner.Plan(p, o, *mv);
  ASSERT_TRUE(r.solved()) << r.status;
  EXPECT_EQ(planner.calls, 1);
  EXPECT_EQ(planner.first_draw, Rng(77).Uniform01());  // seeded with options.seed
  EXPECT_EQ(r.paths[0].size(), r.paths[1].size());
  EXPECT_EQ(r.stats.iterations, 1u);
  EXPECT_GT(r.stats.wall_seconds, 0);
  EXPECT_TRUE(planners_testing::CheckWithSs(p, r.paths).ok());

  o.time_limit_seconds = 0;
  r = planner.Plan(p, o, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  o = {};
  planner.bad_params = true;
  r = planner.Plan(p, o, *mv);
  EXPECT_EQ(r.status.message(), "scripted: bad");
  planner.bad_params = false;
  PlanningProblem bad = p;
  bad.start[0][0] = std::numeric_limits<float>::quiet_NaN();
  r = planner.Plan(bad, o, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(planner.calls, 1);  // none of the bad calls reached the search
  EXPECT_EQ(r.stats.iterations, 0u);
  EXPECT_TRUE(r.paths.empty());
}

TEST(PlannerPlanTest, RejectsASearchResultThatBreaksTheContract) {
  PlanningProblem p = DiscSwap(2);
  p.goal = {{-1, -3}, {1, 3}};
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("ss", p.team);
  ScriptedPlanner planner;
  planner.mangle = [](PathSet* paths) { paths->pop_back(); };
  PlanResult r = planner.Plan(p, {}, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInternal);
  EXPECT_NE(r.status.message().find("scripted"), absl::string_view::npos) << r.status;
  planner.mangle = [](PathSet* paths) {
    const float off_goal[] = {0.5f, 3.0f};
    (*paths)[1].Append(off_goal);
  };
  r = planner.Plan(p, {}, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInternal);
  EXPECT_NE(r.status.message().find("robot 1"), absl::string_view::npos) << r.status;
  EXPECT_TRUE(r.paths.empty());
}

// A one-robot problem for rrt_connect, a two-disc swap for the others.
PlanningProblem ProblemFor(const std::string& planner) {
  PlanningProblem p = DiscSwap(2, /*obstacle=*/true);
  if (planner != "rrt_connect") return p;
  std::vector<TeamMember> one = {{p.team->model(0), p.team->mount(0)}};
  Environment env;
  EXPECT_TRUE(env.AddSphere({{0, 0, 0}, 0.5f}).ok());
  p.team = *Team::Create(std::move(one), std::move(env));
  p.start.resize(1);
  p.goal.resize(1);
  return p;
}

// Plan's boundary checks are the same for every registered planner: bad
// options, start and goal are rejected before any search.
TEST(PlannerPlanTest, EveryRegisteredPlannerRejectsBadInputBeforeAnySearch) {
  for (const std::string& name : PlannerNames()) {
    const PlanningProblem p = ProblemFor(name);
    std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
    std::unique_ptr<Planner> planner = *MakePlanner(name);
    // `calls`: the metered backend calls before the rejection (a collision
    // is found by Plan's endpoint MotionValidation; the rest before it).
    auto expect_rejected = [&](const PlanningProblem& q, const PlannerOptions& o,
                               const std::string& needle, uint64_t calls = 0) {
      const PlanResult r = planner->Plan(q, o, *mv);
      EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument) << name << r.status;
      EXPECT_NE(r.status.message().find(needle), absl::string_view::npos) << name << r.status;
      EXPECT_EQ(r.stats.iterations, 0u) << name;
      EXPECT_EQ(r.stats.primitives.total_calls(), calls) << name << " " << needle;
      EXPECT_EQ(r.stats.primitives.mv_calls, calls) << name << " " << needle;
    };
    PlannerOptions o;
    o.time_limit_seconds = -1;
    expect_rejected(p, o, "time limit");
    o = {};
    o.max_nodes = 1;
    expect_rejected(p, o, "node cap");
    o = {};
    PlanningProblem bad = p;
    bad.start[0] = {0.1f, 0.0f};  // inside the obstacle
    expect_rejected(bad, o, "start: robot 0", 1);
    bad = p;
    bad.goal[0][1] = std::numeric_limits<float>::quiet_NaN();
    expect_rejected(bad, o, "goal");
    bad = p;
    bad.start[0].push_back(0);
    expect_rejected(bad, o, "start");
    const PlanningProblem other = ProblemFor(name);
    expect_rejected(other, o, "different team");
    const PlanResult r = planner->Plan(p, o, *mv);
    EXPECT_TRUE(r.solved()) << name << r.status;
  }
}

// The checker itself: it must reject each broken rule.
TEST(SolutionCheckerTest, RejectsEachBrokenRule) {
  const PlanningProblem p = DiscSwap(2);  // discs at (0, -3) and (0, 3) swap
  // A valid solution by hand: robot 0 detours via x = -2, robot 1 via x = +2.
  auto straight = [](std::vector<std::vector<float>> waypoints) {
    RobotPath path(2);
    path.Append(waypoints[0].data());
    for (std::size_t k = 1; k < waypoints.size(); ++k) {
      path.AppendMotion(waypoints[k].data(), MotionTimesteps(waypoints[k - 1], waypoints[k]));
    }
    return path;
  };
  PathSet good = {straight({{0, -3}, {-2, -3}, {-2, 3}, {0, 3}}),
                  straight({{0, 3}, {2, 3}, {2, -3}, {0, -3}})};
  PadToCommonLength(&good);
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", p.team);
  EXPECT_TRUE(CheckSolution(p, good, *ss).ok()) << CheckSolution(p, good, *ss);
  std::unique_ptr<ValidationBackend> other = *MakeValidationBackend("ss", DiscSwap(2).team);
  EXPECT_EQ(CheckSolution(p, good, *other).code(), absl::StatusCode::kInvalidArgument);

  PathSet collide = {straight({{0, -3}, {0, 3}}), straight({{0, 3}, {0, -3}})};
  const absl::Status c = planners_testing::CheckWithSs(p, collide);
  EXPECT_EQ(c.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(c.message().find("robots 0 and 1"), absl::string_view::npos) << c;

  PathSet unsynced = good;
  unsynced[0].Append(p.goal[0].data());
  EXPECT_FALSE(planners_testing::CheckWithSs(p, unsynced).ok());

  PathSet too_fast = {*RobotPath::FromStates(2, {0, -3, -2, -3, -2, 3, 0, 3}),
                      *RobotPath::FromStates(2, {0, 3, 2, 3, 2, -3, 0, -3})};
  const absl::Status f = planners_testing::CheckWithSs(p, too_fast);
  EXPECT_NE(f.message().find("more than 1/128"), absl::string_view::npos) << f;

  PathSet wrong_goal = {straight({{0, -3}, {-2, -3}, {-2, 3}, {0.5f, 3}}), good[1]};
  PadToCommonLength(&wrong_goal);
  EXPECT_FALSE(planners_testing::CheckWithSs(p, wrong_goal).ok());

  const PlanningProblem o = DiscSwap(2, /*obstacle=*/true);
  PathSet through_obstacle = {straight({{0, -3}, {-0.3f, 0}, {0, 3}}),
                              straight({{0, 3}, {2, 3}, {2, -3}, {0, -3}})};
  PadToCommonLength(&through_obstacle);
  const absl::Status e = planners_testing::CheckWithSs(o, through_obstacle);
  EXPECT_NE(e.message().find("robot 0 collides with the environment"), absl::string_view::npos)
      << e;
}

}  // namespace
}  // namespace vamrmp
