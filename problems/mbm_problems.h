// A folder of MotionBenchMaker problems: sceneNNNN.yaml (MoveIt
// PlanningScene) and requestNNNN.yaml (MoveIt MotionPlanRequest) pairs, read
// into environments and joint-space queries for one robot.
//
//   absl::StatusOr<std::vector<MbmProblem>> family =
//       LoadMbmFamily("third_party/mbm_panda/box_panda", panda.description().joint_names);
//
// Every request must have its scene (and the other way round); problems come
// in the order of their number. Any file that does not load stops the whole
// family with that file's error: a benchmark over a silently shorter list
// would report the wrong thing.
#ifndef VAMRMP_PROBLEMS_MBM_PROBLEMS_H_
#define VAMRMP_PROBLEMS_MBM_PROBLEMS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "geometry/environment.h"
#include "problems/motion_plan_request.h"
#include "problems/planning_scene.h"

namespace vamrmp {

struct MbmProblem {
  std::string name;  // "box_panda/0001"
  Environment environment;
  JointRequest request;
};

absl::StatusOr<std::vector<MbmProblem>> LoadMbmFamily(const std::string& folder,
                                                      const std::vector<std::string>& joint_names,
                                                      const PlanningSceneOptions& options = {});

// The family folders (those holding at least one requestNNNN.yaml) directly
// inside `root`, sorted by name.
absl::StatusOr<std::vector<std::string>> ListMbmFamilies(const std::string& root);

}  // namespace vamrmp

#endif  // VAMRMP_PROBLEMS_MBM_PROBLEMS_H_
