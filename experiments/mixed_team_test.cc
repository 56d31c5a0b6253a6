// A UR5 plans alone in the Panda Cage (single-robot RRT-Connect from the
// public registry); every solution passes the independent exhaustive check.
// (Panda-UR5 collision masks are robots/collision_test's.)
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "geometry/scene_layouts.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"
#include "primitives/path.h"
#include "robots/panda.h"
#include "robots/ur5.h"

namespace vamrmp {
namespace {

std::shared_ptr<const Team> CageTeam(const std::vector<RobotModel>& models) {
  const std::vector<Pose> mounts = *CageMounts(4);  // floor +x, -x; ceiling +y, -y
  std::vector<TeamMember> robots;
  for (std::size_t i = 0; i < models.size(); ++i) {
    robots.push_back({models[i], *Mount::FromPose(mounts[i])});
  }
  return *Team::Create(std::move(robots), CageObstacles());
}

// A valid composite configuration: every robot uniform in its bounds,
// resampled until the team is free of the cage, itself and each other.
CompositeConfig RandomValid(const Team& team, ValidationBackend& backend, std::mt19937& rng) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    CompositeConfig q(team.size());
    PathSet states;
    for (std::size_t i = 0; i < team.size(); ++i) {
      const RobotDescription& d = team.model(i).description();
      for (std::size_t j = 0; j < d.dof(); ++j) {
        q[i].push_back(std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng));
      }
      states.push_back(*RobotPath::FromStates(static_cast<int>(d.dof()), q[i]));
    }
    if (*backend.MotionValidation(states)) return q;
  }
  ADD_FAILURE() << "no valid configuration found";
  return {};
}

PlanResult Plan(const std::string& planner, std::shared_ptr<const Team> team, uint64_t seed) {
  std::unique_ptr<ValidationBackend> backend = *MakeValidationBackend("vamrmp", team);
  std::mt19937 rng(static_cast<unsigned>(seed));
  PlanningProblem problem{team, RandomValid(*team, *backend, rng),
                          RandomValid(*team, *backend, rng)};
  PlannerOptions options;
  options.seed = seed;
  options.time_limit_seconds = 30;
  PlanResult r = (*MakePlanner(planner))->Plan(problem, options, *backend);
  if (r.status.ok()) {
    std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", team);
    const absl::Status check = CheckSolution(problem, r.paths, *ss);
    EXPECT_TRUE(check.ok()) << planner << " seed " << seed << ": " << check;
  }
  return r;
}

TEST(MixedTeamTest, Ur5PlansAloneInTheCage) {
  const auto team = CageTeam({Ur5Model()});
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult r = Plan("rrt_connect", team, seed);
    EXPECT_TRUE(r.status.ok()) << "seed " << seed << ": " << r.status;
  }
}

}  // namespace
}  // namespace vamrmp
