#include "planners/search_context.h"

#include <algorithm>

#include "absl/strings/str_format.h"

namespace vamrmp {
namespace {

using SteadyClock = std::chrono::steady_clock;

double Since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace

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

Deadline::Deadline(SteadyClock::time_point start, double seconds)
    : start_(start),
      end_(SteadyClock::now() +
           std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(
               // NaN and infinity become a year (ValidateOptions rejects NaN).
               seconds < kMaxSeconds ? std::max(seconds, 0.0) : kMaxSeconds))) {}

double Deadline::Remaining() const {
  const double left = std::chrono::duration<double>(end_ - SteadyClock::now()).count();
  return left > 0 ? left : 0;
}

Deadline Deadline::Within(double seconds) const {
  Deadline d(start_, seconds);
  d.end_ = std::min(d.end_, end_);
  return d;
}

absl::Status SearchContext::BackendStatus() const {
  if (backend_->ok()) return absl::OkStatus();
  return absl::InternalError(
      absl::StrFormat("a validation call failed: %s", backend_->error().message()));
}

SearchContext SearchContext::WithIterationBudget(uint64_t iterations) const {
  SearchContext c = *this;
  // Saturating: a huge budget means "up to this context's cap".
  const uint64_t limit = iterations > kUnlimited - stats_->iterations
                             ? kUnlimited
                             : stats_->iterations + iterations;
  c.iteration_limit_ = std::min(limit, iteration_limit_);
  return c;
}

absl::Status SearchContext::CheckLimits(std::size_t nodes) const {
  if (absl::Status s = BackendStatus(); !s.ok()) return s;
  if (deadline_.Expired()) {
    return absl::DeadlineExceededError(
        absl::StrFormat("time limit reached after %d iterations", stats_->iterations));
  }
  if (stats_->iterations >= iteration_limit_) {
    if (iteration_limit_ == options_->max_iterations) {
      return absl::ResourceExhaustedError(
          absl::StrFormat("iteration cap %d reached", options_->max_iterations));
    }
    return absl::ResourceExhaustedError(
        absl::StrFormat("iteration budget reached at iteration %d", iteration_limit_));
  }
  if (nodes >= options_->max_nodes) {
    return absl::ResourceExhaustedError(
        absl::StrFormat("node cap %d reached", options_->max_nodes));
  }
  return absl::OkStatus();
}

}  // namespace vamrmp
