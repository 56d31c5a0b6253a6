// PP-ST-RRT (paper Sec. III-C): prioritized planning, robots one at a time
// in a priority order sampled from the seed (Pandas before flying spheres,
// so spheres never plan through a Panda's base), each with a space-time RRT
// over (q, t), t in integer timesteps, that treats the higher-priority
// robots' paths as dynamic obstacles through the prioritized MV.
//
//   PpStRrtPlanner planner({.range = 2.0});
//   PlanResult r = planner.Plan({team, start, goal}, {.seed = 4, .time_limit_seconds = 10}, *mv);
//
// Per robot (ST-RRT of Grothe et al., without rewiring):
//  - bidirectional: the start tree grows from (q_start, 0), the goal tree
//    from goal roots (q_goal, t_g), t_g sampled in a time bound that grows by
//    a factor after every batch of samples that did not solve;
//  - an edge (q1, t1) -> (q2, t2) obeys the 1/128 rule: t2 > t1 and
//    ceil(128 |q2 - q1|) <= t2 - t1; it is sampled at t1..t2 by linear
//    interpolation and validated against the higher-priority paths with
//    PrioritizedMotionValid (time offset t1); the first robot, which has no
//    higher-priority robots, uses the single-robot RobotMotionValid;
//  - a robot must stay free at its goal while any higher-priority robot
//    still moves: goal roots are only placed at t_g from which waiting at
//    the goal up to the end of the longest higher-priority path is valid
//    (the earliest such t_g is found by bisection, waiting being monotone);
//    higher-priority robots are parked at their goals after their paths end.
#ifndef VAMRMP_PLANNERS_PP_ST_RRT_H_
#define VAMRMP_PLANNERS_PP_ST_RRT_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "planners/planner.h"
#include "planners/random.h"
#include "primitives/team.h"

namespace vamrmp {

struct PpStRrtParams {
  // Longest spatial length of a tree edge, in the robot's C-space units.
  double range = 2.0;
  // Samples per time bound; after that many without a solution the bound
  // grows (ST-RRT's batches).
  int batch_iterations = 256;
  // First bound: factor * (earliest possible arrival) + kBoundSlack timesteps.
  double initial_bound_factor = 1.5;
  double bound_growth = 2.0;
  // The bound stops growing at this multiple of the first bound: paths much
  // slower than that are not worth their validation cost.
  double max_bound_factor = 64.0;
  // New goal roots per batch, in the newly opened part of the time bound.
  int goal_roots_per_batch = 4;
  // Rejection attempts for one space-time sample inside the reachable set.
  int sample_attempts = 64;
};

// A priority order sampled from `rng`: a uniform permutation, then robots of
// kind kPanda moved before all others (order kept within each kind).
std::vector<int> SamplePriorityOrder(const Team& team, Rng& rng);

// kInvalidArgument naming the bad parameter(s).
absl::Status CheckPpStRrtParams(const PpStRrtParams& params);

class PpStRrtPlanner : public Planner {
 public:
  explicit PpStRrtPlanner(const PpStRrtParams& params = {}) : params_(params) {}
  std::string name() const override { return "pp_st_rrt"; }

 private:
  absl::Status DoCheckParams() const override;
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                      PathSet* paths) override;

  PpStRrtParams params_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_PP_ST_RRT_H_
