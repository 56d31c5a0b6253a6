#include "planners/rrt_connect.h"

#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "planners/internal/rrt_connect_core.h"
#include "planners/sampler.h"

namespace vamrmp {

absl::Status CheckRrtConnectParams(const RrtConnectParams& params) {
  if (!(params.range > 0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("range must be positive, got %f", params.range));
  }
  return absl::OkStatus();
}

absl::Status PlanRobotRrtConnect(const SearchContext& ctx, int robot,
                                 absl::Span<const float> start, absl::Span<const float> goal,
                                 const RrtConnectParams& params, RobotPath* path) {
  const RobotModel& model = ctx.team().model(robot);
  const int dim = static_cast<int>(model.dof());
  const ConfigurationSampler space = ConfigurationSampler::ForRobot(model);
  // From the endpoints: states are generated per batch as they are checked.
  auto edge_valid = [&](const float* a, const float* b) {
    return ctx.backend().RobotMotionValid(robot, {a, std::size_t(dim)}, {b, std::size_t(dim)});
  };
  std::vector<std::vector<float>> waypoints;
  absl::Status s = planners_internal::RunRrtConnect(ctx, space, start.data(), goal.data(),
                                                    params.range, edge_valid, &waypoints);
  if (!s.ok()) return s;
  // Sized once, as Composite RRT-C does: growing the path edge by edge
  // copied it (a tenth of a single-robot plan's time in the profile).
  std::vector<int> timesteps(waypoints.size(), 0);
  std::size_t total = 1;
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    timesteps[k] = MotionTimesteps(waypoints[k - 1], waypoints[k]);
    total += static_cast<std::size_t>(timesteps[k]);
  }
  RobotPath result(dim);
  result.Reserve(total);
  result.Append(waypoints[0].data());
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    result.AppendMotion(waypoints[k].data(), timesteps[k]);
  }
  *path = std::move(result);
  return absl::OkStatus();
}

absl::Status RrtConnectPlanner::DoCheckSupported(const PlanningProblem& problem) const {
  if (problem.team->size() != 1) {
    return absl::InvalidArgumentError(
        absl::StrFormat("rrt_connect plans one robot; the team has %d", problem.team->size()));
  }
  return absl::OkStatus();
}

absl::Status RrtConnectPlanner::DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                                       PathSet* paths) {
  RobotPath path(problem.team->dimensions()[0]);
  absl::Status s =
      PlanRobotRrtConnect(ctx, 0, problem.start[0], problem.goal[0], params_, &path);
  if (s.ok()) paths->push_back(std::move(path));
  return s;
}

}  // namespace vamrmp
