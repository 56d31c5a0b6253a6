// What every multi-robot planner shares: the problem, the options (explicit
// seed, time limit), the result (timestep-synchronised paths or a failure
// reason, plus statistics) and the boundary checks of start and goal.
//
//   std::unique_ptr<Planner> planner = *MakePlanner("composite_rrt_connect");  // registry
//   PlanResult r = planner->Plan({team, start, goal}, options, *backend);
//   if (r.solved()) UsePaths(r.paths); else std::cerr << r.status;
//
// The options, statistics, deadline, metered backend and the per-search
// context are in planners/search_context.h (included here).
//
// Planners know the primitives only through ValidationBackend, so the same
// seeded search runs with "vamrmp", "ss" or "fcl"; "vamrmp" and "ss" answer
// every query identically, so a seeded search makes the same decisions with
// either (tested) and only the time differs.
#ifndef VAMRMP_PLANNERS_PLANNER_H_
#define VAMRMP_PLANNERS_PLANNER_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"
#include "planners/search_context.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

// One configuration per robot, in team order.
using CompositeConfig = std::vector<std::vector<float>>;

struct PlanningProblem {
  std::shared_ptr<const Team> team;
  CompositeConfig start, goal;
};

struct PlanResult {
  // OK: solved, `paths` hold the solution. Otherwise the reason:
  //   kInvalidArgument    bad start/goal (dimension, NaN, bounds, collision)
  //                       or a problem the planner does not handle;
  //   kDeadlineExceeded   the time limit passed;
  //   kResourceExhausted  the iteration or node cap was reached;
  //   kFailedPrecondition the planner's method cannot solve this problem
  //                       (pp_st_rrt: the sampled priority order is infeasible);
  //   kInternal           a backend call failed, or the planner returned paths
  //                       that break this contract (a bug: inputs are checked).
  absl::Status status = absl::UnknownError("not run");
  // One path per robot on the 1/128 time grid, all of the same length
  // (shorter ones padded with their goal), from the start to the goal.
  PathSet paths;
  PlannerStats stats;

  bool solved() const { return status.ok(); }
};

// A planner. Plan() is the same for every planner: it checks the options
// (ValidateOptions), the planner's parameters (DoCheckParams), that it
// handles the problem (DoCheckSupported) and the problem itself
// (ValidateProblem), starts the deadline, seeds the generator with options.seed, meters the
// backend into the result's statistics (from the start and goal check on:
// one MotionValidation of the two-timestep paths start, goal), runs DoPlan,
// pads the paths to a common length and records the wall time. A planner implements only the
// private hooks:
//
//   class MyPlanner : public Planner {
//    public:
//     std::string name() const override { return "my_planner"; }
//    private:
//     absl::Status DoCheckParams() const override;        // optional
//     absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx,
//                         PathSet* paths) override;         // the search
//   };
class Planner {
 public:
  virtual ~Planner() = default;
  // The registry name, e.g. "composite_rrt_connect".
  virtual std::string name() const = 0;
  // `backend` must have been made for problem.team. Bad options, parameters
  // or start/goal are kInvalidArgument before any search (zero iterations).
  PlanResult Plan(const PlanningProblem& problem, const PlannerOptions& options,
                  ValidationBackend& backend);
  // The planner's own parameters (e.g. a positive range): OK or
  // kInvalidArgument naming the parameter and its value. Plan checks them
  // too; MakePlanner (planner_registry.h) checks them when it makes one.
  absl::Status CheckParams() const { return DoCheckParams(); }

 private:
  virtual absl::Status DoCheckParams() const { return absl::OkStatus(); }
  // Problems the planner does not handle (e.g. rrt_connect and a team of
  // two), kInvalidArgument. Called with a non-null team, before
  // ValidateProblem.
  virtual absl::Status DoCheckSupported(const PlanningProblem& problem) const {
    return absl::OkStatus();
  }
  // The search, on a validated problem. On OK, `paths` (empty on entry)
  // holds one path per robot from exactly problem.start to exactly
  // problem.goal on the 1/128 grid (Plan pads them to one length and checks
  // their shape and endpoints: a violation is kInternal). Otherwise the
  // status is as for PlanResult::status, usually ctx.CheckLimits(...).
  virtual absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                              PathSet* paths) = 0;
};

// The boundary checks every planner runs first: a team, a backend for that
// team, start and goal of the right shape, finite and within bounds
// (Team::CheckComposite), each robot free of the environment and itself,
// and no two robots in contact. The message names the configuration
// ("start"/"goal"), the robot(s) and the reason.
absl::Status ValidateProblem(const PlanningProblem& problem, ValidationBackend& backend);

// Pads every path with its last state to the longest one's size, as the
// result contract requires.
void PadToCommonLength(PathSet* paths);

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_PLANNER_H_
