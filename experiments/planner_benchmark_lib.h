// The planner benchmark (paper Sec. IV-C; docs/architecture.md): every
// planner x scenario x backend on the same seeded tasks, with the paper's
// summary (solved k/N, solved under 1 s, median successful runtime, median
// MV+FFC share, paired geometric-mean speedups over FCL and SS) and every
// trial in CSV or JSON. Planners come from the registry by name, so new
// planners need no change here. The trial list is fixed by the options (a
// sweep, named by SweepId); a shard runs every shard_count-th trial of it,
// and hooks let a caller record each trial as it finishes (trial_log.h).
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
#include <optional>
#include <set>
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
  // Registry names; by default the paper's five team planners.
  std::vector<std::string> planners = DefaultBenchmarkPlanners();
  std::vector<ScenarioSpec> scenarios;
  std::vector<std::string> backends = {"vamrmp", "ss"};
  BackendFactory make_backend = MakeValidationBackend;
  // Per scenario name ("cage", "cross", "hetero"): time limit in seconds.
  std::map<std::string, double> time_limit = {{"cage", 150}, {"cross", 10}, {"hetero", 150}};
  // Trials: cage runs tasks x seeds; cross has one fixed task; hetero one
  // task per seed (as in the paper: 5 x 10, 30, 10).
  int cage_tasks = 5, cage_seeds = 10, cross_seeds = 30, hetero_seeds = 10;
  // Per scenario label (e.g. "cage-16"): its trial count instead of its
  // family's, so a cheap scenario can get more trials than a slow one.
  // Cage: tasks x seeds; cross and hetero: seeds (tasks stays 1). Every
  // label must be one of `scenarios`.
  struct Trials {
    int tasks = 1, seeds = 1;
  };
  std::map<std::string, Trials> trials_for_label;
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
  // Run only trials k of the sweep's list with k % shard_count ==
  // shard_index (round robin, so every shard gets a share of every
  // scenario). Not part of the sweep's identity.
  int shard_index = 0, shard_count = 1;
  // The backend CheckSolution runs on (made with make_backend once per
  // scenario).
  std::string checker_backend = "ss";
  // "fcl": re-check every solution on the robots' meshes with FCL at the
  // same timesteps (primitives/baselines/mesh_certifier.h; outside the
  // timing) and count the mesh-valid ones (PlannerTrial::certified, the
  // table's "certified" column); "": do not. Part of the sweep only when set.
  std::string certify;
};

// "cage-16=1x2,cross-32=5" (cage: tasks x seeds; others: seeds) into
// PlannerBenchmarkOptions::trials_for_label; kInvalidArgument naming a
// malformed entry (scenario labels are checked by ListTrials).
absl::StatusOr<std::map<std::string, PlannerBenchmarkOptions::Trials>> ParseTrialsForLabel(
    const std::string& text);
// Its inverse, in label order ("" for none).
std::string FormatTrialsForLabel(
    const std::map<std::string, PlannerBenchmarkOptions::Trials>& trials);

// The text that fixes a sweep's trial list and what each trial does (every
// option but the shard, and each planner's effective parameters per
// scenario family), and its 64-bit FNV-1a hash in hex: shard files of one
// sweep carry the same id.
std::string SweepDescription(const PlannerBenchmarkOptions& options);
std::string SweepId(const PlannerBenchmarkOptions& options);

// One entry of a sweep's trial list.
struct TrialSpec {
  std::string planner, scenario, backend;  // scenario: the label, e.g. "cage-4"
  int task = 0;
  uint64_t seed = 0;  // the planner seed (seed_base + seed index)
  // "planner/scenario/backend/task/seed": unique within a sweep.
  std::string Key() const;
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
  // Summed over robots: the Euclidean length of each robot's path in its own
  // C-space (0 if unsolved).
  double path_length = 0;
  bool checked = false;     // the solution passed CheckSolution
  // With PlannerBenchmarkOptions::certify, for a solved trial: whether the
  // solution is also collision-free as meshes. Unset otherwise.
  std::optional<bool> certified;
  std::string Key() const;  // as TrialSpec::Key
};

