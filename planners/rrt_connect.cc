#include "planners/rrt_connect.h"

#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "planners/internal/discretise.h"
#include "planners/internal/rrt_connect_core.h"

namespace vamrmp {

absl::Status PlanRobotRrtConnect(MeteredBackend& backend, int robot, absl::Span<const float> start,
                                 absl::Span<const float> goal, const RrtConnectParams& params,
                                 const PlannerOptions& options, const Deadline& deadline, Rng& rng,
                                 RobotPath* path, PlannerStats* stats) {
  const RobotModel& model = backend.backend().team().model(robot);
  const int dim = static_cast<int>(model.dof());
  planners_internal::BoxSpace space{dim, model.description().lower, model.description().upper};
  // One allocation per edge remains: RobotPath can only take over a vector
  // (FromStates), not be refilled in place.
  std::vector<float> buffer;
  auto edge_valid = [&](const float* a, const float* b) {
    const RobotPath edge = planners_internal::MotionPath(
        a, b, dim, MotionTimesteps({a, std::size_t(dim)}, {b, std::size_t(dim)}), &buffer);
    return backend.RobotMotionValid(robot, edge);
  };
  std::vector<std::vector<float>> waypoints;
  absl::Status s = planners_internal::RunRrtConnect(
      space, start.data(), goal.data(), {params.range}, options, deadline, rng, edge_valid,
      [&] { return backend.ok(); }, &waypoints, stats);
  if (!backend.ok()) return absl::InternalError(backend.error().message());
  if (!s.ok()) return s;
  std::vector<float> states(waypoints[0]);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    planners_internal::AppendMotionStates(waypoints[k - 1].data(), waypoints[k].data(), dim,
                                          MotionTimesteps(waypoints[k - 1], waypoints[k]), &states);
  }
  *path = *RobotPath::FromStates(dim, std::move(states));
  return absl::OkStatus();
}

PlanResult RrtConnectPlanner::Plan(const PlanningProblem& problem, const PlannerOptions& options,
                                   ValidationBackend& backend) {
  const Deadline deadline(options.time_limit_seconds);
  PlanResult result;
  if (!(params_.range > 0)) {
    result.status = absl::InvalidArgumentError(
        absl::StrFormat("range must be positive, got %f", params_.range));
  } else if (absl::Status s = ValidateOptions(options); !s.ok()) {
    result.status = s;
  } else if (problem.team != nullptr && problem.team->size() != 1) {
    result.status = absl::InvalidArgumentError(
        absl::StrFormat("rrt_connect plans one robot; the team has %d", problem.team->size()));
  } else {
    result.status = ValidateProblem(problem, backend);
  }
  if (result.status.ok()) {
    MeteredBackend metered(backend, &result.stats.primitives);
    Rng rng(options.seed);
    RobotPath path(problem.team->dimensions()[0]);
    result.status = PlanRobotRrtConnect(metered, 0, problem.start[0], problem.goal[0], params_,
                                        options, deadline, rng, &path, &result.stats);
    if (result.status.ok()) result.paths.push_back(std::move(path));
  }
  result.stats.wall_seconds = deadline.Elapsed();
  return result;
}

}  // namespace vamrmp
