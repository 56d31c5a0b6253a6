// A UR5 plans alone in the Panda Cage (single-robot RRT-Connect from the
// public registry), and a team of 2 Pandas and 2 UR5s plans there with
// Composite RRT-C and ARC; every solution passes the independent exhaustive
// check. (Panda-UR5 collision masks are robots/collision_test's.)
//
// Tasks are drawn the cage's way (experiments/scenarios.h): each robot's
// tool frame inside the cage interior, each robot free of itself and the
// cage, then the composite free of robot-robot collisions. A UR5 also keeps
// its elbow inside the interior, because two parts of its free C-space do
// not reach the rest, and start and goal on either side cannot be joined by
// any planner (the team case timed out at 60 s on such tasks):
//  - shoulder_lift is revolute on [-pi, pi] (no wrap-around) and every
//    shoulder_lift in a band around +pi/2 puts the upper arm into its own
//    base (ShoulderLiftBandSplitsTheUr5), so the arm hanging back and down
//    past the band is cut off; uniform samples land there about one time in
//    ten;
//  - the UR5's shoulder is 0.09 m above its mount, below the cage's rail
//    (0.2 m up and 0.125 m in front of the mount; a Panda's shoulder is at
//    0.33 m): with shoulder_lift near -pi and the upper arm pointing into
//    the cage under the rail, it cannot rise past the rail without crossing
//    the joint limit.
// With the elbow inside the interior (above the rail, in front of the
// base), the lone UR5 solved 60 of 60 tasks (floor and ceiling mounts), the
// team below 24 of 24 with Composite RRT-C and ARC, each within 0.1 s.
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

constexpr int kUr5ShoulderLift = 1;  // joint index in the "manipulator" group
constexpr float kHalfPi = 1.5707963f;

std::shared_ptr<const Team> CageTeam(const std::vector<RobotModel>& models,
                                     Environment world = CageObstacles()) {
  const std::vector<Pose> mounts = *CageMounts(4);  // floor +x, -x; ceiling +y, -y
  std::vector<TeamMember> robots;
  for (std::size_t i = 0; i < models.size(); ++i) {
    robots.push_back({models[i], *Mount::FromPose(mounts[i])});
  }
  return *Team::Create(std::move(robots), std::move(world));
}

std::vector<float> Uniform(const RobotDescription& d, std::mt19937& rng) {
  std::vector<float> q;
  for (std::size_t j = 0; j < d.dof(); ++j) {
    q.push_back(std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng));
  }
  return q;
}

// The robot's tool frame: the last link of its planning chain.
const char* ToolLink(const RobotModel& m) {
  return m.name() == "ur5" ? "ee_link" : "panda_grasptarget";
}

bool InsideCage(const Team& team, int i, const std::vector<float>& q, const std::string& link) {
  const LinkPose X_BL = *team.model(i).LinkPoseChecked(q, link);
  const Vector3 p_BL{float(X_BL.p[0]), float(X_BL.p[1]), float(X_BL.p[2])};
  return CageInterior().Contains(team.mount(i).ToWorld(p_BL));
}

// One robot's configuration as the cage samples them: tool frame (and a
// UR5's elbow) inside the interior, free of itself and the cage.
std::vector<float> CageConfig(const Team& team, int i, ValidationBackend& backend,
                              std::mt19937& rng) {
  const RobotModel& m = team.model(i);
  for (int attempt = 0; attempt < 100000; ++attempt) {
    std::vector<float> q = Uniform(m.description(), rng);
    if (!InsideCage(team, i, q, ToolLink(m))) continue;
    if (m.name() == "ur5" && !InsideCage(team, i, q, "forearm_link")) continue;  // the elbow
    if (*backend.StateValid(i, q)) return q;
  }
  ADD_FAILURE() << "no configuration of robot " << i << " with its tool in the cage";
  return {};
}

// A valid composite configuration: every robot drawn by CageConfig, redrawn
// until the team is free of robot-robot collisions.
CompositeConfig RandomValid(const Team& team, ValidationBackend& backend, std::mt19937& rng) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    CompositeConfig q(team.size());
    PathSet states;
    for (std::size_t i = 0; i < team.size(); ++i) {
      q[i] = CageConfig(team, static_cast<int>(i), backend, rng);
      states.push_back(*RobotPath::FromStates(static_cast<int>(q[i].size()), q[i]));
    }
    if (*backend.MotionValidation(states)) return q;
  }
  ADD_FAILURE() << "no valid composite configuration found";
  return {};
}

PlanResult Plan(const std::string& planner, std::shared_ptr<const Team> team, uint64_t seed,
                double time_limit_seconds) {
  std::unique_ptr<ValidationBackend> backend = *MakeValidationBackend("vamrmp", team);
  std::mt19937 rng(static_cast<unsigned>(seed));
  PlanningProblem problem{team, RandomValid(*team, *backend, rng),
                          RandomValid(*team, *backend, rng)};
  PlannerOptions options;
  options.seed = seed;
  options.time_limit_seconds = time_limit_seconds;
  PlanResult r = (*MakePlanner(planner))->Plan(problem, options, *backend);
  if (r.status.ok()) {
    std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", team);
    const absl::Status check = CheckSolution(problem, r.paths, *ss);
    EXPECT_TRUE(check.ok()) << planner << " seed " << seed << ": " << check;
  }
  return r;
}

// The cause of the rule above, on the UR5 alone without the cage: with
// shoulder_lift inside the band every configuration collides with itself,
// on both sides of it some are free.
TEST(MixedTeamTest, ShoulderLiftBandSplitsTheUr5) {
  const auto team = CageTeam({Ur5Model()}, Environment());
  std::unique_ptr<ValidationBackend> backend = *MakeValidationBackend("ss", team);
  const RobotDescription& d = team->model(0).description();
  std::mt19937 rng(3);
  int free_below = 0, free_above = 0;
  for (int k = 0; k < 3000; ++k) {
    std::vector<float> q = Uniform(d, rng);
    const float lift = q[kUr5ShoulderLift];
    const bool free = *backend->StateValid(0, q);
    if (lift > 0.95f && lift < 2.25f) {
      EXPECT_FALSE(free) << "shoulder_lift " << lift << " is free";
    } else if (free) {
      ++(lift < kHalfPi ? free_below : free_above);
    }
  }
  EXPECT_GT(free_below, 100);
  EXPECT_GT(free_above, 10);
}

TEST(MixedTeamTest, Ur5PlansAloneInTheCage) {
  const auto team = CageTeam({Ur5Model()});
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult r = Plan("rrt_connect", team, seed, 30);
    EXPECT_TRUE(r.status.ok()) << "seed " << seed << ": " << r.status;
  }
}

// On the floor a UR5 (+x) and a Panda (-x), hanging from the ceiling a UR5
// (+y) and a Panda (-y).
TEST(MixedTeamTest, TwoPandasAndTwoUr5sPlanInTheCage) {
  const auto team = CageTeam({Ur5Model(), PandaModel(), Ur5Model(), PandaModel()});
  for (const std::string planner : {"composite_rrt_connect", "arc"}) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      const PlanResult r = Plan(planner, team, seed, 20);
      EXPECT_TRUE(r.status.ok()) << planner << " seed " << seed << ": " << r.status;
    }
  }
}

}  // namespace
}  // namespace vamrmp
