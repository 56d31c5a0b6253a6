// Composite RRT-C (paper Sec. III-C): RRT-Connect in the product C-space of
// the whole team (robots of different dimension concatenated), every edge
// validated by MotionValidation (Alg. 1: combined, rake, early termination)
// on the composite straight-line motion, time-scaled so every robot starts
// and stops with the others (DiscretiseCompositeMotion's grid).
//
//   CompositeRrtConnectPlanner planner({.range = 3.0});
//   PlanResult r = planner.Plan({team, start, goal}, {.seed = 1, .time_limit_seconds = 5}, *mv);
//   // r.paths: the discretised concatenation of the composite edges
#ifndef VAMRMP_PLANNERS_COMPOSITE_RRT_CONNECT_H_
#define VAMRMP_PLANNERS_COMPOSITE_RRT_CONNECT_H_

#include <string>

#include "planners/planner.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

struct CompositeRrtConnectParams {
  // Longest tree edge, as Euclidean distance in the composite C-space.
  double range = 3.0;
  // The MV variant; the paper's planners use combined + rake.
  MvOptions mv;
};

class CompositeRrtConnectPlanner : public Planner {
 public:
  explicit CompositeRrtConnectPlanner(const CompositeRrtConnectParams& params = {})
      : params_(params) {}
  std::string name() const override { return "composite_rrt_connect"; }
  PlanResult Plan(const PlanningProblem& problem, const PlannerOptions& options,
                  ValidationBackend& backend) override;

 private:
  CompositeRrtConnectParams params_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_COMPOSITE_RRT_CONNECT_H_
