#include "planners/search_context.h"

#include <time.h>

#include <algorithm>
#include <chrono>

#include "absl/strings/str_format.h"

namespace vamrmp {
namespace {

using SteadyClock = std::chrono::steady_clock;

double Since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace

template <class Call>
bool MeteredBackend::Timed(double* seconds, uint64_t* calls, Call call) {
  if (!error_.ok()) return false;
  const SteadyClock::time_point t0 = SteadyClock::now();
  absl::StatusOr<bool> r = call();
  *seconds += Since(t0);
  ++*calls;
  if (!r.ok()) error_ = r.status();
  return r.ok() && *r;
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
  return Timed(&stats_->mv_seconds, &stats_->mv_calls,
               [&] { return backend_.MotionValidation(paths, options, &stats_->effort); });
}

bool MeteredBackend::MotionValidation(absl::Span<const float> q_a, absl::Span<const float> q_b,
                                      const MvOptions& options) {
  return Timed(&stats_->mv_seconds, &stats_->mv_calls,
               [&] { return backend_.MotionValidation(q_a, q_b, options, &stats_->effort); });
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
  return Timed(&stats_->state_seconds, &stats_->state_calls,
               [&] { return backend_.StateValid(robot, q); });
}

bool MeteredBackend::RobotMotionValid(int robot, const RobotPath& path) {
  return Timed(&stats_->robot_motion_seconds, &stats_->robot_motion_calls,
               [&] { return backend_.RobotMotionValid(robot, path, &stats_->effort); });
}

bool MeteredBackend::RobotMotionValid(int robot, absl::Span<const float> q_a,
                                      absl::Span<const float> q_b) {
  return Timed(&stats_->robot_motion_seconds, &stats_->robot_motion_calls,
               [&] { return backend_.RobotMotionValid(robot, q_a, q_b, &stats_->effort); });
}

bool MeteredBackend::PrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                                            absl::Span<const int> others,
                                            absl::Span<const RobotPath* const> others_paths) {
  return Timed(&stats_->prioritized_seconds, &stats_->prioritized_calls, [&] {
    return backend_.PrioritizedMotionValid(robot, segment, t0, others, others_paths, true,
                                           &stats_->effort);
  });
}

Deadline::Deadline(SteadyClock::time_point start, double seconds)
    : start_(start),
      end_(SteadyClock::now() +
           std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(
               // NaN and infinity become a year (ValidateOptions rejects NaN).
               seconds < kMaxSeconds ? std::max(seconds, 0.0) : kMaxSeconds))) {}

// CLOCK_MONOTONIC_COARSE is CLOCK_MONOTONIC, which libstdc++'s steady_clock
// reads on Linux, as of the last tick: at most about one tick behind it
// (clock_getres; 4 ms with a 250 Hz tick), in 6 ns rather than 30 on the
// virtual machines we measure on. While it is more than kCoarseMargin ticks
// (and at least 10 ms) before the end, steady_clock is too (lags of 1.45
// ticks were seen on a virtual machine; a lag past the margin could delay
// the answer by the excess, no more). Elsewhere, or if the coarse clock
// fails, steady_clock alone answers.
#if defined(__linux__) && defined(CLOCK_MONOTONIC_COARSE)
namespace {
constexpr int kCoarseMargin = 3;
SteadyClock::duration CoarseClockMargin() {
  timespec res;
  if (clock_getres(CLOCK_MONOTONIC_COARSE, &res) != 0) return SteadyClock::duration::max();
  const auto tick = std::chrono::seconds(res.tv_sec) + std::chrono::nanoseconds(res.tv_nsec);
  return std::chrono::duration_cast<SteadyClock::duration>(
      std::max<std::chrono::nanoseconds>(kCoarseMargin * tick, std::chrono::milliseconds(10)));
}
}  // namespace

bool Deadline::Expired() const {
  static const SteadyClock::duration margin = CoarseClockMargin();
  timespec now;
  if (margin != SteadyClock::duration::max() &&
      clock_gettime(CLOCK_MONOTONIC_COARSE, &now) == 0) {
    const SteadyClock::time_point coarse(std::chrono::duration_cast<SteadyClock::duration>(
        std::chrono::seconds(now.tv_sec) + std::chrono::nanoseconds(now.tv_nsec)));
    if (coarse < end_ - margin) return false;
  }
  return SteadyClock::now() >= end_;
}
#else
bool Deadline::Expired() const { return SteadyClock::now() >= end_; }
#endif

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
