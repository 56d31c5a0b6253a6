// MoveIt MotionPlanRequest files (YAML) as a start and goal configuration of
// one robot: the start from start_state.joint_state, the goal from the joint
// constraints of goal_constraints, both by joint name.
//
//   absl::StatusOr<JointRequest> r = LoadMotionPlanRequest("request0001.yaml", panda.description().joint_names);
//   // r->start, r->goal: one value per planning joint, in the model's order
//
// Joints of the file that the robot does not plan (MotionBenchMaker lists
// the Panda's two finger joints, fixed open in the model) are ignored in the
// start state; a goal constraint on such a joint, a planning joint missing
// from the start or the goal, a second goal (MoveIt would accept either), or
// a missing goal is an error naming the file and the field. Bounds and
// collisions are the planner's to check (ValidateProblem).
#ifndef VAMRMP_PROBLEMS_MOTION_PLAN_REQUEST_H_
#define VAMRMP_PROBLEMS_MOTION_PLAN_REQUEST_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace vamrmp {

struct JointRequest {
  std::vector<float> start, goal;
  std::string group_name;  // as given in the file ("" if absent)
};

absl::StatusOr<JointRequest> LoadMotionPlanRequest(const std::string& path,
                                                   const std::vector<std::string>& joint_names);
// The same for YAML text; `name` stands for the file in messages.
absl::StatusOr<JointRequest> ParseMotionPlanRequest(const std::string& text,
                                                    const std::string& name,
                                                    const std::vector<std::string>& joint_names);

}  // namespace vamrmp

#endif  // VAMRMP_PROBLEMS_MOTION_PLAN_REQUEST_H_
