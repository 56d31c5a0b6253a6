// What one planning search carries around: the options, the wall-clock
// deadline, the seeded generator, the metered backend and the statistics,
// with one CheckLimits for the deadline, the iteration cap and the node cap.
// Planner::Plan builds it once per call; a planner's DoPlan, and any search
// it calls (PlanRobotRrtConnect, PlanCompositeRrtConnect, ...), take it by
// reference, so nested searches share the generator, the budget and the
// counters of the outer one.
//
//   absl::Status s = ctx.CheckLimits(tree_nodes);   // in the search loop
//   if (!s.ok()) return s;                          // deadline, caps, backend error
//   ++ctx.stats().iterations;  ctx.rng().Uniform01();  ctx.backend().MotionValidation(edge);
//
// A planner that gives a sub-search part of its budget (ARC's subproblems)
// makes a child: `SearchContext sub = ctx.WithTimeLimit(0.5);` shares
// everything but ends at the earlier of the two deadlines.
#ifndef VAMRMP_PLANNERS_SEARCH_CONTEXT_H_
#define VAMRMP_PLANNERS_SEARCH_CONTEXT_H_

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"
#include "planners/random.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

struct PlannerOptions {
  // Seeds the planner's own generator; the same seed (and backend answers)
  // gives the same search and the same paths.
  uint64_t seed = 1;
  // Wall-clock budget for the whole Plan() call, start/goal checks included.
  double time_limit_seconds = 10.0;
  // 0 = unlimited. With a large time limit, an iteration cap makes a run
  // independent of the machine's speed (tests of determinism use it).
  uint64_t max_iterations = 0;
  // Caps the memory of the search trees; reaching it is kResourceExhausted.
  std::size_t max_nodes = 2'000'000;
};

// A positive time limit (infinity allowed) and a node cap of at least 2.
absl::Status ValidateOptions(const PlannerOptions& options);

// Wall time and call counts of each primitive, measured around every
// backend call the planner makes (Planner::Plan's check of the start and
// the goal, one MotionValidation, included).
struct PrimitiveStats {
  uint64_t mv_calls = 0, ffc_calls = 0, prioritized_calls = 0, robot_motion_calls = 0,
           state_calls = 0;
  double mv_seconds = 0, ffc_seconds = 0, prioritized_seconds = 0, robot_motion_seconds = 0,
         state_seconds = 0;
  Effort effort;  // summed over the calls that report it

  // The paper's "MV+FFC" share counts the multi-robot primitives: Alg. 1,
  // Alg. 2 and the prioritized variant of Alg. 1.
  double mv_ffc_seconds() const { return mv_seconds + ffc_seconds + prioritized_seconds; }
  // Everything spent inside the backend, single-robot checks included.
  double total_seconds() const { return mv_ffc_seconds() + robot_motion_seconds + state_seconds; }
  uint64_t total_calls() const {
    return mv_calls + ffc_calls + prioritized_calls + robot_motion_calls + state_calls;
  }
  void Add(const PrimitiveStats& o);
};

struct PlannerStats {
  uint64_t iterations = 0;  // samples drawn (summed over robots / subproblems)
  uint64_t nodes = 0;       // tree nodes created, roots included
  double wall_seconds = 0;  // the whole Plan() call
  PrimitiveStats primitives;
  // Figures particular to one planner, by name (e.g. ARC's "subproblems"),
  // for reports; the planner's header lists its names.
  std::map<std::string, double> counters;
  // Wall time of a planner's named phases, in the order they ran (e.g.
  // MR-dRRT's "roadmap" and "search"); empty for single-phase planners.
  std::vector<std::pair<std::string, double>> phase_seconds;
};

// Wraps the backend: times and counts every call into PrimitiveStats and
// turns a backend error (which the planner's checked inputs never cause)
// into a sticky error the search loop reports as kInternal.
class MeteredBackend {
 public:
  MeteredBackend(ValidationBackend& backend, PrimitiveStats* stats)
      : backend_(backend), stats_(stats) {}

