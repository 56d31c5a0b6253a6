#include "planners/planner.h"

#include <algorithm>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace vamrmp {
namespace {

absl::Status CheckConfigurationFree(const char* which, const CompositeConfig& q,
                                    ValidationBackend& backend) {
  const Team& team = backend.team();
  for (std::size_t i = 0; i < team.size(); ++i) {
    absl::StatusOr<bool> free = backend.StateValid(static_cast<int>(i), q[i]);
    if (!free.ok()) return free.status();
    if (!*free) {
      return absl::InvalidArgumentError(
          absl::StrFormat("%s: robot %d (%s) at [%s] collides with the environment or itself",
                          which, i, team.model(i).name(), absl::StrJoin(q[i], ", ")));
    }
  }
  if (team.size() < 2) return absl::OkStatus();  // no pair to collide
  PathSet states;
  states.reserve(team.size());
  for (std::size_t i = 0; i < team.size(); ++i) {
    RobotPath p(team.dimensions()[i]);
    p.Append(q[i].data());
    states.push_back(std::move(p));
  }
  absl::StatusOr<std::optional<Conflict>> conflict = backend.FindFirstConflict(states);
  if (!conflict.ok()) return conflict.status();
  if (conflict->has_value()) {
    return absl::InvalidArgumentError(absl::StrFormat("%s: robots %d and %d collide", which,
                                                      (*conflict)->robot_i, (*conflict)->robot_j));
  }
  return absl::OkStatus();
}

// True if the start and the goal are both free: one MotionValidation of
// the two-timestep paths (start, goal), which checks every robot against
// the environment and itself and every pair, at both, in one batch per
// robot. One configuration at a time, the check took a twentieth of a
// plan of a few hundred microseconds; as a check per robot and a
// FindFirstConflict for the pairs, it took a third longer than this one
// (4 Pandas: 5.9 against 4.3 us), 7% of a plan solved by its direct edge.
// Metered like the search's calls (Plan counts it in the result's
// statistics). False means "some check failed": CheckConfigurationFree then
// says which; a backend error is metered's sticky error.
bool EndpointsFree(const PlanningProblem& problem, MeteredBackend& metered) {
  const Team& team = metered.team();
  PathSet endpoints;
  endpoints.reserve(team.size());
  for (std::size_t i = 0; i < team.size(); ++i) {
    RobotPath p(team.dimensions()[i]);
    p.Reserve(2);
    p.Append(problem.start[i].data());
    p.Append(problem.goal[i].data());
    endpoints.push_back(std::move(p));
  }
  return metered.MotionValidation(endpoints);
}

// Plan's contract with its caller, checked on what DoPlan returned (after
// padding, so the lengths agree): cheap, shape and endpoints only;
// CheckSolution checks the rest.
absl::Status CheckReturnedPaths(const std::string& planner, const PlanningProblem& problem,
                                const PathSet& paths) {
  const Team& team = *problem.team;
  if (absl::Status s = ValidatePathSet(paths, team.dimensions()); !s.ok()) {
    return absl::InternalError(
        absl::StrCat(planner, " returned a malformed solution: ", s.message()));
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const RobotPath& p = paths[i];
    const std::size_t dim = p.dimension();
    if (!std::equal(p.StateAt(0), p.StateAt(0) + dim, problem.start[i].begin()) ||
        !std::equal(p.StateAt(p.size() - 1), p.StateAt(p.size() - 1) + dim,
                    problem.goal[i].begin())) {
      return absl::InternalError(absl::StrFormat(
          "%s returned a path for robot %d that does not run from its start to its goal", planner,
          i));
    }
  }
  return absl::OkStatus();
}

// ValidateProblem with the endpoint check metered into `metered`'s statistics.
absl::Status ValidateProblemMetered(const PlanningProblem& problem, MeteredBackend& metered) {
  ValidationBackend& backend = metered.backend();
  if (problem.team == nullptr) return absl::InvalidArgumentError("the problem has no team");
  if (&backend.team() != problem.team.get()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the '%s' backend was made for a different team than the problem's", backend.name()));
  }
  const Team& team = *problem.team;
  if (absl::Status s = team.CheckComposite(problem.start); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("start: ", s.message()));
  }
  if (absl::Status s = team.CheckComposite(problem.goal); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("goal: ", s.message()));
  }
  const bool free = EndpointsFree(problem, metered);
  if (!metered.ok()) return metered.error();
  if (free) return absl::OkStatus();
  if (absl::Status s = CheckConfigurationFree("start", problem.start, backend); !s.ok()) return s;
  if (absl::Status s = CheckConfigurationFree("goal", problem.goal, backend); !s.ok()) return s;
  return absl::InternalError(absl::StrFormat(
      "the '%s' backend found the start or the goal in collision checked together, but neither "
      "checked alone",
      backend.name()));
}

}  // namespace

absl::Status ValidateProblem(const PlanningProblem& problem, ValidationBackend& backend) {
  PrimitiveStats unused;
  MeteredBackend metered(backend, &unused);
  return ValidateProblemMetered(problem, metered);
}

PlanResult Planner::Plan(const PlanningProblem& problem, const PlannerOptions& options,
                         ValidationBackend& backend) {
  const Deadline deadline(options.time_limit_seconds);
  PlanResult result;
  result.status = ValidateOptions(options);
  if (result.status.ok()) result.status = CheckParams();
  if (result.status.ok() && problem.team != nullptr) result.status = DoCheckSupported(problem);
  // Metered from the endpoint check on: every backend call Plan makes.
  MeteredBackend metered(backend, &result.stats.primitives);
  if (result.status.ok()) result.status = ValidateProblemMetered(problem, metered);
  if (result.status.ok()) {
    Rng rng(options.seed);
    SearchContext ctx(options, deadline, metered, rng, result.stats);
    result.status = DoPlan(problem, ctx, &result.paths);
    // A failed backend call invalidates whatever the search concluded.
    if (absl::Status s = ctx.BackendStatus(); !s.ok()) result.status = s;
    if (result.status.ok()) {
      PadToCommonLength(&result.paths);
      result.status = CheckReturnedPaths(name(), problem, result.paths);
    }
    if (!result.status.ok()) result.paths.clear();
  }
  result.stats.wall_seconds = deadline.Elapsed();
  return result;
}

void PadToCommonLength(PathSet* paths) {
  const std::size_t n = MaxTimesteps(*paths);
  for (RobotPath& p : *paths) {
    if (p.empty()) continue;
    // Copy the last state first: appending may reallocate the storage it points into.
    std::vector<float> last(p.StateAt(p.size() - 1), p.StateAt(p.size() - 1) + p.dimension());
    p.AppendCopies(last.data(), n - p.size());
  }
}

}  // namespace vamrmp
