// ST-CBS (paper Sec. III-C): conflict-based search over space-time paths.
// The high level is a constraint tree searched best-first by cost (the sum
// over robots of the timestep at which each reaches its goal); each node's
// paths are checked with FindFirstConflict, and the earliest conflict
// (t, i, j) makes two children, one constraining robot i away from robot j
// and one the other way round. The low level re-plans only the constrained
// robot with a unidirectional space-time RRT (UST-RRT) that respects all of
// that robot's constraints.
//
//   StCbsPlanner planner({.window = 64});
//   PlanResult r = planner.Plan({team, start, goal}, {.seed = 4, .time_limit_seconds = 10}, *mv);
//   const StCbsTrace& why = planner.last_run();   // conflicts, tree sizes, constraints
//
// A constraint is a short-lived space-time obstacle: robot k must not touch
// robot o's spheres as o was placed, in the parent node, at the timesteps
// [t - window, end + window], where end is where the contact that starts at
// t ends (probed every `window` timesteps). A window around t alone makes
// a long contact, such as two robots meeting head-on, take one branching
// per window (an earlier version solved 1/10 to 3/10 16-disc crosses within
// 10 s that way, for windows of 8 to 128 timesteps). Constraints
// are checked with the backend's prioritized MV (robot k's states in the
// window against o's stored states, robot-robot only), so each backend uses
// its own collision model and "vamrmp" and "ss" answer identically. These
// queries are metered with the single-robot motion checks (robot_motion_*
// in PrimitiveStats): the paper counts FFC alone as ST-CBS's MV+FFC share.
//
// A re-planned robot may keep its old path up to any of its states every 8
// timesteps before the new window (they seed the tree), so a re-plan need
// not create conflicts earlier than the one it resolves: on the 16-disc
// cross this cut the median constraint-tree nodes expanded from 1244 to 741.
//
// UST-RRT (ST-RRT of Grothe et al. with one tree and no rewiring): nodes
// (q, t) with integer timesteps t, rooted at (start, 0); a sample (q, t) is
// drawn with t in [ceil(128 |q - start|), bound - ceil(128 |q - goal|)];
// the time bound starts at initial_bound_factor times the earliest arrival
// and grows by bound_growth after every batch_iterations samples without a
// solution; edges go forward in time and obey the 1/128 rule (slower is
// allowed: waiting); every edge is checked at every timestep against the
// environment and itself (RobotMotionValid) and against each constraint
// whose window it overlaps; after each insertion the new node tries the
// straight edge to the goal. The robot stays at its goal once it arrives
// (paths are padded), so arrival is only allowed from a timestep after
// which waiting at the goal clears every constraint.
#ifndef VAMRMP_PLANNERS_ST_CBS_H_
#define VAMRMP_PLANNERS_ST_CBS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "planners/planner.h"
#include "planners/search_context.h"
#include "primitives/path.h"

namespace vamrmp {

struct StCbsParams {
  // Margin of a constraint's time window, in timesteps: a conflict at t
  // whose contact lasts until `end` forbids [t - window, end + window].
  // 64 (half a metre or radian at full speed): on the 16-disc cross it
  // needed a third of the backend calls of 32 and fewer than 96 or 128;
  // on the 4-Panda cage and Heterogeneous 4+8 it is as good as 8 or 32.
  int window = 64;
  // Longest spatial length of a low-level tree edge, in the robot's C-space
  // units.
  double range = 2.0;
  // Low-level samples per time bound before the bound grows.
  int batch_iterations = 512;
  // First time bound: factor * (earliest possible arrival) + a slack of 64.
  // 3: room to wait out a constraint without growing the bound; with 2 the
  // 16-disc cross needed 3x the backend calls, with 4 about the same as 3.
  double initial_bound_factor = 3.0;
  double bound_growth = 2.0;
  // The bound stops growing at this multiple of the first bound.
  double max_bound_factor = 64.0;
  // Rejection attempts for one space-time sample inside the reachable set.
  int sample_attempts = 64;
  // Low-level samples a child's re-plan may draw before the child is given
  // up (a sampling planner cannot prove that no path exists). The root's
  // plans have no such cap: without them there is no search at all.
  // 2000: with 20000, a few hard re-plans took most of a 10 s trial on the
  // 16-disc cross; 500 and 2000 measured alike.
  int replan_samples = 2000;
  // Seed a re-plan's tree with the robot's old path before the new
  // constraint's window (every 8 timesteps), so it may keep that part.
  bool keep_prefix = true;
  // Constraint-tree nodes generated, root included; reaching it is
  // kResourceExhausted.
  int max_ct_nodes = 100000;
};

// One constraint on `robot`: at timestep lo + k it must not collide with
// robot `other` at configuration states.StateAt(k), k = 0..states.size()-1.
struct StConstraint {
  int robot = 0;
  int other = 0;
  std::size_t lo = 0;
  RobotPath states{1};

  std::size_t hi() const { return lo + states.size() - 1; }
};

// What the last Plan() call did, for diagnostics and tests.
struct StCbsTrace {
  uint64_t ct_nodes_generated = 0;  // root included
  uint64_t ct_nodes_expanded = 0;   // popped and checked with FFC
  uint64_t replans_failed = 0;      // children given up by the low level
  // Every constraint of the node whose paths were returned, in the order
  // they were added.
  std::vector<StConstraint> solution_constraints;
};

// kInvalidArgument naming the bad parameter(s).
absl::Status CheckStCbsParams(const StCbsParams& params);

// True iff `path` (padded with its last state) clears every constraint in
// `constraints` that is on `robot`: the low level's rule, exposed so tests
// and users can check a path against constraints. kInvalidArgument for a
// bad robot, path or constraint.
absl::StatusOr<bool> PathClearsConstraints(int robot, const RobotPath& path,
                                           const std::vector<StConstraint>& constraints,
                                           ValidationBackend& backend);

// The low level alone, from inside a search (or a test): one UST-RRT query
// for `robot` from `start` to `goal` under the constraints on it among
// `constraints`, with at most `max_samples` samples (0 = no cap; then kNotFound).
// Start and goal are trusted (the caller has checked them, as Plan's
// ValidateProblem does); parameters and constraints are checked
// (kInvalidArgument). Otherwise the status is ctx.CheckLimits'.
absl::Status PlanRobotUnderConstraints(const SearchContext& ctx, int robot,
                                       absl::Span<const float> start, absl::Span<const float> goal,
                                       const std::vector<StConstraint>& constraints,
                                       const StCbsParams& params, uint64_t max_samples,
                                       RobotPath* path);

class StCbsPlanner : public Planner {
 public:
  explicit StCbsPlanner(const StCbsParams& params = {}) : params_(params) {}
  std::string name() const override { return "st_cbs"; }

  // What the last search did (a Plan call rejected before any search
  // leaves it as it was).
  const StCbsTrace& last_run() const { return trace_; }

 private:
  absl::Status DoCheckParams() const override;
  // kNotFound when the open list empties (every child's re-plan failed).
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx, PathSet* paths) override;

  StCbsParams params_;
  StCbsTrace trace_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_ST_CBS_H_
