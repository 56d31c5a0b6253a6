#include "planners/composite_rrt_connect.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "planners/internal/discretise.h"
#include "planners/internal/rrt_connect_core.h"
#include "planners/random.h"

namespace vamrmp {
namespace {

int CompositeTimesteps(const std::vector<int>& dims, const std::vector<int>& offsets,
                       const float* a, const float* b) {
  int timesteps = 1;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const std::size_t d = dims[i];
    timesteps = std::max(timesteps, MotionTimesteps({a + offsets[i], d}, {b + offsets[i], d}));
  }
  return timesteps;
}

// The composite straight-line motion a -> b (concatenated configurations)
// into `paths`, on the grid of DiscretiseCompositeMotion: T = the longest
// robot's MotionTimesteps, every robot interpolated over T (the states
// RobotPath::AppendMotion would write; see internal/discretise.h).
void DiscretiseInto(const std::vector<int>& dims, const std::vector<int>& offsets, const float* a,
                    const float* b, std::vector<float>* s, std::vector<float>* buffer,
                    PathSet* paths) {
  const int timesteps = CompositeTimesteps(dims, offsets, a, b);
  planners_internal::InterpolationTable(timesteps, s);
  for (std::size_t i = 0; i < dims.size(); ++i) {
    (*paths)[i] = planners_internal::MotionPath(a + offsets[i], b + offsets[i], dims[i], timesteps,
                                                *s, buffer);
  }
}

}  // namespace

PlanResult CompositeRrtConnectPlanner::Plan(const PlanningProblem& problem,
                                            const PlannerOptions& options,
                                            ValidationBackend& backend) {
  const Deadline deadline(options.time_limit_seconds);
  PlanResult result;
  if (!(params_.range > 0)) {
    result.status = absl::InvalidArgumentError(
        absl::StrFormat("range must be positive, got %f", params_.range));
  } else if (absl::Status s = ValidateOptions(options); !s.ok()) {
    result.status = s;
  } else {
    result.status = ValidateProblem(problem, backend);
  }
  if (!result.status.ok()) {
    result.stats.wall_seconds = deadline.Elapsed();
    return result;
  }

  const Team& team = *problem.team;
  const std::vector<int>& dims = team.dimensions();
  std::vector<int> offsets(dims.size());
  planners_internal::BoxSpace space;
  space.dimension = team.composite_dimension();
  std::vector<float> start, goal;
  for (std::size_t i = 0; i < team.size(); ++i) {
    offsets[i] = static_cast<int>(start.size());
    const RobotDescription& d = team.model(i).description();
    space.lower.insert(space.lower.end(), d.lower.begin(), d.lower.end());
    space.upper.insert(space.upper.end(), d.upper.begin(), d.upper.end());
    start.insert(start.end(), problem.start[i].begin(), problem.start[i].end());
    goal.insert(goal.end(), problem.goal[i].begin(), problem.goal[i].end());
  }

  // One allocation per robot and edge remains (FromStates takes a vector):
  // RobotPath has no way to refill a path in place.
  PathSet edge;
  for (const int d : dims) edge.emplace_back(d);
  std::vector<float> buffer, s_table;
  MeteredBackend metered(backend, &result.stats.primitives);
  auto edge_valid = [&](const float* a, const float* b) {
    DiscretiseInto(dims, offsets, a, b, &s_table, &buffer, &edge);
    return metered.MotionValidation(edge, params_.mv);
  };
  Rng rng(options.seed);
  std::vector<std::vector<float>> waypoints;
  result.status = planners_internal::RunRrtConnect(
      space, start.data(), goal.data(), {params_.range}, options, deadline, rng, edge_valid,
      [&] { return metered.ok(); }, &waypoints, &result.stats);
  if (!metered.ok()) result.status = absl::InternalError(metered.error().message());
  if (result.status.ok()) {
    // The solution is exactly the concatenation of the validated edges.
    std::vector<std::vector<float>> states(dims.size());
    for (std::size_t i = 0; i < dims.size(); ++i) {
      const float* q0 = waypoints[0].data() + offsets[i];
      states[i].assign(q0, q0 + dims[i]);
    }
    for (std::size_t k = 1; k < waypoints.size(); ++k) {
      const float* a = waypoints[k - 1].data();
      const float* b = waypoints[k].data();
      const int timesteps = CompositeTimesteps(dims, offsets, a, b);
      for (std::size_t i = 0; i < dims.size(); ++i) {
        planners_internal::AppendMotionStates(a + offsets[i], b + offsets[i], dims[i], timesteps,
                                              &states[i]);
      }
    }
    for (std::size_t i = 0; i < dims.size(); ++i) {
      result.paths.push_back(*RobotPath::FromStates(dims[i], std::move(states[i])));
    }
    PadToCommonLength(&result.paths);
  }
  result.stats.wall_seconds = deadline.Elapsed();
  return result;
}

}  // namespace vamrmp
