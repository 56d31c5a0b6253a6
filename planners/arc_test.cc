#include "planners/arc.h"

#include <cmath>
#include <random>

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"

namespace vamrmp {
namespace {

using planners_testing::CheckWithSs;
using planners_testing::DiscSwap;
using planners_testing::PandaRing;
using planners_testing::RandomProblem;
using planners_testing::SphereBackends;

// Solved, checked, reproducible and identical on "vamrmp" and "ss".
PlanResult SolvedIdentically(Planner& planner, const PlanningProblem& p,
                             const PlannerOptions& options) {
  SphereBackends be(p.team);
  return planners_testing::ExpectSolvedIdentically(planner, p, options, *be.vamrmp, *be.ss);
}

PlannerOptions Options(uint64_t seed) { return planners_testing::CappedOptions(seed, 200000); }

std::unique_ptr<ValidationBackend> Vamrmp(const PlanningProblem& p) {
  return *MakeValidationBackend("vamrmp", p.team);
}

// The 1/128 rule checked here, in double, on every step of every path:
// independent of the planner and of the solution checker.
void ExpectSpeedRule(const PathSet& paths) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const RobotPath& p = paths[i];
    for (std::size_t t = 1; t < p.size(); ++t) {
      double d2 = 0;
      for (int j = 0; j < p.dimension(); ++j) {
        const double e = double(p.StateAt(t)[j]) - double(p.StateAt(t - 1)[j]);
        d2 += e * e;
      }
      ASSERT_LE(std::sqrt(d2), 1.0 / 128.0 * (1 + 1e-5)) << "robot " << i << " step " << t;
    }
  }
}

bool HasConflictAlone(const PlanningProblem& p) {
  // The straight motions every robot would take alone (no obstacles).
  PathSet paths;
  for (std::size_t i = 0; i < p.team->size(); ++i) {
    RobotPath path(p.team->dimensions()[i]);
    path.Append(p.start[i].data());
    path.AppendMotion(p.goal[i].data(), MotionTimesteps(p.start[i], p.goal[i]));
    paths.push_back(std::move(path));
  }
  return Vamrmp(p)->FindFirstConflict(paths)->has_value();
}

TEST(ArcTest, RepairsAHeadOnSwapWithOneSubproblem) {
  const PlanningProblem p = DiscSwap(2);
  ASSERT_TRUE(HasConflictAlone(p));  // the straight lines meet head-on
  ArcPlanner planner;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult r = SolvedIdentically(planner, p, Options(seed));
    ASSERT_TRUE(r.solved()) << r.status;
    EXPECT_EQ(r.stats.counters.at("subproblems"), 1) << "seed " << seed;
    EXPECT_EQ(r.stats.counters.at("subproblem_robots_max"), 2);
    EXPECT_GT(r.stats.primitives.ffc_calls, 1u);  // found the conflict, then none
    EXPECT_GT(r.stats.primitives.mv_calls, 0u);   // the subproblem's edges
    ExpectSpeedRule(r.paths);
  }
}

TEST(ArcTest, SolvesPandaTeamsIdenticallyOnBothSphereBackends) {
  for (const int n : {2, 3, 4}) {
    const std::shared_ptr<const Team> team = PandaRing(n);
    int repaired = 0;
    // Sanitizer builds are slow: one seed for the small teams, but all four
    // for n = 4, where the check below needs a search that had to repair.
    const uint64_t seeds = planners_testing::kSanitizer && n < 4 ? 1u : 4u;
    for (uint64_t seed = 1; seed <= seeds; ++seed) {
      ArcPlanner planner;
      const PlanResult r = SolvedIdentically(
          planner, RandomProblem(team, 10 * n + seed, *Vamrmp({team, {}, {}})), Options(seed));
      if (r.solved() && r.stats.counters.at("subproblems") > 0) ++repaired;
    }
    if (n == 4) {
      EXPECT_GT(repaired, 0) << "no subproblem arose: the test proves little";
    }
  }
}

TEST(ArcTest, SolvesTheDiscCrossWithEveryVariant) {
  const PlanningProblem p = DiscSwap(8, /*obstacle=*/true);
  for (const bool wait : {false, true}) {
    for (const bool others : {false, true}) {
      ArcParams params;
      params.range = 3.0;
      params.composite_range = 4.0;
      params.wait_repair = wait;
      params.check_others = others;
      ArcPlanner planner(params);
      const PlanResult r = SolvedIdentically(planner, p, Options(3));
      EXPECT_GE(r.stats.counters.at("subproblems") + r.stats.counters.at("wait_repairs"), 4)
          << "four head-on pairs";
    }
  }
}

