// Test fixtures for the planners: small teams built from primitives and
// robots only (the experiments' scenarios depend on planners, not the other
// way round), seeded valid problems, and both sphere backends.
#ifndef VAMRMP_PLANNERS_INTERNAL_PLANNER_TEST_UTIL_H_
#define VAMRMP_PLANNERS_INTERNAL_PLANNER_TEST_UTIL_H_

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geometry/scene_layouts.h"
#include "gtest/gtest.h"
#include "planners/planner.h"
#include "planners/solution_checker.h"
#include "primitives/baselines/sequential_sphere.h"
#include "primitives/motion_validation.h"
#include "robots/panda.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace planners_testing {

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
inline CompositeConfig SampleValid(const Team& team, ValidationBackend& mv, std::mt19937_64& rng) {
  CompositeConfig q(team.size());
  std::vector<RobotPath> paths;
  std::vector<int> placed;
  for (std::size_t i = 0; i < team.size(); ++i) {
    const RobotDescription& d = team.model(i).description();
    for (;;) {
      std::vector<float> c(d.dof());
      for (std::size_t j = 0; j < c.size(); ++j) {
        c[j] = std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
      }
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

inline PlanningProblem RandomProblem(std::shared_ptr<const Team> team, uint64_t seed) {
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(team);
  std::mt19937_64 rng(seed);
  PlanningProblem p;
  p.team = team;
  p.start = SampleValid(*team, *mv, rng);
  p.goal = SampleValid(*team, *mv, rng);
  return p;
}

inline bool SamePaths(const PathSet& a, const PathSet& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].dimension() != b[i].dimension() || a[i].size() != b[i].size()) return false;
    const absl::Span<const float> x = a[i].states(), y = b[i].states();
    if (!std::equal(x.begin(), x.end(), y.begin())) return false;
  }
  return true;
}

// Plans p with `planner` on vamrmp twice and on ss once: the result is
// solved, passes the checker, is reproducible, and is identical on both
// sphere backends (same paths, same iterations, same primitive calls).
// Returns the vamrmp result for further checks.
inline PlanResult ExpectSolvedIdentically(Planner& planner, const PlanningProblem& p,
                                          const PlannerOptions& options) {
  std::unique_ptr<ValidationBackend> vamrmp = MakeVamrmpBackend(p.team);
  std::unique_ptr<ValidationBackend> ss = MakeSequentialSphereBackend(p.team);
  const PlanResult a = planner.Plan(p, options, *vamrmp);
  EXPECT_TRUE(a.solved()) << a.status;
  if (!a.solved()) return a;
  EXPECT_TRUE(CheckSolution(p, a.paths).ok()) << CheckSolution(p, a.paths);
  const PlanResult again = planner.Plan(p, options, *vamrmp);
  EXPECT_TRUE(SamePaths(a.paths, again.paths));
  const PlanResult b = planner.Plan(p, options, *ss);
  EXPECT_TRUE(b.solved()) << b.status;
  EXPECT_TRUE(SamePaths(a.paths, b.paths)) << "seed " << options.seed;
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_EQ(a.stats.primitives.total_calls(), b.stats.primitives.total_calls());
  return a;
}

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizer = true;
#else
inline constexpr bool kSanitizer = false;
#endif

}  // namespace planners_testing
}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_INTERNAL_PLANNER_TEST_UTIL_H_
