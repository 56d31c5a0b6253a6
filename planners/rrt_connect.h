// Single-robot RRT-Connect, the VAMP way: balanced bidirectional trees, the
// direct start-goal edge first, extension by a range, and every edge checked
// by the backend's single-robot motion validation (rake over the edge's
// timesteps) on the edge discretised at 1/128.
//
//   RrtConnectPlanner planner({.range = 2.0});
//   PlanResult r = planner.Plan({team_of_one, {q_start}, {q_goal}}, {.seed = 3}, *backend);
//   // inside another planner (ARC): PlanRobotRrtConnect(ctx, robot, q_start, q_goal, {}, &path)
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
#include "planners/search_context.h"
#include "primitives/path.h"

namespace vamrmp {

struct RrtConnectParams {
  // Longest tree edge, in C-space units (radians for the Panda, metres for
  // the point robots). Measured on one Panda (//experiments:single_robot_benchmark
  // --ranges=1,1.5,2,2.5,3 on 50 cage queries and the three vendored
  // MotionBenchMaker families, seeds 1-4; the search's cost is the states it
  // checks, 90-95% of its time): 1.5 checks 5-8% fewer states than 2;
  // 1, 2.5 and 3 each win on some sets and lose 15-40% on others (1 in the
  // cage, 2.5 and 3 on bookshelf_small and table_pick). 2 stays the default:
  // the differences are of the size the seed alone makes.
  double range = 2.0;
};

// kInvalidArgument naming a bad parameter (range must be positive).
absl::Status CheckRrtConnectParams(const RrtConnectParams& params);

// Plans `robot` of ctx.team() from `start` to `goal` against the environment
// and itself, with ctx's generator, deadline, caps and statistics (the
// iterations and nodes add to ctx.stats()). Inputs are trusted: the caller
// checked them (Plan's ValidateProblem, CheckRrtConnectParams). On success
// `path` (the robot's dimension) runs from start to goal on the time grid;
// the status is ctx.CheckLimits' otherwise.
absl::Status PlanRobotRrtConnect(const SearchContext& ctx, int robot,
                                 absl::Span<const float> start, absl::Span<const float> goal,
                                 const RrtConnectParams& params, RobotPath* path);

class RrtConnectPlanner : public Planner {
 public:
  explicit RrtConnectPlanner(const RrtConnectParams& params = {}) : params_(params) {}
  std::string name() const override { return "rrt_connect"; }

 private:
  absl::Status DoCheckParams() const override { return CheckRrtConnectParams(params_); }
  absl::Status DoCheckSupported(const PlanningProblem& problem) const override;
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                      PathSet* paths) override;

  RrtConnectParams params_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_RRT_CONNECT_H_
