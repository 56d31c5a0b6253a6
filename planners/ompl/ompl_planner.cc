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

absl::Status OmplPlanner::DoCheckParams() const {
  if (!(params_.range >= 0)) {
    return absl::InvalidArgumentError(absl::StrFormat("range must be >= 0, got %f", params_.range));
  }
  return absl::OkStatus();
}

absl::Status OmplPlanner::DoCheckSupported(const PlanningProblem& problem) const {
  if (params_.algorithm == OmplAlgorithm::kKpiece1 && problem.team->size() > 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "OMPL KPIECE1 plans single robots only (a team of %d has no default projection)",
        problem.team->size()));
  }
  return absl::OkStatus();
}

absl::Status OmplPlanner::DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                                 PathSet* paths) {
  // OMPL logs every solve at INFO level; our callers print their own
  // progress.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Team& team = *problem.team;
  MeteredBackend& metered = ctx.backend();
  absl::StatusOr<OmplSetup> setup = MakeOmplSetup(&metered, ctx.options().seed);
  if (!setup.ok()) return setup.status();
  const ob::SpaceInformationPtr& si = setup->si;
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  ToOmplState(team, problem.start, start.get());
  ToOmplState(team, problem.goal, goal.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);

  ob::PlannerPtr planner = MakeOmplAlgorithm(params_, si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status =
      planner->solve(ob::timedPlannerTerminationCondition(ctx.deadline().Remaining()));

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  ctx.stats().nodes += data.numVertices();
  ctx.stats().iterations += data.numVertices();

  if (absl::Status s = ctx.BackendStatus(); !s.ok()) return s;
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    if (ctx.deadline().Expired()) {
      return absl::DeadlineExceededError(absl::StrFormat(
          "OMPL %s: no solution within the time limit", OmplAlgorithmName(params_.algorithm)));
    }
    return absl::NotFoundError(
        absl::StrFormat("OMPL %s: %s", OmplAlgorithmName(params_.algorithm), status.asString()));
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<CompositeConfig> waypoints;
  for (std::size_t k = 0; k < path->getStateCount(); ++k) {
    waypoints.push_back(FromOmplState(team, path->getState(k)));
  }
  // Our contract: the exact start and goal (OMPL keeps them as doubles of
  // the floats we gave, so this changes no value).
  waypoints.front() = problem.start;
  waypoints.back() = problem.goal;
  *paths = ToTimeGrid(team, waypoints);
  if (!metered.MotionValidation(*paths)) {
    paths->clear();
    if (absl::Status s = ctx.BackendStatus(); !s.ok()) return s;
    return absl::InternalError(absl::StrFormat(
        "OMPL %s returned a path whose discretisation collides",
        OmplAlgorithmName(params_.algorithm)));
  }
  return absl::OkStatus();
}

}  // namespace vamrmp
