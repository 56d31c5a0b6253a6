// OMPL's geometric planners as VA-MRMP planners: the same PlanningProblem,
// options and PlanResult as ours, validated by any ValidationBackend through
// ompl_adapter.h. With the "fcl" backend this is the baseline a user would
// otherwise write (OMPL RRTConnect on an FCL checker); with "vamrmp" it is
// OMPL on our SIMD primitives.
//
//   OmplPlanner planner({.algorithm = OmplAlgorithm::kRrtConnect});
//   PlanResult r = planner.Plan({team, start, goal}, {.seed = 3, .time_limit_seconds = 1}, *mv);
//
// The returned paths are OMPL's solution waypoints on the 1/128 time grid,
// re-validated with MotionValidation before they are returned (a planner that
// shortens its last edge, as KPIECE1 does, may report a path whose
// discretisation differs from what it checked). Teams plan in the compound
// space of their robots (composite planning, like Composite RRT-C); KPIECE1
// needs a projection, which OMPL gives a single robot's RealVectorStateSpace
// but not a compound space, so it plans single robots only.
#ifndef VAMRMP_PLANNERS_OMPL_OMPL_PLANNER_H_
#define VAMRMP_PLANNERS_OMPL_OMPL_PLANNER_H_

#include <string>

#include "absl/status/statusor.h"
#include "planners/planner.h"
#include "planners/search_context.h"

namespace vamrmp {

enum class OmplAlgorithm { kRrtConnect, kPrm, kKpiece1 };

// "RRTConnect", "PRM", "KPIECE1".
const char* OmplAlgorithmName(OmplAlgorithm algorithm);

struct OmplPlannerParams {
  OmplAlgorithm algorithm = OmplAlgorithm::kRrtConnect;
  // The planner's range (longest edge) in C-space units; 0 keeps OMPL's
  // default (a fifth of the space's largest extent). Not used by PRM.
  double range = 0;
};

class OmplPlanner : public Planner {
 public:
  explicit OmplPlanner(const OmplPlannerParams& params = {}) : params_(params) {}
  // "ompl_rrt_connect", "ompl_prm", "ompl_kpiece1".
  std::string name() const override;

 private:
  absl::Status DoCheckParams() const override;
  absl::Status DoCheckSupported(const PlanningProblem& problem) const override;
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx, PathSet* paths) override;

  OmplPlannerParams params_;
};

// The registry row "ompl_rrt_connect" (planner_registry.cc).
struct OmplRrtConnectParams {
  double range = 0;
};
class OmplRrtConnectPlanner : public OmplPlanner {
 public:
  explicit OmplRrtConnectPlanner(const OmplRrtConnectParams& p = {})
      : OmplPlanner({OmplAlgorithm::kRrtConnect, p.range}) {}
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_OMPL_OMPL_PLANNER_H_
