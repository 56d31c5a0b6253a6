#include "planners/composite_rrt_connect.h"

#include <vector>

#include "absl/strings/str_format.h"
#include "planners/internal/rrt_connect_core.h"
#include "planners/sampler.h"
#include "primitives/composite_motion.h"

namespace vamrmp {

absl::Status CheckCompositeRrtConnectParams(const CompositeRrtConnectParams& params) {
  if (!(params.range > 0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("range must be positive, got %f", params.range));
  }
  return absl::OkStatus();
}

absl::Status PlanCompositeRrtConnect(const SearchContext& ctx, const CompositeConfig& start,
                                     const CompositeConfig& goal,
                                     const CompositeRrtConnectParams& params, PathSet* paths) {
  const Team& team = ctx.team();
  const std::vector<int>& dims = team.dimensions();
  std::vector<float> q_start, q_goal;
  for (std::size_t i = 0; i < team.size(); ++i) {
    q_start.insert(q_start.end(), start[i].begin(), start[i].end());
    q_goal.insert(q_goal.end(), goal[i].begin(), goal[i].end());
  }
  const ConfigurationSampler team_space = ConfigurationSampler::ForTeam(team);
  const ConfigurationSampler& space = params.space != nullptr ? *params.space : team_space;

  // Edges are validated from their endpoints: the backend generates each
  // batch's states as it checks them, so an edge that fails early costs one
  // batch and no edge is ever built as a path.
  const std::size_t composite_dim = q_start.size();
  auto edge_valid = [&](const float* a, const float* b) {
    return ctx.backend().MotionValidation({a, composite_dim}, {b, composite_dim}, params.mv);
  };
  std::vector<std::vector<float>> waypoints;
  absl::Status s = planners_internal::RunRrtConnect(ctx, space, q_start.data(), q_goal.data(),
                                                    params.range, edge_valid, &waypoints);
  if (!s.ok()) return s;
  // The solution is exactly the concatenation of the validated edges.
  *paths = PathsThroughWaypoints(dims, waypoints);
  return absl::OkStatus();
}

}  // namespace vamrmp
