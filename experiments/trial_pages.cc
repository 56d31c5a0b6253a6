#include "experiments/trial_pages.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "io/report_writer.h"
#include "experiments/scenarios.h"
#include "experiments/summary_stats.h"
#include "planners/planner_registry.h"
#include "primitives/backends.h"
#include "viewer/solution_page.h"

namespace vamrmp {

absl::StatusOr<TrialSelection> TrialSelection::Parse(const std::string& spec) {
  TrialSelection s;
  if (spec.empty() || spec == "first") return s;
  if (spec == "all") {
    s.mode_ = Mode::kAll;
    return s;
  }
  s.mode_ = Mode::kKeys;
  for (absl::string_view item : absl::StrSplit(spec, ',', absl::SkipWhitespace())) {
    const absl::string_view p = absl::StripAsciiWhitespace(item);
    if (std::count(p.begin(), p.end(), '/') > 4) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "trial '%s' is not a key (planner/scenario/backend/task/seed) or a prefix of one", p));
    }
    s.prefixes_.emplace_back(p);
  }
  if (s.prefixes_.empty()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("'%s' names no trials (first, all, or trial keys)", spec));
  }
  return s;
}

bool TrialSelection::Take(const PlannerTrial& trial) {
  switch (mode_) {
    case Mode::kFirst:
      return trial.solved && taken_.insert({trial.planner, trial.scenario}).second;
    case Mode::kAll:
      return trial.solved;
    case Mode::kKeys: {
      const std::string key = trial.Key();
      for (const std::string& p : prefixes_) {
        // A whole key, or a prefix ending at a '/' (so seed 1 is not 10).
        if (key == p || (absl::StartsWith(key, p) && (p.back() == '/' || key[p.size()] == '/'))) {
          return true;
        }
      }
      return false;
    }
  }
  return false;
}

std::string TrialPageFileName(const PlannerTrial& t) {
  return absl::StrFormat("%s_%s_%s_task%d_seed%d.html", t.planner, t.scenario, t.backend, t.task,
                         t.seed);
}

absl::StatusOr<std::string> WriteTrialPage(const std::string& dir, const PlannerTrial& trial,
                                           const PlanningProblem& problem, const PathSet& paths,
                                           const std::string& note) {
  if (absl::Status s = CheckWritableDirectory(dir); !s.ok()) return s;
  SolutionPageOptions o;
  o.title = absl::StrFormat("%s: %s (%s backend), task %d, seed %d", trial.scenario, trial.planner,
                            trial.backend, trial.task, trial.seed);
  const PathSet* shown = &paths;
  absl::StatusOr<PathSet> straight;
  if (paths.empty()) {
    straight = DiscretiseCompositeMotion(problem.start, problem.goal);
    if (!straight.ok()) return straight.status();
    shown = &*straight;
    o.description = absl::StrFormat("Not solved (%s): the straight start -> goal motion.",
                                    trial.status);
  } else {
    o.description = absl::StrFormat("%s in %s, %d iterations, %d timesteps.",
                                    trial.solved ? "Solved" : trial.status,
                                    FormatSeconds(trial.wall_seconds), trial.iterations,
                                    MaxTimesteps(paths));
  }
  if (!note.empty()) absl::StrAppend(&o.description, " ", note);
  const std::string file = (std::filesystem::path(dir) / TrialPageFileName(trial)).string();
  if (absl::Status s = WriteSolutionPage(file, problem.team, *shown, o); !s.ok()) return s;
  return file;
}

absl::StatusOr<SweepSettings> ParseSweepSettings(const TrialLogHeader& header) {
  SweepSettings out;
  out.time_limits = header.time_limits;
  bool have_task_seed = false;
  for (absl::string_view part : absl::StrSplit(header.sweep, "; ")) {
    if (absl::ConsumePrefix(&part, "task_seed=")) {
      if (!absl::SimpleAtoi(part, &out.task_seed_base)) {
        return absl::InvalidArgumentError(
            absl::StrFormat("sweep description: task_seed '%s' is not a number", part));
      }
      have_task_seed = true;
    } else if (absl::ConsumePrefix(&part, "params=")) {
      for (absl::string_view entry : absl::StrSplit(part, ',', absl::SkipEmpty())) {
        // planner@family.name=value (an entry "planner@family:reason" is a
        // planner the sweep rejected: nothing to read).
        const std::size_t at = entry.find('@'), dot = entry.find('.', at), eq = entry.rfind('=');
        if (at == absl::string_view::npos || dot == absl::string_view::npos ||
            eq == absl::string_view::npos || eq < dot) {
          continue;
        }
        double value = 0;
        if (!absl::SimpleAtod(entry.substr(eq + 1), &value)) {
          return absl::InvalidArgumentError(
              absl::StrFormat("sweep description: parameter '%s' has no numeric value", entry));
        }
        out.params[std::string(entry.substr(0, dot))][std::string(
            entry.substr(dot + 1, eq - dot - 1))] = value;
      }
    }
  }
  if (!have_task_seed) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the result file's sweep description has no task_seed (not a planner benchmark run?): "
        "'%s'",
        header.sweep.substr(0, 120)));
  }
  return out;
}

absl::StatusOr<ReplayedTrial> ReplayTrial(const PlannerTrial& trial, const SweepSettings& sweep,
                                          double time_limit_factor) {
  absl::StatusOr<ScenarioSpec> spec = ParseScenarioLabel(trial.scenario);
  if (!spec.ok()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "trial %s: scenario '%s' is not a built-in scenario, so it cannot be planned again (%s)",
        trial.Key(), trial.scenario, spec.status().message()));
  }
  absl::StatusOr<Scenario> scenario = MakeScenario(*spec);
  if (!scenario.ok()) return scenario.status();
  absl::StatusOr<Task> task = SampleTask(*scenario, sweep.task_seed_base + trial.task);
  if (!task.ok()) return task.status();
  PlannerParams params;
  if (auto it = sweep.params.find(absl::StrCat(trial.planner, "@", spec->name));
      it != sweep.params.end()) {
    params = it->second;
  } else {
    absl::StatusOr<PlannerParams> defaults = DefaultPlannerParams(trial.planner, spec->name);
    if (!defaults.ok()) return defaults.status();
    params = *defaults;
  }
  absl::StatusOr<std::unique_ptr<Planner>> planner = MakePlanner(trial.planner, params);
  if (!planner.ok()) return planner.status();
  absl::StatusOr<std::unique_ptr<ValidationBackend>> backend =
      MakeValidationBackend(trial.backend, scenario->team);
  if (!backend.ok()) return backend.status();
  auto limit = sweep.time_limits.find(trial.scenario);
  PlannerOptions po;
  po.seed = trial.seed;
  po.time_limit_seconds =
      time_limit_factor * (limit != sweep.time_limits.end() ? limit->second : 60.0);
  ReplayedTrial out;
  out.problem = {scenario->team, task->start, task->goal};
  PlanResult r = (*planner)->Plan(out.problem, po, **backend);
  out.iterations = r.stats.iterations;
  // A solution that failed the benchmark's check was still found.
  const bool found = trial.solved || absl::StartsWith(trial.status, "CHECK FAILED");
  out.same_as_logged = r.solved() == found && r.stats.iterations == trial.iterations;
  if (r.solved()) out.paths = std::move(r.paths);
  return out;
}

}  // namespace vamrmp
