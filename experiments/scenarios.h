// The paper's three scenarios as complete problems: the team (models,
// mounts, obstacles) and seeded samplers of valid start and goal
// configurations. Geometry in geometry/scene_layouts.h; the scenes and their
// defaults are described in docs/architecture.md.
//
//   absl::StatusOr<Scenario> cage = MakeScenario({"cage", 8, /*obstacles=*/true});
//   absl::StatusOr<Task> task = SampleTask(*cage, /*seed=*/7);   // start and goal, both valid
//
// Names: "cage" (4, 8, 16 Pandas; obstacles on or off), "cross" (4..32 discs,
// even), "hetero" (4 or 8 Pandas, each with two flying spheres: 4 + 8, 8 + 16).
#ifndef VAMRMP_EXPERIMENTS_SCENARIOS_H_
#define VAMRMP_EXPERIMENTS_SCENARIOS_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "geometry/scene_layouts.h"
#include "primitives/team.h"
#include "robots/panda.h"

namespace vamrmp {

struct ScenarioSpec {
  std::string name;      // "cage", "cross" or "hetero"
  int size = 4;          // cage: Pandas; cross: discs; hetero: Pandas (spheres = 2x)
  bool obstacles = true; // cage only: false = the "empty" variant, same robots
  // cage and hetero: the Pandas' sphere model (robots/panda.h; the label
  // does not change).
  PandaSpheres panda_spheres = PandaSpheres::kVamp59;
};

struct Scenario {
  ScenarioSpec spec;
  std::string label;  // e.g. "cage-8", "cage-8-empty", "cross-16", "hetero-4+8"
  std::shared_ptr<const Team> team;
  // Where sampled end effectors must be: cage interior (starts and goals) or
  // the hetero corridor (Panda goals). Unused for cross.
  AxisAlignedBox ee_region;
};

// kInvalidArgument naming the value for an unknown name or unsupported size.
absl::StatusOr<Scenario> MakeScenario(const ScenarioSpec& spec);

// The label of a spec, as Scenario::label ("hetero-4+8" for {"hetero", 4}),
// without building the scenario.
std::string ScenarioLabel(const ScenarioSpec& spec);

// Parses "cage-8", "cage-8-empty", "cross-16", "hetero-4" (Pandas) into a spec.
absl::StatusOr<ScenarioSpec> ParseScenarioLabel(const std::string& label);

// A composite start and goal, one configuration per robot.
struct Task {
  std::vector<std::vector<float>> start, goal;
};

// Samples a task, deterministically from `seed`:
//  cage:   start and goal are random joint configurations with the tool centre
//          point inside the cage interior, rejection-sampled robot by robot
//          until each is free of itself, the obstacles and the robots before it;
//  cross:  the fixed rows of geometry/scene_layouts.h;
//  hetero: Panda starts random valid configurations, Panda goals with the tool
//          centre point in the corridor; spheres swap the corridor's ends.
// kResourceExhausted if `max_attempts` samples of one robot all fail.
absl::StatusOr<Task> SampleTask(const Scenario& scenario, uint64_t seed,
                                int max_attempts_per_robot = 100000);

// One valid composite configuration drawn as in SampleTask (cage: TCP in the
// interior; hetero: `goal_region` selects whether Panda TCPs must be in the
// corridor). Exposed for the validation experiment's random motions.
absl::StatusOr<std::vector<std::vector<float>>> SampleValidComposite(
    const Scenario& scenario, uint64_t seed, bool goal_region, int max_attempts_per_robot = 100000);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_SCENARIOS_H_
