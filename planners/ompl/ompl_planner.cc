#include "planners/ompl/ompl_planner.h"

#include <memory>
#include <vector>

#include "absl/strings/str_format.h"
#include "ompl/base/PlannerData.h"
#include "ompl/base/ProblemDefinition.h"
#include "ompl/base/ScopedState.h"
#include "ompl/geometric/PathGeometric.h"
#include "ompl/geometric/planners/kpiece/KPIECE1.h"
#include "ompl/geometric/planners/prm/PRM.h"
#include "ompl/geometric/planners/rrt/RRTConnect.h"
#include "ompl/util/Console.h"
#include "planners/ompl/ompl_adapter.h"

namespace vamrmp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

ob::PlannerPtr MakeOmplAlgorithm(const OmplPlannerParams& params,
                                 const ob::SpaceInformationPtr& si) {
  switch (params.algorithm) {
    case OmplAlgorithm::kRrtConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      if (params.range > 0) p->setRange(params.range);
      return p;
    }
    case OmplAlgorithm::kPrm:
      return std::make_shared<og::PRM>(si);
    case OmplAlgorithm::kKpiece1: {
      auto p = std::make_shared<og::KPIECE1>(si);
      if (params.range > 0) p->setRange(params.range);
      return p;
    }
  }
  return nullptr;
}

}  // namespace

const char* OmplAlgorithmName(OmplAlgorithm algorithm) {
  switch (algorithm) {
    case OmplAlgorithm::kRrtConnect:
      return "RRTConnect";
    case OmplAlgorithm::kPrm:
      return "PRM";
    case OmplAlgorithm::kKpiece1:
      return "KPIECE1";
  }
  return "?";
}

std::string OmplPlanner::name() const {
  switch (params_.algorithm) {
    case OmplAlgorithm::kRrtConnect:
      return "ompl_rrt_connect";
    case OmplAlgorithm::kPrm:
      return "ompl_prm";
    case OmplAlgorithm::kKpiece1:
      return "ompl_kpiece1";
  }
  return "ompl";
}

PlanResult OmplPlanner::Plan(const PlanningProblem& problem, const PlannerOptions& options,
                             ValidationBackend& backend) {
  const Deadline deadline(options.time_limit_seconds);
  PlanResult result;
  if (!(params_.range >= 0)) {
    result.status =
        absl::InvalidArgumentError(absl::StrFormat("range must be >= 0, got %f", params_.range));
  } else if (absl::Status s = ValidateOptions(options); !s.ok()) {
    result.status = s;
  } else {
    result.status = ValidateProblem(problem, backend);
  }
  if (!result.status.ok()) {
    result.stats.wall_seconds = deadline.Elapsed();
    return result;
  }
  // OMPL logs every solve at INFO level; our callers print their own
  // progress.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  const Team& team = *problem.team;
  MeteredBackend metered(backend, &result.stats.primitives);
  absl::StatusOr<OmplSetup> setup = MakeOmplSetup(&metered, options.seed);
  if (!setup.ok()) {
    result.status = setup.status();
    return result;
  }
  const ob::SpaceInformationPtr& si = setup->si;
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  ToOmplState(team, problem.start, start.get());
  ToOmplState(team, problem.goal, goal.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);

  ob::PlannerPtr planner = MakeOmplAlgorithm(params_, si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const double remaining = options.time_limit_seconds - deadline.Elapsed();
  ob::PlannerStatus status = planner->solve(
      ob::timedPlannerTerminationCondition(remaining > 0 ? remaining : 0.0));

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  result.stats.nodes = data.numVertices();
  result.stats.iterations = data.numVertices();

  if (!metered.ok()) {
    result.status = absl::InternalError(metered.error().message());
  } else if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = deadline.Expired()
                        ? absl::DeadlineExceededError(absl::StrFormat(
                              "OMPL %s: no solution within %g s", OmplAlgorithmName(params_.algorithm),
                              options.time_limit_seconds))
                        : absl::NotFoundError(absl::StrFormat("OMPL %s: %s",
                                                              OmplAlgorithmName(params_.algorithm),
                                                              status.asString()));
  } else {
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<CompositeConfig> waypoints;
    for (std::size_t k = 0; k < path->getStateCount(); ++k) {
      waypoints.push_back(FromOmplState(team, path->getState(k)));
    }
    // Our contract: the exact start and goal (OMPL keeps them as doubles of
    // the floats we gave, so the conversion back is exact).
    waypoints.front() = problem.start;
    waypoints.back() = problem.goal;
    result.paths = ToTimeGrid(team, waypoints);
    PadToCommonLength(&result.paths);
    if (metered.MotionValidation(result.paths)) {
      result.status = absl::OkStatus();
    } else {
      result.status = absl::InternalError(absl::StrFormat(
          "OMPL %s returned a path whose discretisation collides",
          OmplAlgorithmName(params_.algorithm)));
      result.paths.clear();
    }
  }
  result.stats.wall_seconds = deadline.Elapsed();
  return result;
}

}  // namespace vamrmp
