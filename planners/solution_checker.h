// An independent check of a planner's answer, for tests and experiments:
// the shape of the paths, start and goal, the 1/128 speed rule per robot and
// timestep, the joint bounds, and every relation (robot vs environment and
// itself, every robot pair) at every timestep with the given backend's
// exhaustive MotionValidation (early_termination = false). With the scalar
// "ss" backend (the usual choice, made by the caller) it shares no code with
// the planners' searches and none with the "vamrmp" SIMD kernels.
//
//   std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", problem.team);
//   absl::Status ok = CheckSolution(problem, result.paths, *ss);  // OK or what is wrong, where
#ifndef VAMRMP_PLANNERS_SOLUTION_CHECKER_H_
#define VAMRMP_PLANNERS_SOLUTION_CHECKER_H_

#include "absl/status/status.h"
#include "planners/planner.h"
#include "primitives/path.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

// OK iff `paths` is a valid solution of `problem`: one path per robot of the
// robot's dimension, all of the same length, state 0 equal to the start and
// the last state equal to the goal (exactly: planners return the given
// endpoints), each step at most 1/128 in the robot's C-space (up to float
// rounding of the interpolation), within the joint bounds, and collision-free
// at every timestep according to `checker`, which must have been made for
// problem.team. The error names the robot(s), the timestep and the rule.
absl::Status CheckSolution(const PlanningProblem& problem, const PathSet& paths,
                           ValidationBackend& checker);

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_SOLUTION_CHECKER_H_
