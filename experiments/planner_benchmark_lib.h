// The planner benchmark (paper Sec. IV-C, DESIGN.md section 8): every
// planner x scenario x backend on the same seeded tasks, with the paper's
// summary (solved k/N, solved under 1 s, median successful runtime, median
// MV+FFC share, paired geometric-mean speedups over FCL and SS) and every
// trial in CSV or JSON. Planners come from the registry by name, so new
// planners need no change here.
//
//   PlannerBenchmarkOptions o;  o.planners = {"composite_rrt_connect"};  o.scenarios = {{"cage",
//   4}}; absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, &std::cerr); std::cout
//   << PlannerSummaryTable(*r).ToString();
#ifndef VAMRMP_EXPERIMENTS_PLANNER_BENCHMARK_LIB_H_
#define VAMRMP_EXPERIMENTS_PLANNER_BENCHMARK_LIB_H_

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "experiments/markdown_table.h"
#include "experiments/scenarios.h"
#include "planners/planner_registry.h"
#include "primitives/backends.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

using BackendFactory = std::function<absl::StatusOr<std::unique_ptr<ValidationBackend>>(
    const std::string& name, std::shared_ptr<const Team> team)>;

struct PlannerBenchmarkOptions {
  std::vector<std::string> planners = {"composite_rrt_connect", "pp_st_rrt"};
  std::vector<ScenarioSpec> scenarios;
  std::vector<std::string> backends = {"vamrmp", "ss"};
  BackendFactory make_backend = MakeValidationBackend;
  // Per scenario name ("cage", "cross", "hetero"): time limit in seconds.
  std::map<std::string, double> time_limit = {{"cage", 150}, {"cross", 10}, {"hetero", 150}};
  // Trials: cage runs tasks x seeds; cross has one fixed task; hetero one
  // task per seed (as in the paper: 5 x 10, 30, 10).
  int cage_tasks = 5, cage_seeds = 10, cross_seeds = 30, hetero_seeds = 10;
  // Tasks are SampleTask(scenario, task_seed_base + task); planner seeds
  // are seed_base + seed.
  uint64_t task_seed_base = 1, seed_base = 1;
  // Backends that only run on scenarios of at most this many robots (the
  // slow reference would otherwise dominate a default run); -1 = all.
  std::map<std::string, int> max_robots_for_backend;
  // Parameters on top of the registry's DefaultPlannerParams (per scenario
  // family), for every scenario.
  std::map<std::string, PlannerParams> param_overrides;
  // Check every returned solution with CheckSolution (outside the timing)
  // on this backend (made with make_backend once per scenario).
  bool check_solutions = true;
  std::string checker_backend = "ss";
};

struct PlannerTrial {
  std::string planner, scenario, backend;
  int task = 0;
  uint64_t seed = 0;
  bool solved = false;
  std::string status;  // "OK" or the failure reason
  double wall_seconds = 0, mv_ffc_seconds = 0, primitive_seconds = 0;
  uint64_t iterations = 0, nodes = 0, primitive_calls = 0;
  std::size_t path_timesteps = 0;
  bool checked = false;  // the solution passed CheckSolution
};

struct PlannerBenchmarkResult {
  std::vector<PlannerTrial> trials;
  std::vector<std::string> notes;  // e.g. backends skipped, and why
  double wall_seconds = 0;
};

// Runs every configuration; progress (one line per trial) to `progress`.
// Fails on unknown planners, backends or scenarios, or a task that cannot be
// sampled; a solution that fails the check is reported as unsolved with a
// "CHECK FAILED" status (and a note), never silently counted.
absl::StatusOr<PlannerBenchmarkResult> RunPlannerBenchmark(const PlannerBenchmarkOptions& options,
                                                           std::ostream* progress);

// One row per planner x scenario x backend: solved k/N, < 1 s, median
// runtime, median MV+FFC share, and speedups (total / primitive) over "fcl"
// and "ss" on trials solved by both.
MarkdownTable PlannerSummaryTable(const PlannerBenchmarkResult& result);

absl::Status WritePlannerTrialsCsv(const PlannerBenchmarkResult& result, const std::string& path);
absl::Status WritePlannerTrialsJson(const PlannerBenchmarkResult& result, const std::string& path);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_PLANNER_BENCHMARK_LIB_H_