// Discs A and B swap along a strip too narrow for two with a bay halfway, where
// one of them must wait while the other passes; disc C crosses below the
// strip. With one iteration per robot and attempt, A and B cannot find that
// manoeuvre: the window grows to the whole paths, then the robot set grows
// to the whole team, which gets the rest of the budget and solves it.
PlanningProblem StripWithBay() {
  const RobotModel disc = *MobileSphereModel(0.25f);
  Environment env;
  const Cuboid walls[] = {
      {Pose::FromTranslation({-2.7f, 0, 0}), {2.3f, 2.8f, 1.0f}},     // left of the strip
      {Pose::FromTranslation({2.7f, -1.9f, 0}), {2.3f, 0.9f, 1.0f}},  // right, below the bay
      {Pose::FromTranslation({2.7f, 1.9f, 0}), {2.3f, 0.9f, 1.0f}},   // right, above it
      {Pose::FromTranslation({3.2f, 0, 0}), {1.8f, 1.0f, 1.0f}},      // behind the bay
  };
  for (const Cuboid& c : walls) EXPECT_TRUE(env.AddCuboid(c).ok());
  PlanningProblem p;
  p.team = *Team::Create({{disc, Mount()}, {disc, Mount()}, {disc, Mount()}}, std::move(env));
  p.start = {{0, -2.3f}, {0, 2.3f}, {-4, -3.5f}};
  p.goal = {{0, 2.3f}, {0, -2.3f}, {4, -3.5f}};
  return p;
}

TEST(ArcTest, AConflictTwoRobotsCannotRepairGrowsTheRobotSet) {
  const PlanningProblem p = StripWithBay();
  ASSERT_TRUE(HasConflictAlone(p));
  ArcParams params;
  params.subproblem_iterations = 1;
  ArcPlanner planner(params);
  const PlanResult r = SolvedIdentically(planner, p, Options(2));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.stats.counters.at("subproblem_robots_max"), 3);
  EXPECT_GT(r.stats.counters.at("subproblem_attempts"), r.stats.counters.at("subproblems"));

  // With an ample budget the pair repairs it alone.
  params.subproblem_iterations = 5000;
  const PlanResult ample = ArcPlanner(params).Plan(p, Options(2), *Vamrmp(p));
  ASSERT_TRUE(ample.solved()) << ample.status;
  EXPECT_TRUE(CheckWithSs(p, ample.paths).ok());
  EXPECT_EQ(ample.stats.counters.at("subproblem_robots_max"), 2);
}

// Two discs in a strip a little wider than one disc: alone each goes
// straight, together they cannot pass, so the whole-team subproblem runs
// until the time limit, which it must honour.
TEST(ArcTest, HonoursTheTimeLimitInsideALongSubproblem) {
  PlanningProblem p = DiscSwap(2);
  Environment env;
  for (const float side : {-1.0f, 1.0f}) {
    ASSERT_TRUE(
        env.AddCuboid({Pose::FromTranslation({side * 3.3f, 0, 0}), {3.0f, 6.0f, 1.0f}}).ok());
  }
  p.team = *Team::Create(
      {{p.team->model(0), p.team->mount(0)}, {p.team->model(1), p.team->mount(1)}}, std::move(env));
  PlannerOptions o;
  o.time_limit_seconds = 0.3;
  PlanResult r;
  const double cpu =
      planners_testing::CpuSecondsOf([&] { r = ArcPlanner().Plan(p, o, *Vamrmp(p)); });
  EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
  EXPECT_LT(cpu, 0.3 + 0.1);
  EXPECT_GE(r.stats.counters.at("subproblem_attempts"), 1);
  EXPECT_TRUE(r.paths.empty());
}

// Conflicts at the first timesteps and at the very end of the paths: the
// window is clipped to the paths, the solution still checks.
TEST(ArcTest, RepairsConflictsAtTheStartAndTheEndOfThePaths) {
  const RobotModel disc = *MobileSphereModel(0.25f);
  PlanningProblem p;
  p.team = *Team::Create({{disc, Mount()}, {disc, Mount()}}, Environment());
  // Early: the discs start 0.52 apart and drive into each other.
  p.start = {{-0.26f, 0}, {0.26f, 0}};
  p.goal = {{2, 0}, {-2, 0}};
  ArcPlanner planner;
  const PlanResult early = SolvedIdentically(planner, p, Options(1));
  ASSERT_TRUE(early.solved());
  EXPECT_GE(early.stats.counters.at("subproblems"), 1);
  ExpectSpeedRule(early.paths);
  // Late: robot 1 ends where robot 0's path passes at its end.
  p.start = {{-2, 0}, {0, 2}};
  p.goal = {{0, 0.35f}, {0, -0.2f}};
  const PlanResult late = SolvedIdentically(planner, p, Options(1));
  ASSERT_TRUE(late.solved());
  EXPECT_GE(late.stats.counters.at("subproblems"), 1);
  ExpectSpeedRule(late.paths);
}

