// The planner benchmark (paper Sec. IV-C): planners x scenarios x backends on
// the same seeded tasks; a Markdown summary on stdout, progress on stderr,
// every trial in --output (.csv or .json).
//
//   bazel run //experiments:planner_benchmark                    # default: ~15 min on 2 cores
//   bazel run //experiments:planner_benchmark -- --scenarios=cage-4 --planners=pp_st_rrt
//   bazel run //experiments:planner_benchmark -- --paper --output=/tmp/planners.json
//
// The default run is scaled down to finish in minutes: fewer trials (cage
// 2 tasks x 3 seeds, cross 5 seeds, hetero 3 seeds) and shorter time limits
// (cage and hetero 10 s, cross 2 s). --paper restores DESIGN.md section 7
// (cage 5 x 10, cross 30, hetero 10 trials; 150 s / 10 s / 150 s limits);
// FCL runs on scenarios of at most --fcl_max_robots robots (default 8); with
// hours to spare, --fcl_max_robots=-1 runs it everywhere.
// Planner names come from the registry (planners/planner_registry.h), so
// new planners are benchmarked by naming them in --planners.
#include <iostream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "experiments/planner_benchmark_lib.h"

ABSL_FLAG(std::string, planners, "composite_rrt_connect,pp_st_rrt",
          "planners to run (registry names), comma-separated");
ABSL_FLAG(std::string, scenarios,
          "cage-4,cage-8,cage-16,cross-4,cross-8,cross-16,cross-32,hetero-4",
          "scenario labels (cage-N, cage-N-empty, cross-N, hetero-N), comma-separated");
ABSL_FLAG(std::string, backends, "vamrmp,ss,fcl",
          "validation backends: vamrmp, ss, fcl (fcl only up to --fcl_max_robots)");
ABSL_FLAG(double, cage_time_limit, 10, "seconds per cage trial (the paper: 150)");
ABSL_FLAG(double, cross_time_limit, 2, "seconds per cross trial (the paper: 10)");
ABSL_FLAG(double, hetero_time_limit, 10, "seconds per hetero trial (the paper: 150)");
ABSL_FLAG(int, cage_tasks, 2, "random cage tasks (the paper: 5)");
ABSL_FLAG(int, cage_seeds, 3, "planner seeds per cage task (the paper: 10)");
ABSL_FLAG(int, cross_seeds, 5, "planner seeds on the cross (the paper: 30)");
ABSL_FLAG(int, hetero_seeds, 3, "hetero tasks, one seed each (the paper: 10)");
ABSL_FLAG(bool, paper, false,
          "the paper's trial counts and time limits (overrides the five flags above)");
ABSL_FLAG(uint64_t, task_seed, 1, "seed of the first sampled task");
ABSL_FLAG(uint64_t, seed, 1, "seed of the first planner run");
ABSL_FLAG(std::string, planner_params, "",
          "overrides of the per-scenario defaults: planner.name=value,... "
          "(e.g. pp_st_rrt.range=1.5,composite_rrt_connect.range=2)");
ABSL_FLAG(int, fcl_max_robots, 8,
          "run fcl only on scenarios with at most this many robots (-1: all)");
ABSL_FLAG(bool, check, true, "check every solution with the exhaustive ss checker");
ABSL_FLAG(std::string, output, "", "write every trial here (.csv or .json)");

