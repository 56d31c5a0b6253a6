// The C++ side of //python:overhead_benchmark: times MotionValidation and
// Composite RRT-C on scenario tasks exactly as the Python benchmark then does
// through the vamrmp module (same tasks, motions and seeds), and prints one
// JSON object per measurement on stdout.
//
//   bazel run //python:overhead_reference -- --scenario=cage-4 --tasks=5 --plan_seeds=3
//
// Motions per task: the straight start -> goal motion (usually colliding:
// early termination ends it soon) and the Composite RRT-C solution of seed 1
// (valid: every check runs), each early-terminating and exhaustive.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/status/status.h"
#include "experiments/scenarios.h"
#include "experiments/timing.h"
#include "planners/planner.h"
#include "planners/planner_registry.h"
#include "primitives/backends.h"
#include "primitives/path.h"
#include "primitives/validation_backend.h"

ABSL_FLAG(std::string, scenario, "cage-4", "Scenario label (experiments/scenarios.h).");
ABSL_FLAG(int, tasks, 5, "Tasks (SampleTask seeds 1..tasks).");
ABSL_FLAG(int, plan_seeds, 3, "Planner seeds per task (1..plan_seeds).");
ABSL_FLAG(double, time_limit, 30.0, "Planning time limit per run, seconds.");
ABSL_FLAG(int, samples, 21, "Timing samples per motion (median reported).");
ABSL_FLAG(int, plan_repeats, 3,
          "Runs of each (task, seed); the fastest is reported (the search is identical).");
ABSL_FLAG(bool, plan_only, false, "Only the planning runs (no MV timings).");

namespace vamrmp {
namespace {

int Fail(const absl::Status& s) {
  std::fprintf(stderr, "overhead_reference: %s\n", std::string(s.message()).c_str());
  return 1;
}

// The states of a path set, copied as a caller holding its own arrays would
// hand them over: RobotPath::FromStates per robot.
absl::StatusOr<PathSet> CopyPaths(const PathSet& paths) {
  PathSet out;
  for (const RobotPath& p : paths) {
    absl::StatusOr<RobotPath> c = RobotPath::FromStates(
        p.dimension(), std::vector<float>(p.states().begin(), p.states().end()));
    if (!c.ok()) return c.status();
    out.push_back(*std::move(c));
  }
  return out;
}

int Run() {
  absl::StatusOr<ScenarioSpec> spec = ParseScenarioLabel(absl::GetFlag(FLAGS_scenario));
  if (!spec.ok()) return Fail(spec.status());
  absl::StatusOr<Scenario> scenario = MakeScenario(*spec);
  if (!scenario.ok()) return Fail(scenario.status());
  absl::StatusOr<std::unique_ptr<ValidationBackend>> backend =
      MakeValidationBackend("vamrmp", scenario->team);
  if (!backend.ok()) return Fail(backend.status());
  absl::StatusOr<PlannerParams> params =
      DefaultPlannerParams("composite_rrt_connect", scenario->spec.name);
  if (!params.ok()) return Fail(params.status());
  TimingOptions timing;
  timing.samples = absl::GetFlag(FLAGS_samples);

  for (int task_seed = 1; task_seed <= absl::GetFlag(FLAGS_tasks); ++task_seed) {
    absl::StatusOr<Task> task = SampleTask(*scenario, task_seed);
    if (!task.ok()) return Fail(task.status());
    const PlanningProblem problem{scenario->team, task->start, task->goal};
    PathSet solution;
    for (int seed = 1; seed <= absl::GetFlag(FLAGS_plan_seeds); ++seed) {
      absl::StatusOr<std::unique_ptr<Planner>> planner =
          MakePlanner("composite_rrt_connect", *params);
      if (!planner.ok()) return Fail(planner.status());
      PlannerOptions options;
      options.seed = seed;
      options.time_limit_seconds = absl::GetFlag(FLAGS_time_limit);
      PlanResult r;
      double seconds = 0;
      for (int k = 0; k < absl::GetFlag(FLAGS_plan_repeats); ++k) {
        const Clock::time_point start = Clock::now();
        r = (*planner)->Plan(problem, options, **backend);
        const double s = SecondsSince(start);
        seconds = k == 0 ? s : std::min(seconds, s);
      }
      std::printf(
          "{\"kind\": \"plan\", \"task\": %d, \"seed\": %d, \"solved\": %s, \"iterations\": %llu, "
          "\"seconds\": %.9g}\n",
          task_seed, seed, r.solved() ? "true" : "false",
          static_cast<unsigned long long>(r.stats.iterations), seconds);
      if (seed == 1 && r.solved()) solution = r.paths;
    }
    if (absl::GetFlag(FLAGS_plan_only)) continue;
    absl::StatusOr<PathSet> straight = DiscretiseCompositeMotion(task->start, task->goal);
    if (!straight.ok()) return Fail(straight.status());
    const std::vector<std::pair<const char*, const PathSet*>> motions = {{"straight", &*straight},
                                                                         {"solution", &solution}};
    for (const auto& [name, paths] : motions) {
      if (paths->empty()) continue;
      for (const bool early : {true, false}) {
        MvOptions mv;
        mv.early_termination = early;
        absl::StatusOr<bool> valid = (*backend)->MotionValidation(*paths, mv);
        if (!valid.ok()) return Fail(valid.status());
        const double mv_seconds =
            MedianSeconds([&] { (*backend)->MotionValidation(*paths, mv).IgnoreError(); }, timing);
        const double with_copy = MedianSeconds(
            [&] {
              absl::StatusOr<PathSet> copy = CopyPaths(*paths);
              (*backend)->MotionValidation(*copy, mv).IgnoreError();
            },
            timing);
        std::printf(
            "{\"kind\": \"mv\", \"task\": %d, \"motion\": \"%s\", \"early_termination\": %s, "
            "\"timesteps\": %zu, \"valid\": %s, \"seconds\": %.9g, \"seconds_with_copy\": %.9g}\n",
            task_seed, name, early ? "true" : "false", MaxTimesteps(*paths),
            *valid ? "true" : "false", mv_seconds, with_copy);
      }
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "Times MV and Composite RRT-C in C++ for //python:overhead_benchmark (JSON lines).");
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Run();
}
