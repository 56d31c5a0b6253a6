// Multi-robot planning problems as files: robots (model, base pose, start,
// goal) and a world in MoveIt's collision_objects schema, so a problem can be
// written down, shared, edited and planned with
// `planner_benchmark --problem=FILE`.
//
//   absl::StatusOr<PlanningProblem> p = LoadProblemFile("experiments/problems/cage-4.yaml");
//   absl::Status s = SaveProblemFile(*p, "/tmp/copy.yaml");   // reads back as the same problem
//
// The format (every number a float written with 9 significant digits, so a
// problem survives the round trip; rotations as unit quaternions x, y, z, w):
//
//   robots:
//     - model: panda                       # the built-in Panda
//       base: {position: [0.6, 0, 0], orientation: [0, 0, 1, 0]}
//       start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
//       goal:  [...]
//     - model: mobile_sphere               # or flying_sphere
//       radius: 0.25
//       lower: [-5, -5]                    # optional: the model's defaults
//       upper: [5, 5]
//       start: [-3, -3]
//       goal: [-3, 3]
//   world:
//     collision_objects:                   # as in a MoveIt PlanningScene (planning_scene.h)
//       - id: post0
//         primitives: [{type: cylinder, dimensions: [1.8, 0.025]}]
//         primitive_poses: [{position: [0.475, 0.475, 0.9], orientation: [0, 0, 0, 1]}]
//
// Start and goal are checked for their dimension here; bounds and collisions
// are the planner's boundary checks (ValidateProblem), as for any problem.
#ifndef VAMRMP_PROBLEMS_PROBLEM_FILE_H_
#define VAMRMP_PROBLEMS_PROBLEM_FILE_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "planners/planner.h"

namespace vamrmp {

absl::StatusOr<PlanningProblem> LoadProblemFile(const std::string& path);
// The same for YAML text; `name` stands for the file in messages.
absl::StatusOr<PlanningProblem> ParseProblemFile(const std::string& text, const std::string& name);

// The problem in the format above. Fails for a model the format cannot name.
absl::StatusOr<std::string> ProblemYaml(const PlanningProblem& problem);
absl::Status SaveProblemFile(const PlanningProblem& problem, const std::string& path);

}  // namespace vamrmp

#endif  // VAMRMP_PROBLEMS_PROBLEM_FILE_H_