namespace vamrmp {
namespace {

int Fail(const std::string& message) {
  std::cerr << "planner_benchmark: " << message << "\n";
  return 2;
}

std::vector<std::string> List(const std::string& s) {
  std::vector<std::string> out;
  for (absl::string_view v : absl::StrSplit(s, ',', absl::SkipEmpty())) out.emplace_back(v);
  return out;
}

int Main() {
  PlannerBenchmarkOptions o;
  o.planners = List(absl::GetFlag(FLAGS_planners));
  o.backends = List(absl::GetFlag(FLAGS_backends));
  for (const std::string& label : List(absl::GetFlag(FLAGS_scenarios))) {
    absl::StatusOr<ScenarioSpec> spec = ParseScenarioLabel(label);
    if (!spec.ok()) return Fail("--scenarios: " + std::string(spec.status().message()));
    o.scenarios.push_back(*spec);
  }
  if (absl::GetFlag(FLAGS_paper)) {
    o.time_limit = {{"cage", 150}, {"cross", 10}, {"hetero", 150}};
    o.cage_tasks = 5;
    o.cage_seeds = 10;
    o.cross_seeds = 30;
    o.hetero_seeds = 10;
  } else {
    o.time_limit = {{"cage", absl::GetFlag(FLAGS_cage_time_limit)},
                    {"cross", absl::GetFlag(FLAGS_cross_time_limit)},
                    {"hetero", absl::GetFlag(FLAGS_hetero_time_limit)}};
    o.cage_tasks = absl::GetFlag(FLAGS_cage_tasks);
    o.cage_seeds = absl::GetFlag(FLAGS_cage_seeds);
    o.cross_seeds = absl::GetFlag(FLAGS_cross_seeds);
    o.hetero_seeds = absl::GetFlag(FLAGS_hetero_seeds);
  }
  for (const auto& [name, limit] : o.time_limit) {
    if (!(limit > 0))
      return Fail(absl::StrFormat("--%s_time_limit: %g is not positive", name, limit));
  }
  if (o.cage_tasks <= 0 || o.cage_seeds <= 0 || o.cross_seeds <= 0 || o.hetero_seeds <= 0) {
    return Fail("--cage_tasks, --cage_seeds, --cross_seeds and --hetero_seeds must be positive");
  }
  o.task_seed_base = absl::GetFlag(FLAGS_task_seed);
  o.seed_base = absl::GetFlag(FLAGS_seed);
  o.check_solutions = absl::GetFlag(FLAGS_check);
  o.max_robots_for_backend["fcl"] = absl::GetFlag(FLAGS_fcl_max_robots);
  for (const std::string& entry : List(absl::GetFlag(FLAGS_planner_params))) {
    const std::vector<std::string> parts = absl::StrSplit(entry, absl::MaxSplits('.', 1));
    if (parts.size() != 2) {
      return Fail(absl::StrFormat("--planner_params: '%s' is not planner.name=value", entry));
    }
    absl::StatusOr<PlannerParams> p = ParsePlannerParams(parts[1]);
    if (!p.ok()) return Fail("--planner_params: " + std::string(p.status().message()));
    for (const auto& [k, v] : *p) o.param_overrides[parts[0]][k] = v;
  }
  const std::string output = absl::GetFlag(FLAGS_output);
  if (!output.empty() && !absl::EndsWith(output, ".csv") && !absl::EndsWith(output, ".json")) {
    return Fail(absl::StrFormat("--output: '%s' must end in .csv or .json", output));
  }

  absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, &std::cerr);
  if (!r.ok()) return Fail(std::string(r.status().message()));

  std::cout << "# Planner benchmark\n\n"
            << absl::StrFormat(
                   "Time limits: cage %g s, cross %g s, hetero %g s. Trials: cage %d tasks x %d "
                   "seeds, cross %d seeds, hetero %d seeds%s. Backends: %s. Runtime = median wall "
                   "time of solved trials; MV+FFC %% = median share of it inside MotionValidation, "
                   "FindFirstConflict and the prioritized MV; speedups are paired geometric means "
                   "of the reference's time over this backend's, total and primitive (all backend "
                   "calls), on trials both solved (pairs in parentheses). Every solution was %s.",
                   o.time_limit["cage"], o.time_limit["cross"], o.time_limit["hetero"],
                   o.cage_tasks, o.cage_seeds, o.cross_seeds, o.hetero_seeds,
                   absl::GetFlag(FLAGS_paper) ? " (the paper's sizes)"
                                              : " (scaled down from the paper: see --paper)",
                   absl::StrJoin(o.backends, ", "),
                   o.check_solutions ? "checked by the exhaustive ss checker" : "not checked");
  if (std::find(o.backends.begin(), o.backends.end(), "fcl") == o.backends.end()) {
    std::cout << " FCL did not run (not in --backends), so the vs-FCL columns are empty.";
  }
  std::cout << "\n\n" << PlannerSummaryTable(*r).ToString();
  for (const std::string& note : r->notes) std::cout << "\nNote: " << note;
  std::cout << absl::StrFormat("\n\nWall time: %.1f s\n", r->wall_seconds);
  if (!output.empty()) {
    const absl::Status s = absl::EndsWith(output, ".csv") ? WritePlannerTrialsCsv(*r, output)
                                                          : WritePlannerTrialsJson(*r, output);
    if (!s.ok()) return Fail(std::string(s.message()));
    std::cerr << "[planner_benchmark] wrote " << output << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "Planner benchmark: planners x scenarios x backends (see the file comment).");
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