TEST(ConflictWindowTest, StaysInsideThePaths) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 20000; ++k) {
    const long last = std::uniform_int_distribution<long>(0, 300)(rng);
    const long t = std::uniform_int_distribution<long>(0, last)(rng);
    const long w = std::uniform_int_distribution<long>(0, 400)(rng);
    const TimeWindow win = ConflictWindow(t, w, last);
    // Signed reference.
    EXPECT_EQ(long(win.lo), std::max(0L, t - w));
    EXPECT_EQ(long(win.hi), std::min(last, t + w));
    EXPECT_LE(win.lo, std::size_t(t));
    EXPECT_GE(win.hi, std::size_t(t));
  }
}

// A detour spliced into a window: the seams are exact, the rule holds at
// them, the suffix is the old one shifted, other robots are untouched.
TEST(SpliceTest, KeepsPathsContinuousAndShiftsTheSuffix) {
  auto line = [](float x0, float y0, float x1, float y1) {
    RobotPath p(2);
    const float a[2] = {x0, y0}, b[2] = {x1, y1};
    p.Append(a);
    p.AppendMotion(b, MotionTimesteps(a, b));
    return p;
  };
  PathSet paths = {line(-1, 0, 1, 0), line(0, -1, 0, 1), line(3, 3, 3, 4)};
  const PathSet before = paths;
  const TimeWindow w{100, 160};
  // Robot 0: from its state at lo, up, then to its state at hi; robot 1
  // waits at its state at lo, then goes.
  const float* a0 = before[0].StateAt(w.lo);
  const float* b0 = before[0].StateAt(w.hi);
  const float* a1 = before[1].StateAt(w.lo);
  const float* b1 = before[1].StateAt(w.hi);
  const float up[2] = {a0[0], a0[1] + 0.5f};
  PathSet local = *DiscretiseCompositeMotion({{a0[0], a0[1]}, {a1[0], a1[1]}},
                                             {{up[0], up[1]}, {a1[0], a1[1]}});
  PathSet second = *DiscretiseCompositeMotion({{up[0], up[1]}, {a1[0], a1[1]}},
                                              {{b0[0], b0[1]}, {b1[0], b1[1]}});
  for (int r = 0; r < 2; ++r) {
    for (std::size_t t = 1; t < second[r].size(); ++t) local[r].Append(second[r].StateAt(t));
  }
  const std::size_t local_len = local[0].size() - 1;
  SpliceLocalSolution({0, 1}, w, local, &paths);

  ExpectSpeedRule(paths);
  const std::size_t shift = local_len - w.length();
  for (const int r : {0, 1}) {
    const int dim = 2;
    for (std::size_t t = 0; t <= w.lo; ++t) {
      EXPECT_TRUE(std::equal(paths[r].StateAt(t), paths[r].StateAt(t) + dim, before[r].StateAt(t)));
    }
    for (std::size_t t = w.hi; t < before[r].size(); ++t) {
      EXPECT_TRUE(std::equal(paths[r].StateAt(t + shift), paths[r].StateAt(t + shift) + dim,
                             before[r].StateAt(t)))
          << "robot " << r << " t " << t;
    }
  }
  // Robot 2 is unchanged (then padded at its goal).
  for (std::size_t t = 0; t < paths[2].size(); ++t) {
    EXPECT_TRUE(std::equal(paths[2].StateAt(t), paths[2].StateAt(t) + 2, before[2].StateAt(t)));
  }
  EXPECT_EQ(paths[0].size(), paths[2].size());
  EXPECT_EQ(paths[0].size(), before[0].size() + shift);
}

TEST(ArcTest, RejectsBadParametersByName) {
  ArcParams params;
  params.initial_window = 0;
  const PlanningProblem p = DiscSwap(2);
  const PlanResult r = ArcPlanner(params).Plan(p, Options(1), *Vamrmp(p));
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status.message().find("initial_window"), std::string::npos) << r.status;

  EXPECT_TRUE(MakePlanner("arc", {{"window_growth", 8}, {"wait_repair", 1}}).ok());
  absl::StatusOr<std::unique_ptr<Planner>> bad = MakePlanner("arc", {{"wait_repair", 2}});
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("wait_repair"), std::string::npos);
}

}  // namespace
}  // namespace vamrmp
