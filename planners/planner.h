// What every multi-robot planner shares: the problem, the options (explicit
// seed, time limit), the result (timestep-synchronised paths or a failure
// reason, plus statistics) and the boundary checks of start and goal.
//
//   std::unique_ptr<Planner> planner = *MakePlanner("composite_rrt_connect");  //
//   planner_registry.h PlanResult r = planner->Plan({team, start, goal}, {.seed = 7,
//   .time_limit_seconds = 1.0}, *mv); if (r.solved()) UsePaths(r.paths);  else std::cerr <<
//   r.status;
//
// Planners know the primitives only through ValidationBackend, so the same
// seeded search runs with "vamrmp", "ss" or "fcl"; "vamrmp" and "ss" answer
// every query identically, so a seeded search makes the same decisions with
// either (tested) and only the time differs.
#ifndef VAMRMP_PLANNERS_PLANNER_H_
#define VAMRMP_PLANNERS_PLANNER_H_

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

// One configuration per robot, in team order.
using CompositeConfig = std::vector<std::vector<float>>;

struct PlanningProblem {
  std::shared_ptr<const Team> team;
  CompositeConfig start, goal;
};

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

// Wall time and call counts of each primitive, measured around every
// backend call the planner makes.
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
};

struct PlanResult {
  // OK: solved, `paths` hold the solution. Otherwise the reason:
  //   kInvalidArgument    bad start/goal (dimension, NaN, bounds, collision)
  //                       or a problem the planner does not handle;
  //   kDeadlineExceeded   the time limit passed;
  //   kResourceExhausted  the iteration or node cap was reached;
  //   kInternal           a backend call failed (a bug: inputs are checked).
  absl::Status status = absl::UnknownError("not run");
  // One path per robot on the 1/128 time grid, all of the same length
  // (shorter ones padded with their goal), from the start to the goal.
  PathSet paths;
  PlannerStats stats;

  bool solved() const { return status.ok(); }
};

class Planner {
 public:
  virtual ~Planner() = default;
  // The registry name, e.g. "composite_rrt_connect".
  virtual std::string name() const = 0;
  // Checks the problem (ValidateProblem) before any search. `backend` must
  // have been made for problem.team.
  virtual PlanResult Plan(const PlanningProblem& problem, const PlannerOptions& options,
                          ValidationBackend& backend) = 0;
};

// The boundary checks every planner runs first: a team, a backend for that
// team, start and goal of the right shape, finite and within bounds
// (Team::CheckComposite), each robot free of the environment and itself,
// and no two robots in contact. The message names the configuration
// ("start"/"goal"), the robot(s) and the reason.
absl::Status ValidateProblem(const PlanningProblem& problem, ValidationBackend& backend);

// A positive time limit (infinity allowed) and a positive node cap.
absl::Status ValidateOptions(const PlannerOptions& options);

// Wraps the backend: times and counts every call into PrimitiveStats and
// turns a backend error (which the planner's checked inputs never cause)
// into a sticky error the search loop reports as kInternal.
class MeteredBackend {
 public:
  MeteredBackend(ValidationBackend& backend, PrimitiveStats* stats)
      : backend_(backend), stats_(stats) {}

  bool MotionValidation(const PathSet& paths, const MvOptions& options = {});
  // nullopt also on error (check ok()).
  std::optional<Conflict> FindFirstConflict(const PathSet& paths);
  bool StateValid(int robot, absl::Span<const float> q);
  bool RobotMotionValid(int robot, const RobotPath& path);
  bool PrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                              absl::Span<const int> others,
                              absl::Span<const RobotPath* const> others_paths);

  // The first backend error, if any; once set, every call answers false.
  const absl::Status& error() const { return error_; }
  bool ok() const { return error_.ok(); }
  ValidationBackend& backend() { return backend_; }

 private:
  ValidationBackend& backend_;
  PrimitiveStats* stats_;
  absl::Status error_;
};

// A wall-clock deadline checked in search loops.
class Deadline {
 public:
  // Limits above a year (or infinite) are treated as a year, so the
  // conversion to clock ticks cannot overflow.
  explicit Deadline(double seconds)
      : start_(std::chrono::steady_clock::now()),
        end_(start_ +
             std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                 std::chrono::duration<double>(seconds < kMaxSeconds ? seconds : kMaxSeconds))) {}
  bool Expired() const { return std::chrono::steady_clock::now() >= end_; }
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  static constexpr double kMaxSeconds = 365.0 * 24 * 3600;
  std::chrono::steady_clock::time_point start_, end_;
};

// Pads every path with its last state to the longest one's size, as the
// result contract requires.
void PadToCommonLength(PathSet* paths);

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_PLANNER_H_
