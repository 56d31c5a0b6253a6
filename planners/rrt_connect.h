// Single-robot RRT-Connect, the VAMP way: balanced bidirectional trees, the
// direct start-goal edge first, extension by a range, and every edge checked
// by the backend's single-robot motion validation (rake over the edge's
// timesteps) on the edge discretised at 1/128.
//
//   RrtConnectPlanner planner({.range = 2.0});
//   PlanResult r = planner.Plan({team_of_one, {q_start}, {q_goal}}, {.seed = 3}, *backend);
//   // or, inside another planner (ARC): PlanRobotRrtConnect(metered, robot, ...)
//
// Only robot-obstacle and self collisions are checked: as a Planner it takes
// teams of exactly one robot; PlanRobotRrtConnect plans one robot of a team
// and ignores the others (the multi-robot planners resolve those conflicts).
#ifndef VAMRMP_PLANNERS_RRT_CONNECT_H_
#define VAMRMP_PLANNERS_RRT_CONNECT_H_

#include <string>

#include "absl/status/status.h"
#include "absl/types/span.h"
#include "planners/planner.h"
#include "planners/random.h"
#include "primitives/path.h"

namespace vamrmp {

struct RrtConnectParams {
  // Longest tree edge, in C-space units (radians for the Panda, metres for
  // the point robots).
  double range = 2.0;
};

// Plans `robot` of the backend's team from `start` to `goal` against the
// environment and itself. Inputs are trusted (the Planner boundary checked
// them). On success `path` (dimension of the robot) holds the states on the
// time grid; the status is as for PlanResult::status.
absl::Status PlanRobotRrtConnect(MeteredBackend& backend, int robot, absl::Span<const float> start,
                                 absl::Span<const float> goal, const RrtConnectParams& params,
                                 const PlannerOptions& options, const Deadline& deadline, Rng& rng,
                                 RobotPath* path, PlannerStats* stats);

class RrtConnectPlanner : public Planner {
 public:
  explicit RrtConnectPlanner(const RrtConnectParams& params = {}) : params_(params) {}
  std::string name() const override { return "rrt_connect"; }
  PlanResult Plan(const PlanningProblem& problem, const PlannerOptions& options,
                  ValidationBackend& backend) override;

 private:
  RrtConnectParams params_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_RRT_CONNECT_H_
