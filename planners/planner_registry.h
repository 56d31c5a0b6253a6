// Planners by name, with their tuning parameters as name=value pairs, so
// experiments take `--planners=composite_rrt_connect,pp_st_rrt` and
// `--planner_params=range=2` and gain new planners without code changes.
//
//   absl::StatusOr<PlannerParams> params = ParsePlannerParams("range=1.5,batch_iterations=128");
//   absl::StatusOr<std::unique_ptr<Planner>> planner = MakePlanner("pp_st_rrt", *params);
//   PlanResult r = (*planner)->Plan(problem, options, *backend);
#ifndef VAMRMP_PLANNERS_PLANNER_REGISTRY_H_
#define VAMRMP_PLANNERS_PLANNER_REGISTRY_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "planners/planner.h"

namespace vamrmp {

// Parameter name -> value. Which names a planner accepts:
//   rrt_connect, composite_rrt_connect: range
//   ompl_rrt_connect, ompl_kpiece1: range (0 = OMPL's default)
//   pp_st_rrt: range, batch_iterations, initial_bound_factor, bound_growth,
//              max_bound_factor, goal_roots_per_batch, sample_attempts
using PlannerParams = std::map<std::string, double>;

// "name=value,name=value" (empty: no parameters); kInvalidArgument naming
// the malformed entry.
absl::StatusOr<PlannerParams> ParsePlannerParams(const std::string& text);

// kInvalidArgument for an unknown planner name (listing the known ones) or
// a parameter the planner does not have (naming it).
absl::StatusOr<std::unique_ptr<Planner>> MakePlanner(const std::string& name,
                                                     const PlannerParams& params = {});

// The registered names, in the order experiments list them.
const std::vector<std::string>& PlannerNames();

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_PLANNER_REGISTRY_H_
