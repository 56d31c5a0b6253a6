#include "planners/planner.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace vamrmp {
namespace {

using SteadyClock = std::chrono::steady_clock;

double Since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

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

}  // namespace

void PrimitiveStats::Add(const PrimitiveStats& o) {
  mv_calls += o.mv_calls;
  ffc_calls += o.ffc_calls;
  prioritized_calls += o.prioritized_calls;
  robot_motion_calls += o.robot_motion_calls;
  state_calls += o.state_calls;
  mv_seconds += o.mv_seconds;
  ffc_seconds += o.ffc_seconds;
  prioritized_seconds += o.prioritized_seconds;
  robot_motion_seconds += o.robot_motion_seconds;
  state_seconds += o.state_seconds;
  effort.Add(o.effort);
}

absl::Status ValidateOptions(const PlannerOptions& options) {
  if (!(options.time_limit_seconds > 0)) {  // also rejects NaN
    return absl::InvalidArgumentError(
        absl::StrFormat("time limit must be positive, got %f s", options.time_limit_seconds));
  }
  if (options.max_nodes < 2) {
    return absl::InvalidArgumentError(
        absl::StrFormat("node cap must be at least 2 (the two roots), got %d", options.max_nodes));
  }
  return absl::OkStatus();
}

absl::Status ValidateProblem(const PlanningProblem& problem, ValidationBackend& backend) {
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
  if (absl::Status s = CheckConfigurationFree("start", problem.start, backend); !s.ok()) return s;
  return CheckConfigurationFree("goal", problem.goal, backend);
}

bool MeteredBackend::MotionValidation(const PathSet& paths, const MvOptions& options) {
  if (!error_.ok()) return false;
  const SteadyClock::time_point t0 = SteadyClock::now();
  absl::StatusOr<bool> r = backend_.MotionValidation(paths, options, &stats_->effort);
  stats_->mv_seconds += Since(t0);
  ++stats_->mv_calls;
  if (!r.ok()) error_ = r.status();
  return r.ok() && *r;
}

std::optional<Conflict> MeteredBackend::FindFirstConflict(const PathSet& paths) {
  if (!error_.ok()) return std::nullopt;
  const SteadyClock::time_point t0 = SteadyClock::now();
  absl::StatusOr<std::optional<Conflict>> r = backend_.FindFirstConflict(paths, &stats_->effort);
  stats_->ffc_seconds += Since(t0);
  ++stats_->ffc_calls;
  if (!r.ok()) {
    error_ = r.status();
    return std::nullopt;
  }
  return *r;
}

bool MeteredBackend::StateValid(int robot, absl::Span<const float> q) {
  if (!error_.ok()) return false;
  const SteadyClock::time_point t0 = SteadyClock::now();
  absl::StatusOr<bool> r = backend_.StateValid(robot, q);
  stats_->state_seconds += Since(t0);
  ++stats_->state_calls;
  if (!r.ok()) error_ = r.status();
  return r.ok() && *r;
}

bool MeteredBackend::RobotMotionValid(int robot, const RobotPath& path) {
  if (!error_.ok()) return false;
  const SteadyClock::time_point t0 = SteadyClock::now();
  absl::StatusOr<bool> r = backend_.RobotMotionValid(robot, path, &stats_->effort);
  stats_->robot_motion_seconds += Since(t0);
  ++stats_->robot_motion_calls;
  if (!r.ok()) error_ = r.status();
  return r.ok() && *r;
}

bool MeteredBackend::PrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                                            absl::Span<const int> others,
                                            absl::Span<const RobotPath* const> others_paths) {
  if (!error_.ok()) return false;
  const SteadyClock::time_point start = SteadyClock::now();
  absl::StatusOr<bool> r = backend_.PrioritizedMotionValid(robot, segment, t0, others, others_paths,
                                                           true, &stats_->effort);
  stats_->prioritized_seconds += Since(start);
  ++stats_->prioritized_calls;
  if (!r.ok()) error_ = r.status();
  return r.ok() && *r;
}

void PadToCommonLength(PathSet* paths) {
  const std::size_t n = MaxTimesteps(*paths);
  for (RobotPath& p : *paths) {
    if (p.empty()) continue;
    // Copy the last state first: Append may reallocate the storage it points into.
    std::vector<float> last(p.StateAt(p.size() - 1), p.StateAt(p.size() - 1) + p.dimension());
    while (p.size() < n) p.Append(last.data());
  }
}

}  // namespace vamrmp