  bool MotionValidation(const PathSet& paths, const MvOptions& options = {});
  // The composite straight motion q_a -> q_b from its endpoints (composite
  // configurations, robots concatenated in team order): no paths built.
  bool MotionValidation(absl::Span<const float> q_a, absl::Span<const float> q_b,
                        const MvOptions& options = {});
  // nullopt also on error (check ok()).
  std::optional<Conflict> FindFirstConflict(const PathSet& paths);
  bool StateValid(int robot, absl::Span<const float> q);
  bool RobotMotionValid(int robot, const RobotPath& path);
  // One robot's straight motion q_a -> q_b from its endpoints.
  bool RobotMotionValid(int robot, absl::Span<const float> q_a, absl::Span<const float> q_b);
  bool PrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                              absl::Span<const int> others,
                              absl::Span<const RobotPath* const> others_paths);

  // The first backend error, if any; once set, every call answers false.
  const absl::Status& error() const { return error_; }
  bool ok() const { return error_.ok(); }
  ValidationBackend& backend() { return backend_; }
  const Team& team() const { return backend_.team(); }

 private:
  // Runs one backend call answering a bool, adding its wall time to
  // *seconds and one to *calls; a failed call becomes the sticky error.
  template <class Call>
  bool Timed(double* seconds, uint64_t* calls, Call call);

  ValidationBackend& backend_;
  PrimitiveStats* stats_;
  absl::Status error_;
};

// A wall-clock deadline checked in search loops.
class Deadline {
 public:
  // Limits above a year (or infinite) are treated as a year, so the
  // conversion to clock ticks cannot overflow.
  explicit Deadline(double seconds) : Deadline(std::chrono::steady_clock::now(), seconds) {}
  // Searches call this once per iteration or more, and an iteration can
  // take a microsecond (an edge that fails in its first batch), where
  // steady_clock costs 30 ns on a virtual machine's clock. So a cheaper,
  // coarser clock (the same clock as of the kernel's last tick, where the
  // system has one) answers while the end is well ahead of it; steady_clock
  // answers the rest, so the answer is steady_clock's (unless the coarse
  // clock lags by more than its margin: search_context.cc).
  bool Expired() const;
  // Seconds since this deadline (or the one it was derived from) was made.
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // Seconds left (0 once expired).
  double Remaining() const;
  // `seconds` from now, but no later than this deadline; Elapsed() still
  // counts from this one's start.
  Deadline Within(double seconds) const;

 private:
  static constexpr double kMaxSeconds = 365.0 * 24 * 3600;
  Deadline(std::chrono::steady_clock::time_point start, double seconds);
  std::chrono::steady_clock::time_point start_, end_;
};

// The state of one search. Cheap to copy (references plus a deadline);
// copies share the generator, backend and statistics.
class SearchContext {
 public:
  // Everything is borrowed and must outlive the context (Planner::Plan owns
  // them for the duration of the call).
  SearchContext(const PlannerOptions& options, const Deadline& deadline, MeteredBackend& backend,
                Rng& rng, PlannerStats& stats)
      : options_(&options),
        deadline_(deadline),
        backend_(&backend),
        rng_(&rng),
        stats_(&stats),
        iteration_limit_(options.max_iterations == 0 ? kUnlimited : options.max_iterations) {}

  const PlannerOptions& options() const { return *options_; }
  const Deadline& deadline() const { return deadline_; }
  MeteredBackend& backend() const { return *backend_; }
  const Team& team() const { return backend_->team(); }
  Rng& rng() const { return *rng_; }
  PlannerStats& stats() const { return *stats_; }

  // OK while the search may go on; otherwise, in this order:
  //   kInternal           a backend call failed (its message);
  //   kDeadlineExceeded   the deadline passed ("time limit reached after N iterations");
  //   kResourceExhausted  stats().iterations reached options().max_iterations,
  //                       or `nodes` (the caller's live tree nodes) reached
  //                       options().max_nodes.
  absl::Status CheckLimits(std::size_t nodes) const;
  // Only the backend part of CheckLimits: kInternal after a failed call.
  absl::Status BackendStatus() const;

  // Children for sub-searches (ARC's subproblems). Each shares everything
  // with this context but what it names:
  //   a deadline `seconds` from now or this one's, whichever comes first;
  SearchContext WithTimeLimit(double seconds) const {
    SearchContext c = *this;
    c.deadline_ = deadline_.Within(seconds);
    return c;
  }
  //   at most `iterations` more iterations (counted in the shared
  //   stats().iterations), within this context's own cap;
  SearchContext WithIterationBudget(uint64_t iterations) const;
  //   another backend (e.g. one made for a sub-team of the robots),
  //   metered into the same stats().primitives by the caller:
  //   `MeteredBackend m(*sub, &ctx.stats().primitives);`.
  SearchContext WithBackend(MeteredBackend& backend) const {
    SearchContext c = *this;
    c.backend_ = &backend;
    return c;
  }

 private:
  const PlannerOptions* options_;
  Deadline deadline_;
  MeteredBackend* backend_;
  Rng* rng_;
  PlannerStats* stats_;
  // stats_->iterations at which the search stops.
  static constexpr uint64_t kUnlimited = ~uint64_t{0};
  uint64_t iteration_limit_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_SEARCH_CONTEXT_H_