struct PlannerBenchmarkResult {
  std::string sweep_id, sweep;      // SweepId and SweepDescription of the options
  std::size_t trials_in_sweep = 0;  // every shard's trials together
  std::vector<PlannerTrial> trials;
  std::vector<std::string> notes;  // e.g. backends skipped, and why
  double wall_seconds = 0;
  // Per scenario label: the time limit of its trials (for OMPL's logs).
  std::map<std::string, double> time_limits;
};

// The whole trial list of a sweep, in run order (scenario, task, seed,
// planner, backend), and the notes on what it leaves out (a backend capped by
// max_robots_for_backend). Fails like RunPlannerBenchmark on bad options.
struct TrialList {
  std::vector<TrialSpec> trials;
  std::vector<std::string> notes;
};
absl::StatusOr<TrialList> ListTrials(const PlannerBenchmarkOptions& options);

// Optional hooks of a run: trials to skip (by Key, e.g. those a resumed
// file already holds) and a callback after each trial (a failing status
// stops the run and is returned).
struct PlannerBenchmarkHooks {
  const std::set<std::string>* skip = nullptr;
  std::function<absl::Status(const PlannerTrial&)> on_trial;
  // After on_trial: the trial's problem and the planner's paths (empty if
  // it found none; a solution that failed the check is passed too), e.g.
  // for the viewer's pages (experiments/trial_pages.h).
  std::function<absl::Status(const PlannerTrial&, const PlanningProblem&, const PathSet&)> on_paths;
};

// A problem given as a file (problems/problem_file.h) instead of a
// scenario: every planner x backend of `options` on it, `seeds` planner
// seeds (options.seed_base on), each run with `family`'s default parameters
// and the options' overrides; checked as RunPlannerBenchmark does.
struct ProblemBenchmarkOptions {
  std::string label;            // the scenario column, e.g. the file name
  std::string family = "cage";  // whose tuned parameters to use
  int seeds = 5;
  double time_limit_seconds = 10;
};
absl::StatusOr<PlannerBenchmarkResult> RunProblemBenchmark(const PlanningProblem& problem,
                                                           const ProblemBenchmarkOptions& p,
                                                           const PlannerBenchmarkOptions& options,
                                                           std::ostream* progress);

// Runs this shard's trials; progress (one line per trial) to `progress`.
// Fails on unknown planners, backends or scenarios, a bad shard, or a task
// that cannot be sampled; a solution that fails the check is reported as
// unsolved with a "CHECK FAILED" status (and a note), never silently counted.
absl::StatusOr<PlannerBenchmarkResult> RunPlannerBenchmark(const PlannerBenchmarkOptions& options,
                                                           std::ostream* progress,
                                                           const PlannerBenchmarkHooks& hooks = {});

// One row per planner x scenario x backend: solved k/N, < 1 s, median
// runtime, median MV+FFC share, and speedups (total / primitive) over "fcl"
// and "ss" on trials solved by both; when any trial was certified, a
// "certified" column (mesh-valid k of N certified solutions).
MarkdownTable PlannerSummaryTable(const PlannerBenchmarkResult& result);

// Every trial, one row (CSV) or object (JSON) each; the JSON also holds the
// sweep id, notes and time limits (what experiments/plots.py reads).
absl::Status WritePlannerTrialsCsv(const PlannerBenchmarkResult& result, const std::string& path);
absl::Status WritePlannerTrialsJson(const PlannerBenchmarkResult& result, const std::string& path);

// The note a trial whose solution failed the check gets ("planner scenario
// backend task T seed S: CHECK FAILED: ...").
std::string CheckFailureNote(const PlannerTrial& trial);

// The note a solution that collides as meshes gets ("planner scenario
// backend task T seed S: collides as meshes: ...").
std::string CertifyFailureNote(const PlannerTrial& trial, const std::string& what);

// One trial as a flat JSON object (no trailing newline), the unit of the
// JSON file and of the trial logs.
std::string PlannerTrialJson(const PlannerTrial& trial);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_PLANNER_BENCHMARK_LIB_H_
