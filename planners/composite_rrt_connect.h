// Composite RRT-C (paper Sec. III-C): RRT-Connect in the product C-space of
// the whole team (robots of different dimension concatenated), every edge
// validated by MotionValidation (Alg. 1: combined, rake, early termination)
// on the composite straight-line motion, time-scaled so every robot starts
// and stops with the others (DiscretiseCompositeMotion's grid).
//
//   CompositeRrtConnectPlanner planner({.range = 3.0});
//   PlanResult r = planner.Plan({team, start, goal}, {.seed = 1, .time_limit_seconds = 5}, *mv);
//   // r.paths: the discretised concatenation of the composite edges
//
// Inside another planner (ARC's local subproblems), on robots R of a team:
// make a backend for the sub-team R (a Team of those robots in the same
// environment; e.g. MakeValidationBackend(name, sub_team)), meter it into
// the same statistics and plan with a child context:
//
//   MeteredBackend sub(*sub_backend, &ctx.stats().primitives);
//   absl::Status s = PlanCompositeRrtConnect(ctx.WithBackend(sub).WithIterationBudget(n),
//                                            local_start, local_goal, params, &local_paths);
//
// The robots outside R are then not seen (a new conflict with them is found
// by the caller's next FindFirstConflict).
#ifndef VAMRMP_PLANNERS_COMPOSITE_RRT_CONNECT_H_
#define VAMRMP_PLANNERS_COMPOSITE_RRT_CONNECT_H_

#include <string>

#include "absl/status/status.h"
#include "planners/planner.h"
#include "planners/search_context.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

struct CompositeRrtConnectParams {
  // Longest tree edge, as Euclidean distance in the composite C-space.
  double range = 3.0;
  // The MV variant; the paper's planners use combined + rake.
  MvOptions mv;
};

// kInvalidArgument naming a bad parameter (range must be positive).
absl::Status CheckCompositeRrtConnectParams(const CompositeRrtConnectParams& params);

// Plans every robot of ctx.team() together from `start` to `goal` (one
// configuration per robot, trusted: the caller checked them, e.g. with
// ValidateProblem). On success `paths` holds one path per robot, all of the
// same length: exactly the concatenation of the validated composite edges.
// Iterations, nodes and primitive calls add to ctx.stats().
absl::Status PlanCompositeRrtConnect(const SearchContext& ctx, const CompositeConfig& start,
                                     const CompositeConfig& goal,
                                     const CompositeRrtConnectParams& params, PathSet* paths);

class CompositeRrtConnectPlanner : public Planner {
 public:
  explicit CompositeRrtConnectPlanner(const CompositeRrtConnectParams& params = {})
      : params_(params) {}
  std::string name() const override { return "composite_rrt_connect"; }

 private:
  absl::Status DoCheckParams() const override { return CheckCompositeRrtConnectParams(params_); }
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                      PathSet* paths) override {
    return PlanCompositeRrtConnect(ctx, problem.start, problem.goal, params_, paths);
  }

  CompositeRrtConnectParams params_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_COMPOSITE_RRT_CONNECT_H_
