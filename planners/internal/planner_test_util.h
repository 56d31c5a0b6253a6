// Test fixtures for the planners: small teams built from primitives and
// robots only (the experiments' scenarios depend on planners, not the other
// way round), seeded valid problems, and the solve-identically check on two
// backends the caller makes (usually "vamrmp" and "ss", by name through
// primitives/backends.h).
//
//   SphereBackends be(p.team);
//   planners_testing::ExpectSolvedIdentically(planner, p, options, *be.vamrmp, *be.ss);
#ifndef VAMRMP_PLANNERS_INTERNAL_PLANNER_TEST_UTIL_H_
#define VAMRMP_PLANNERS_INTERNAL_PLANNER_TEST_UTIL_H_

#include <cstdint>
#include <ctime>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geometry/scene_layouts.h"
#include "gtest/gtest.h"
#include "planners/planner.h"
#include "planners/random.h"
#include "planners/sampler.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"
#include "primitives/path.h"
#include "robots/panda.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace planners_testing {

// The process's CPU time while plan() runs, in seconds. The tests that a
// planner honours its time limit bound this rather than the wall time: on
// a loaded machine the wall time runs on while the test waits for a core
// (CI saw 0.37 s of wall time against a limit of 0.2 s), where a planner
// that ignored the limit would keep spending CPU time past it.
template <class F>
double CpuSecondsOf(const F& plan) {
  const std::clock_t c0 = std::clock();
  plan();
  return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

// The Mobile Cross (geometry/scene_layouts.h): n discs (n even) of radius
// 0.25 at y = -3 and y = +3 swap rows, with one disc obstacle at the origin
// when `obstacle`.
inline PlanningProblem DiscSwap(int n, bool obstacle = false) {
  const RobotModel disc = *MobileSphereModel(kCrossRobotRadius);
  std::vector<TeamMember> robots;
  PlanningProblem p;
  const absl::StatusOr<std::vector<PlanarStartGoal>> rows = CrossStartsAndGoals(n);
  EXPECT_TRUE(rows.ok()) << rows.status();
  for (const PlanarStartGoal& r : rows.value_or(std::vector<PlanarStartGoal>())) {
    robots.push_back({disc, Mount()});
    p.start.push_back({r.start_x, r.start_y});
    p.goal.push_back({r.goal_x, r.goal_y});
  }
  Environment env;
  if (obstacle) {
    EXPECT_TRUE(env.AddSphere({{0, 0, 0}, 0.5f}).ok());
  }
  p.team = *Team::Create(std::move(robots), std::move(env));
  return p;
}

// DiscSwap(n) with a wall across y = 0 over the whole workspace: no solution
// exists, so a planner can only run out of time.
inline PlanningProblem WalledDiscSwap(int n) {
  PlanningProblem p = DiscSwap(n);
  Environment env;
  EXPECT_TRUE(env.AddCuboid({Pose(), {6.0f, 0.1f, 1.0f}}).ok());
  std::vector<TeamMember> robots;
  for (std::size_t i = 0; i < p.team->size(); ++i) {
    robots.push_back({p.team->model(i), p.team->mount(i)});
  }
  p.team = *Team::Create(std::move(robots), std::move(env));
  return p;
}

// Pandas on the floor around the origin at distance 0.6, facing it, with a
// small sphere obstacle above the centre.
inline std::shared_ptr<const Team> PandaRing(int n) {
  std::vector<TeamMember> robots;
  for (int k = 0; k < n; ++k) {
    const float a = 2.0f * kPi * float(k) / float(n);
    robots.push_back(
        {PandaModel(), Mount::Floor({0.6f * std::cos(a), 0.6f * std::sin(a), 0}, a + kPi)});
  }
  Environment env;
  EXPECT_TRUE(env.AddSphere({{0, 0, 1.2f}, 0.08f}).ok());
  return *Team::Create(std::move(robots), std::move(env));
}

// A valid composite configuration, rejection-sampled robot by robot.
inline CompositeConfig SampleValid(const Team& team, ValidationBackend& mv, Rng& rng) {
  CompositeConfig q(team.size());
  std::vector<RobotPath> paths;
  std::vector<int> placed;
  for (std::size_t i = 0; i < team.size(); ++i) {
    const ConfigurationSampler space = ConfigurationSampler::ForRobot(team.model(i));
    for (;;) {
      std::vector<float> c(space.dimension());
      space.Sample(rng, c.data());
      const RobotPath state = *RobotPath::FromStates(int(c.size()), c);
      std::vector<const RobotPath*> others;
      for (const RobotPath& p : paths) others.push_back(&p);
      if (*mv.PrioritizedMotionValid(int(i), state, 0, placed, others)) {
        q[i] = c;
        paths.push_back(state);
        placed.push_back(int(i));
        break;
      }
    }
  }
  return q;
}

// The two sphere backends of a team: "vamrmp" (SIMD) and "ss" (scalar; the
// solution checker's usual backend).
struct SphereBackends {
  explicit SphereBackends(std::shared_ptr<const Team> team)
      : vamrmp(*MakeValidationBackend("vamrmp", team)), ss(*MakeValidationBackend("ss", team)) {}
  std::unique_ptr<ValidationBackend> vamrmp, ss;
};

// CheckSolution with a fresh "ss" backend for p's team.
inline absl::Status CheckWithSs(const PlanningProblem& p, const PathSet& paths) {
  return CheckSolution(p, paths, **MakeValidationBackend("ss", p.team));
}

// A problem with valid start and goal, sampled with `backend`'s answers.
inline PlanningProblem RandomProblem(std::shared_ptr<const Team> team, uint64_t seed,
                                     ValidationBackend& backend) {
  Rng rng(seed);
  PlanningProblem p;
  p.team = team;
  p.start = SampleValid(*team, backend, rng);
  p.goal = SampleValid(*team, backend, rng);
  return p;
}

// Plans p with `planner` on `first` twice and on `second` once: the result
// is solved, passes CheckSolution on `second` (pass the scalar "ss" there),
// is reproducible, and is identical on both backends (same paths, same
// iterations, same primitive calls). Returns the first result for further
// checks.
inline PlanResult ExpectSolvedIdentically(Planner& planner, const PlanningProblem& p,
                                          const PlannerOptions& options, ValidationBackend& first,
                                          ValidationBackend& second) {
  const PlanResult a = planner.Plan(p, options, first);
  EXPECT_TRUE(a.solved()) << a.status;
  if (!a.solved()) return a;
  const absl::Status check = CheckSolution(p, a.paths, second);
  EXPECT_TRUE(check.ok()) << check;
  const PlanResult again = planner.Plan(p, options, first);
  EXPECT_TRUE(IdenticalPaths(a.paths, again.paths));
  const PlanResult b = planner.Plan(p, options, second);
  EXPECT_TRUE(b.solved()) << b.status;
  EXPECT_TRUE(IdenticalPaths(a.paths, b.paths)) << "seed " << options.seed;
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_EQ(a.stats.primitives.total_calls(), b.stats.primitives.total_calls());
  return a;
}

// Options for tests of seeded searches: a time limit large enough never to
// bind, so the iteration cap decides and the outcome depends neither on the
// machine's speed nor on the backend.
inline PlannerOptions CappedOptions(uint64_t seed, uint64_t max_iterations) {
  PlannerOptions o;
  o.seed = seed;
  o.time_limit_seconds = 60;
  o.max_iterations = max_iterations;
  return o;
}

// The boundary checks every planner must make before any search, on
// DiscSwap(4, /*obstacle=*/true): a goal in the obstacle, a start out of
// bounds, a configuration of the wrong dimension, two robots in one place.
// Each is kInvalidArgument naming what is wrong, with no iteration; the
// shape and bounds are checked before any backend call, a collision by one
// metered call (Plan's endpoint MotionValidation).
inline void ExpectRejectsBadStartAndGoal(Planner& planner, const PlannerOptions& options) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  struct Bad {
    PlanningProblem problem;
    std::string message;
    uint64_t calls = 0;  // metered backend calls before the rejection
  };
  std::vector<Bad> bad(4, {p, ""});
  bad[0].problem.goal[0] = {0.2f, 0.1f};  // in the obstacle
  bad[0].message = "goal: robot 0";
  bad[0].calls = 1;
  bad[1].problem.start[3] = {6, 0};  // out of bounds
  bad[1].message = "start";
  bad[2].problem.start[3] = {1};  // wrong dimension
  bad[2].message = "start";
  bad[3].problem.start[1] = p.start[0];  // two robots in one place
  bad[3].message = "start: robots 0 and 1";
  bad[3].calls = 1;
  for (const Bad& b : bad) {
    const PlanResult r = planner.Plan(b.problem, options, *mv);
    EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument) << r.status;
    EXPECT_NE(r.status.message().find(b.message), absl::string_view::npos) << r.status;
    EXPECT_EQ(r.stats.iterations, 0u);
    EXPECT_EQ(r.stats.primitives.total_calls(), b.calls) << b.message;
    EXPECT_EQ(r.stats.primitives.mv_calls, b.calls) << b.message;
  }
}

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizer = true;
#else
inline constexpr bool kSanitizer = false;
#endif

}  // namespace planners_testing
}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_INTERNAL_PLANNER_TEST_UTIL_H_
