// One Panda, where the field's single-robot SIMD planners are measured: a
// fixed set of random valid queries in the Panda Cage (one Panda at the
// cage's +x floor mount, the cage's cylinders), planned with our RRT-Connect
// on a backend, and random straight motions between valid states validated
// one by one. Everything is drawn from one seed, so the same flags give the
// same queries on every machine.
//
//   absl::StatusOr<SingleRobotQueries> q = CageQueries(/*count=*/50, /*seed=*/1);
//   absl::StatusOr<std::vector<QueryTiming>> t = TimeRrtConnect(q->problems, {}, "vamrmp", 5);
//   absl::StatusOr<MotionTiming> m = TimeMotions(q->team, q->motions, "vamrmp", 5);
#ifndef VAMRMP_EXPERIMENTS_SINGLE_ROBOT_BENCHMARK_LIB_H_
#define VAMRMP_EXPERIMENTS_SINGLE_ROBOT_BENCHMARK_LIB_H_

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "planners/planner.h"
#include "planners/rrt_connect.h"
#include "primitives/team.h"

namespace vamrmp {

// How query endpoints are drawn; both are uniform joint configurations
// rejection-sampled until free of the cage and of the arm itself.
enum class CageEndpoints {
  kTcpInCage,  // and with the tool centre point inside the cage (the scenario's rule)
  kAnyValid,   // nothing more (the arm may stay outside the cage)
};

// "tcp_in_cage" or "any_valid"; kInvalidArgument naming anything else.
absl::StatusOr<CageEndpoints> ParseCageEndpoints(const std::string& name);

struct SingleRobotQueries {
  std::shared_ptr<const Team> team;  // one Panda and the cage
  // Query k: a start and a goal, each drawn from its own seed.
  std::vector<PlanningProblem> problems;
  // Straight motions a -> b between valid states drawn the same way
  // (`motions_per_query` per query, from their own seeds).
  std::vector<std::pair<std::vector<float>, std::vector<float>>> motions;
};

// kInvalidArgument for a count < 1 or a negative motions_per_query.
absl::StatusOr<SingleRobotQueries> CageQueries(
    int count, uint64_t seed, int motions_per_query = 20,
    CageEndpoints endpoints = CageEndpoints::kAnyValid);

struct QueryTiming {
  bool solved = false;
  std::string status;       // "OK" or the reason
  double seconds = 0;       // median over the runs of the whole Plan() call
  // The same in this thread's CPU time, which a loaded machine's waits for
  // a core do not inflate (what to compare between runs on a shared machine).
  double cpu_seconds = 0;
  double primitive_share = 0;    // median over the runs of the share of time in the backend
  uint64_t validity_checks = 0;  // backend calls of one run
  uint64_t states_checked = 0;   // states the backend checked in one run (its effort)
  std::size_t path_timesteps = 0;
  PathSet paths;  // the solution (the same on every run: seeded)
};

// Plans every problem `repeats` times with our RRT-Connect (seed = options'
// seed, the same on every run) on a fresh backend of `backend_name` per
// problem; each problem's time is the median of its runs. kInvalidArgument
// for an unknown backend or repeats < 1; kInternal if two runs of one
// problem disagree (a seeded search must repeat itself).
absl::StatusOr<std::vector<QueryTiming>> TimeRrtConnect(
    const std::vector<PlanningProblem>& problems, const RrtConnectParams& params,
    const PlannerOptions& options, const std::string& backend_name, int repeats);

// The grids TimeMotions takes: 0 (the paper's) or (0, kMaxStatesPerUnit];
// kInvalidArgument naming the value otherwise (negative, NaN, infinite or
// so fine that a motion's states would not fit an int).
inline constexpr double kMaxStatesPerUnit = 1e4;
absl::Status CheckStatesPerUnit(double states_per_unit);

struct MotionTiming {
  int valid = 0;              // motions the backend found valid
  double mean_states = 0;     // states per motion on the grid validated
  double mean_seconds = 0;    // per motion: median over `repeats` passes of the set
  double mean_cpu_seconds = 0;  // the same in thread CPU time
};


// Validates every motion (robot 0), the whole set `repeats` times; the time
// of a motion is the median pass over the number of motions. With
// states_per_unit = 0, on the paper's 1/128 grid from the endpoints
// (RobotMotionValid(0, q_a, q_b)). With states_per_unit = r > 0, each motion
// is discretised beforehand (untimed) into T = max(1, ceil(r |q_b - q_a|))
// equal steps (RobotPath::AssignMotion: the paper's grid's operations, q_b
// exactly at the end) and validated as a path: the work of a planner that validates
// at that resolution (VAMP validates at 32 states per unit), for a
// like-for-like comparison. Errors as for TimeRrtConnect, and
// CheckStatesPerUnit's.
absl::StatusOr<MotionTiming> TimeMotions(
    const std::shared_ptr<const Team>& team,
    const std::vector<std::pair<std::vector<float>, std::vector<float>>>& motions,
    const std::string& backend_name, int repeats, double states_per_unit = 0);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_SINGLE_ROBOT_BENCHMARK_LIB_H_
