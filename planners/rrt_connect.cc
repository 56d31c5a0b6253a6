#include "planners/rrt_connect.h"

#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "planners/internal/rrt_connect_core.h"
#include "planners/sampler.h"
#include "primitives/composite_motion.h"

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
  // The validated edges, on the grid RobotMotionValid(a, b) checked them
  // (one robot's composite grid is its own MotionTimesteps).
  *path = std::move(PathsThroughWaypoints({dim}, waypoints)[0]);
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
