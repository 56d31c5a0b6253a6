#include "planners/composite_rrt_connect.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "planners/internal/rrt_connect_core.h"
#include "planners/sampler.h"

namespace vamrmp {
namespace {

// T of the composite motion a -> b (concatenated configurations): the
// longest robot's MotionTimesteps, as in DiscretiseCompositeMotion.
int CompositeTimesteps(const std::vector<int>& dims, const std::vector<int>& offsets,
                       const float* a, const float* b) {
  int timesteps = 1;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const std::size_t d = dims[i];
    timesteps = std::max(timesteps, MotionTimesteps({a + offsets[i], d}, {b + offsets[i], d}));
  }
  return timesteps;
}

}  // namespace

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
  std::vector<int> offsets(dims.size());
  std::vector<float> q_start, q_goal;
  for (std::size_t i = 0; i < team.size(); ++i) {
    offsets[i] = static_cast<int>(q_start.size());
    q_start.insert(q_start.end(), start[i].begin(), start[i].end());
    q_goal.insert(q_goal.end(), goal[i].begin(), goal[i].end());
  }
  const ConfigurationSampler space = ConfigurationSampler::ForTeam(team);

  // The composite edge, refilled in place per edge (no allocation once the
  // paths are large enough).
  PathSet edge;
  for (const int d : dims) edge.emplace_back(d);
  auto edge_valid = [&](const float* a, const float* b) {
    const int timesteps = CompositeTimesteps(dims, offsets, a, b);
    for (std::size_t i = 0; i < dims.size(); ++i) {
      edge[i].AssignMotion(a + offsets[i], b + offsets[i], timesteps);
    }
    return ctx.backend().MotionValidation(edge, params.mv);
  };
  std::vector<std::vector<float>> waypoints;
  absl::Status s = planners_internal::RunRrtConnect(ctx, space, q_start.data(), q_goal.data(),
                                                    params.range, edge_valid, &waypoints);
  if (!s.ok()) return s;
  // The solution is exactly the concatenation of the validated edges.
  PathSet result;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    result.emplace_back(dims[i]);
    result[i].Append(waypoints[0].data() + offsets[i]);
  }
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const int timesteps =
        CompositeTimesteps(dims, offsets, waypoints[k - 1].data(), waypoints[k].data());
    for (std::size_t i = 0; i < dims.size(); ++i) {
      result[i].AppendMotion(waypoints[k].data() + offsets[i], timesteps);
    }
  }
  *paths = std::move(result);
  return absl::OkStatus();
}

}  // namespace vamrmp
