// The planner benchmark (paper Sec. IV-C): planners x scenarios x backends on
// the same seeded tasks; a Markdown summary on stdout, progress on stderr,
// each trial appended to --output (JSON Lines) as it finishes.
//
//   bazel run //experiments:planner_benchmark                    # default: ~20 min
//   bazel run //experiments:planner_benchmark -- --scenarios=cage-4 --planners=pp_st_rrt
//   bazel run //experiments:planner_benchmark -- --paper --output=paper.jsonl --json=paper.json
//
// The default run (all five registered team planners) is scaled down to
// about 20 minutes on one core of a 2-core machine (measured under load:
// docs/reproducing-the-paper.md): fewer trials, chosen per scenario by what
// each costs (cage 2 tasks x 2 seeds, but cage-4 5 x 10 and cage-16 1 x 2;
// cross 10 seeds, cross-32 5; hetero-4+8 5 seeds, hetero-8+16 3), shorter
// time limits (cage and hetero 10 s, cross 2 s), and FCL only on scenarios
// of at most --fcl_max_robots robots (8). --paper gives the paper's trial
// counts and limits (cage 5 tasks x 10 seeds at 150 s, cross 30 seeds at
// 10 s, hetero 10 seeds at 150 s) and runs FCL everywhere (unless
// --fcl_max_robots is given). The summary says which of the two it ran.
// `experiments/sweep/local_xargs.sh 2 OUT` runs the same trials as two
// shards at once.
//
// Sweeps (docs/reproducing-the-paper.md): --shard_index=i --shard_count=n
// runs every n-th trial of the list from i and writes its own --output;
//   planner_benchmark --merge shard-*.jsonl --json=all.json --csv=all.csv --ompl_log=all.log
// builds the table and files of the whole sweep from any set of shard files
// (it refuses files of different sweeps and duplicated trials). --resume
// continues an interrupted --output, skipping the trials it holds.
//
// Planner names come from the registry (planners/planner_registry.h), so
// new planners are benchmarked by naming them in --planners.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/reflection.h"
#include "absl/flags/usage.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "experiments/certified_windows_flag.h"
#include "experiments/ompl_benchmark_log.h"
#include "experiments/planner_benchmark_lib.h"
#include "io/report_writer.h"
#include "experiments/trial_log.h"
#include "experiments/trial_pages.h"
#include "planners/planner_registry.h"
#include "problems/problem_file.h"

ABSL_FLAG(std::string, planners, absl::StrJoin(vamrmp::DefaultBenchmarkPlanners(), ","),
          "planners to run (registry names: also rrt_connect for one robot and the "
          "ompl_rrt_connect baseline), comma-separated");
ABSL_FLAG(std::string, scenarios,
          "cage-4,cage-8,cage-16,cross-4,cross-8,cross-16,cross-32,hetero-4,hetero-8",
          "scenario labels (cage-N, cage-N-empty, cross-N, hetero-N), comma-separated");
ABSL_FLAG(std::string, backends, "vamrmp,ss,fcl",
          "validation backends: vamrmp, ss, fcl (fcl only up to --fcl_max_robots)");
ABSL_FLAG(double, cage_time_limit, 10, "seconds per cage trial (the paper: 150)");
ABSL_FLAG(double, cross_time_limit, 2, "seconds per cross trial (the paper: 10)");
ABSL_FLAG(double, hetero_time_limit, 10, "seconds per hetero trial (the paper: 150)");
ABSL_FLAG(int, cage_tasks, 2, "random cage tasks (the paper: 5)");
ABSL_FLAG(int, cage_seeds, 2, "planner seeds per cage task (the paper: 10)");
ABSL_FLAG(int, cross_seeds, 10, "planner seeds on the cross (the paper: 30)");
ABSL_FLAG(int, hetero_seeds, 5, "hetero tasks, one seed each (the paper: 10)");
// The default run's per-scenario counts, chosen by measurement (see the
// file comment): trials where they are cheap, few where every trial runs
// to its limit.
ABSL_FLAG(std::string, scenario_trials, "cage-4=5x10,cage-16=1x2,cross-32=5,hetero-8+16=3",
          "trial counts of single scenarios instead of their family's: LABEL=TASKSxSEEDS for a "
          "cage, LABEL=SEEDS otherwise, comma-separated (empty: the family counts everywhere; "
          "the default's entries apply only to families whose counts are not given)");
ABSL_FLAG(bool, paper, false,
          "the paper's trial counts and time limits (cannot be combined with the eight flags "
          "above) and FCL on every scenario");
ABSL_FLAG(uint64_t, task_seed, 1, "seed of the first sampled task");
ABSL_FLAG(uint64_t, seed, 1, "seed of the first planner run");
ABSL_FLAG(std::string, planner_params, "",
          "overrides of the per-scenario defaults: planner.name=value,... "
          "(e.g. pp_st_rrt.range=1.5,composite_rrt_connect.range=2)");
ABSL_FLAG(std::string, fcl_max_robots, "auto",
          "run fcl only on scenarios with at most this many robots (-1: all; auto: 8, and all "
          "with --paper)");
ABSL_FLAG(std::string, problem, "",
          "plan this problem file (problems/problem_file.h; e.g. experiments/problems/cage-4.yaml) "
          "instead of --scenarios: every planner x backend, --problem_seeds seeds");
ABSL_FLAG(std::string, problem_family, "cage",
          "with --problem: whose tuned planner parameters to use (cage, cross, hetero)");
ABSL_FLAG(int, problem_seeds, 5, "with --problem: planner seeds");
ABSL_FLAG(double, problem_time_limit, 10, "with --problem: seconds per trial");
ABSL_FLAG(bool, check, true, "check every solution with the exhaustive ss checker");
ABSL_FLAG(int, shard_index, 0, "this shard's index in [0, --shard_count)");
ABSL_FLAG(int, shard_count, 1, "split the trial list into this many shards (round robin)");
ABSL_FLAG(std::string, output, "",
          "trial log (.jsonl): every trial appended as it finishes; a shard's result file");
ABSL_FLAG(bool, resume, false, "continue the run in --output, skipping the trials it holds");
ABSL_FLAG(bool, merge, false,
          "merge the trial logs given as arguments (shards of one sweep) instead of running");
ABSL_FLAG(std::string, csv, "", "write every trial here at the end (.csv)");
ABSL_FLAG(std::string, json, "",
          "write every trial here at the end (.json; what `bazel run //experiments:plots` reads)");
ABSL_FLAG(std::string, ompl_log, "",
          "OMPL benchmark logs (FILE.log: one FILE.<scenario>.log per scenario, for "
          "ompl_benchmark_statistics and Planner Arena)");

// Viewer pages (experiments/trial_pages.h).
ABSL_FLAG(std::string, view, "",
          "write a viewer page (self-contained HTML) of chosen trials into this directory");
ABSL_FLAG(std::string, view_trials, "first",
          "with --view: first (the first solved per planner x scenario), all (every solved), or "
          "trial keys / key prefixes, comma-separated (planner/scenario/backend/task/seed)");
// Certified paths: every solution re-checked on the meshes.
ABSL_FLAG(std::string, certify, "",
          "fcl: re-check every solution on the robots' collision meshes with FCL at the same "
          "timesteps and add a \"certified\" column (mesh-valid / solved); empty: do not");
// The Pandas' sphere model (cage and hetero).
ABSL_FLAG(std::string, panda_spheres, "vamp59",
          "the Pandas' sphere model: vamp59 (the paper's), own50 or covering (robots/panda.h)");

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

// The output files, made absolute (relative to `bazel run`'s directory) and
// checked before any work starts.
struct Outputs {
  std::string log, csv, json, ompl_log;
};

absl::StatusOr<Outputs> CheckOutputs(bool merging) {
  Outputs out;
  out.log = UserPath(absl::GetFlag(FLAGS_output));
  out.csv = UserPath(absl::GetFlag(FLAGS_csv));
  out.json = UserPath(absl::GetFlag(FLAGS_json));
  out.ompl_log = UserPath(absl::GetFlag(FLAGS_ompl_log));
  if (!out.log.empty()) {
    if (merging)
      return absl::InvalidArgumentError(
          "--output is the trial log of a run; --merge reads trial logs and writes --csv, --json, "
          "--ompl_log");
    if (!absl::EndsWith(out.log, ".jsonl")) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "--output: '%s' must end in .jsonl (the trial log); use --csv or --json for a table "
          "of every trial",
          absl::GetFlag(FLAGS_output)));
    }
    if (absl::Status s = CheckWritable(out.log); !s.ok()) return s;
  }
  if (!out.csv.empty()) {
    if (!absl::EndsWith(out.csv, ".csv")) {
      return absl::InvalidArgumentError(
          absl::StrFormat("--csv: '%s' must end in .csv", absl::GetFlag(FLAGS_csv)));
    }
    if (absl::Status s = CheckWritable(out.csv); !s.ok()) return s;
  }
  if (!out.json.empty()) {
    if (!absl::EndsWith(out.json, ".json")) {
      return absl::InvalidArgumentError(
          absl::StrFormat("--json: '%s' must end in .json", absl::GetFlag(FLAGS_json)));
    }
    if (absl::Status s = CheckWritable(out.json); !s.ok()) return s;
  }
  if (!out.ompl_log.empty()) {
    absl::StatusOr<std::string> probe = OmplLogPathFor(out.ompl_log, "probe");
    if (!probe.ok()) return probe.status();
    if (absl::Status s = CheckWritable(*probe); !s.ok()) return s;
  }
  return out;
}

absl::Status WriteOutputs(const Outputs& out, const PlannerBenchmarkResult& r) {
  if (!out.csv.empty()) {
    if (absl::Status s = WritePlannerTrialsCsv(r, out.csv); !s.ok()) return s;
    std::cerr << "[planner_benchmark] wrote " << out.csv << "\n";
  }
  if (!out.json.empty()) {
    if (absl::Status s = WritePlannerTrialsJson(r, out.json); !s.ok()) return s;
    std::cerr << "[planner_benchmark] wrote " << out.json << "\n";
  }
  if (!out.ompl_log.empty()) {
    absl::StatusOr<std::vector<std::string>> files = WriteOmplBenchmarkLogs(r, out.ompl_log);
    if (!files.ok()) return files.status();
    std::cerr << "[planner_benchmark] wrote " << absl::StrJoin(*files, ", ") << "\n";
  }
  return absl::OkStatus();
}

void PrintSummary(const PlannerBenchmarkResult& r, const std::string& intro) {
  std::cout << "# Planner benchmark\n\n"
            << intro
            << " Runtime = median wall time of solved trials; MV+FFC % = median share of it "
               "inside MotionValidation (the start and goal check included), FindFirstConflict "
               "and the prioritized MV; speedups are "
               "paired geometric means of the reference's time over this backend's, total and "
               "primitive (all backend calls), on trials both solved (pairs in parentheses).";
  std::cout << "\n\n" << PlannerSummaryTable(r).ToString();
  for (const std::string& note : r.notes) std::cout << "\nNote: " << note;
  std::cout << "\n";
}

int Merge(const std::vector<std::string>& files) {
  absl::StatusOr<Outputs> out = CheckOutputs(/*merging=*/true);
  if (!out.ok()) return Fail(std::string(out.status().message()));
  if (files.empty()) return Fail("--merge: name the trial logs (.jsonl) to merge as arguments");
  std::vector<std::string> paths;
  for (const std::string& f : files) paths.push_back(UserPath(f));
  absl::StatusOr<PlannerBenchmarkResult> r = MergeTrialLogs(paths);
  if (!r.ok()) return Fail(std::string(r.status().message()));
  PrintSummary(
      *r, absl::StrFormat("Merged %d trial logs of sweep %s (%s): %d of %d trials.", paths.size(),
                          r->sweep_id, r->sweep, r->trials.size(), r->trials_in_sweep));
  std::cout << absl::StrFormat("\nPlanner time summed over the trials: %.1f s\n", r->wall_seconds);
  if (absl::Status s = WriteOutputs(*out, *r); !s.ok()) return Fail(std::string(s.message()));
  return 0;
}

// --problem: the planners on one problem file; a table like the sweep's.
int PlanProblemFile(const std::string& file, const PlannerBenchmarkOptions& o) {
  // As typed in the directory of `bazel run` (the shipped examples are
  // found from the checkout's root, as experiments/problems/NAME.yaml).
  absl::StatusOr<PlanningProblem> problem = LoadProblemFile(UserPath(file));
  if (!problem.ok()) return Fail("--problem: " + std::string(problem.status().message()));
  ProblemBenchmarkOptions p;
  p.label = std::filesystem::path(file).filename().string();
  p.family = absl::GetFlag(FLAGS_problem_family);
  p.seeds = absl::GetFlag(FLAGS_problem_seeds);
  p.time_limit_seconds = absl::GetFlag(FLAGS_problem_time_limit);
  absl::StatusOr<PlannerBenchmarkResult> r = RunProblemBenchmark(*problem, p, o, &std::cerr);
  if (!r.ok()) return Fail(std::string(r.status().message()));
  std::cout << "# Planner benchmark: " << file << "\n\n"
            << absl::StrFormat(
                   "%d planner seeds, %g s per trial, %s parameters. Backends: %s. Every "
                   "solution was %s.",
                   p.seeds, p.time_limit_seconds, p.family, absl::StrJoin(o.backends, ", "),
                   o.check_solutions ? "checked by the exhaustive ss checker" : "not checked")
            << "\n\n"
            << PlannerSummaryTable(*r).ToString();
  for (const std::string& note : r->notes) std::cout << "\nNote: " << note;
  std::cout << absl::StrFormat("\n\nWall time: %.1f s\n", r->wall_seconds);
  return 0;
}

int Main(const std::vector<std::string>& args) {
  ApplyCertifiedWindowsFlag();
  if (absl::GetFlag(FLAGS_merge)) return Merge(args);
  if (!args.empty()) {
    return Fail(
        absl::StrFormat("unexpected argument '%s' (trial logs are merged with --merge)", args[0]));
  }
  PlannerBenchmarkOptions o;
  o.planners = List(absl::GetFlag(FLAGS_planners));
  o.backends = List(absl::GetFlag(FLAGS_backends));
  absl::StatusOr<PandaSpheres> spheres = ParsePandaSpheres(absl::GetFlag(FLAGS_panda_spheres));
  if (!spheres.ok()) return Fail("--panda_spheres: " + std::string(spheres.status().message()));
  for (const std::string& label : List(absl::GetFlag(FLAGS_scenarios))) {
    absl::StatusOr<ScenarioSpec> spec = ParseScenarioLabel(label);
    if (!spec.ok()) return Fail("--scenarios: " + std::string(spec.status().message()));
    spec->panda_spheres = *spheres;
    o.scenarios.push_back(*spec);
  }
  const bool paper = absl::GetFlag(FLAGS_paper);
  if (paper) {
    for (const absl::CommandLineFlag* f : {&absl::GetFlagReflectionHandle(FLAGS_cage_time_limit),
                                           &absl::GetFlagReflectionHandle(FLAGS_cross_time_limit),
                                           &absl::GetFlagReflectionHandle(FLAGS_hetero_time_limit),
                                           &absl::GetFlagReflectionHandle(FLAGS_cage_tasks),
                                           &absl::GetFlagReflectionHandle(FLAGS_cage_seeds),
                                           &absl::GetFlagReflectionHandle(FLAGS_cross_seeds),
                                           &absl::GetFlagReflectionHandle(FLAGS_hetero_seeds),
                                           &absl::GetFlagReflectionHandle(FLAGS_scenario_trials)}) {
      if (f->CurrentValue() != f->DefaultValue()) {
        return Fail(absl::StrFormat("--paper fixes --%s: give one or the other", f->Name()));
      }
    }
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
    absl::StatusOr<std::map<std::string, PlannerBenchmarkOptions::Trials>> per_label =
        ParseTrialsForLabel(absl::GetFlag(FLAGS_scenario_trials));
    if (!per_label.ok()) {
      return Fail("--scenario_trials: " + std::string(per_label.status().message()));
    }
    // The default names the default scenarios: a run keeps the entries of
    // the scenarios it has, and none of a family whose counts were given
    // (--cage_seeds=2 means 2 on every cage). A flag given otherwise must
    // name scenarios of the run.
    const absl::CommandLineFlag& given = absl::GetFlagReflectionHandle(FLAGS_scenario_trials);
    auto changed = [](const absl::CommandLineFlag& f) {
      return f.CurrentValue() != f.DefaultValue();
    };
    const std::map<std::string, bool> family_given = {
        {"cage", changed(absl::GetFlagReflectionHandle(FLAGS_cage_tasks)) ||
                     changed(absl::GetFlagReflectionHandle(FLAGS_cage_seeds))},
        {"cross", changed(absl::GetFlagReflectionHandle(FLAGS_cross_seeds))},
        {"hetero", changed(absl::GetFlagReflectionHandle(FLAGS_hetero_seeds))}};
    if (changed(given)) {
      o.trials_for_label = *std::move(per_label);
    } else {
      for (const auto& [label, t] : *per_label) {
        for (const ScenarioSpec& spec : o.scenarios) {
          auto family = family_given.find(spec.name);
          if (family != family_given.end() && family->second) continue;
          if (ScenarioLabel(spec) == label) o.trials_for_label[label] = t;
        }
      }
    }
  }
  for (const auto& [name, limit] : o.time_limit) {
    if (!(limit > 0))
      return Fail(absl::StrFormat("--%s_time_limit: %g is not positive", name, limit));
  }
  o.task_seed_base = absl::GetFlag(FLAGS_task_seed);
  o.seed_base = absl::GetFlag(FLAGS_seed);
  o.check_solutions = absl::GetFlag(FLAGS_check);
  o.certify = absl::GetFlag(FLAGS_certify);
  const std::string fcl_cap = absl::GetFlag(FLAGS_fcl_max_robots);
  int cap = paper ? -1 : 8;
  if (fcl_cap != "auto" && (!absl::SimpleAtoi(fcl_cap, &cap) || cap < -1)) {
    return Fail(
        absl::StrFormat("--fcl_max_robots: '%s' is not auto, -1 or a robot count", fcl_cap));
  }
  o.max_robots_for_backend["fcl"] = cap;
  for (const std::string& entry : List(absl::GetFlag(FLAGS_planner_params))) {
    const std::vector<std::string> parts = absl::StrSplit(entry, absl::MaxSplits('.', 1));
    if (parts.size() != 2) {
      return Fail(absl::StrFormat("--planner_params: '%s' is not planner.name=value", entry));
    }
    absl::StatusOr<PlannerParams> p = ParsePlannerParams(parts[1]);
    if (!p.ok()) return Fail("--planner_params: " + std::string(p.status().message()));
    for (const auto& [k, v] : *p) o.param_overrides[parts[0]][k] = v;
  }
  if (const std::string file = absl::GetFlag(FLAGS_problem); !file.empty()) {
    return PlanProblemFile(file, o);
  }
  o.shard_index = absl::GetFlag(FLAGS_shard_index);
  o.shard_count = absl::GetFlag(FLAGS_shard_count);
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count) {
    return Fail(absl::StrFormat(
        "--shard_index=%d --shard_count=%d: need shard_count >= 1 and 0 <= shard_index < "
        "shard_count",
        o.shard_index, o.shard_count));
  }
  absl::StatusOr<Outputs> out = CheckOutputs(/*merging=*/false);
  if (!out.ok()) return Fail(std::string(out.status().message()));
  const bool resume = absl::GetFlag(FLAGS_resume);
  if (resume && out->log.empty())
    return Fail("--resume needs --output (the trial log to continue)");
  if (o.shard_count > 1 && out->log.empty()) {
    return Fail("a shard needs --output (its trial log, for --merge)");
  }

  // The trial log, opened (or resumed) before the first trial.
  absl::StatusOr<TrialLogHeader> header = TrialLogHeaderFor(o);
  if (!header.ok()) return Fail(std::string(header.status().message()));
  std::unique_ptr<TrialLogWriter> log;
  TrialLog previous;
  std::set<std::string> done;
  PlannerBenchmarkHooks hooks;
  if (!out->log.empty()) {
    absl::StatusOr<std::unique_ptr<TrialLogWriter>> opened =
        TrialLogWriter::Open(out->log, *header, resume, &previous);
    if (!opened.ok()) return Fail(std::string(opened.status().message()));
    log = *std::move(opened);
    for (const PlannerTrial& t : previous.trials) done.insert(t.Key());
    if (resume) {
      std::cerr << absl::StrFormat("[planner_benchmark] resuming %s: %d trials done%s\n", out->log,
                                   done.size(),
                                   previous.truncated ? " (a cut-off last line dropped)" : "");
    }
    // What the sweep leaves out, written before the first trial.
    if (previous.notes.empty()) {
      absl::StatusOr<TrialList> list = ListTrials(o);
      if (!list.ok()) return Fail(std::string(list.status().message()));
      for (const std::string& note : list->notes) {
        if (absl::Status s = log->AddNote(note); !s.ok()) return Fail(std::string(s.message()));
      }
    }
    hooks.skip = &done;
    hooks.on_trial = [&](const PlannerTrial& t) {
      if (absl::Status s = log->Add(t); !s.ok()) return s;
      if (absl::StartsWith(t.status, "CHECK FAILED")) return log->AddNote(CheckFailureNote(t));
      return absl::OkStatus();
    };
  }

  // --view: pages of the chosen trials, written as they finish.
  const std::string view_dir = UserPath(absl::GetFlag(FLAGS_view));
  absl::StatusOr<TrialSelection> view_selection =
      TrialSelection::Parse(absl::GetFlag(FLAGS_view_trials));
  if (!view_selection.ok()) {
    return Fail("--view_trials: " + std::string(view_selection.status().message()));
  }
  if (!view_dir.empty()) {
    if (absl::Status s = CheckWritableDirectory(view_dir); !s.ok()) {
      return Fail("--view: " + std::string(s.message()));
    }
    hooks.on_paths = [&](const PlannerTrial& t, const PlanningProblem& problem,
                         const PathSet& paths) -> absl::Status {
      if (!view_selection->Take(t)) return absl::OkStatus();
      absl::StatusOr<std::string> file = WriteTrialPage(view_dir, t, problem, paths, "");
      if (!file.ok()) return file.status();
      std::cerr << "[planner_benchmark] page " << *file << "\n";
      return absl::OkStatus();
    };
  }

  absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, &std::cerr, hooks);
  if (!r.ok()) return Fail(std::string(r.status().message()));
  if (log != nullptr) {
    if (absl::Status s = log->Close(); !s.ok()) return Fail(std::string(s.message()));
    // The table covers the resumed trials too.
    r->trials.insert(r->trials.begin(), previous.trials.begin(), previous.trials.end());
    for (const PlannerTrial& t : previous.trials) {
      if (absl::StartsWith(t.status, "CHECK FAILED")) r->notes.push_back(CheckFailureNote(t));
    }
    std::cerr << "[planner_benchmark] wrote " << out->log << "\n";
  }

  std::string intro = absl::StrFormat(
      "Time limits: cage %g s, cross %g s, hetero %g s. Trials: cage %d tasks x %d seeds, cross "
      "%d seeds, hetero %d seeds. Backends: %s. Every solution was %s.",
      o.time_limit["cage"], o.time_limit["cross"], o.time_limit["hetero"], o.cage_tasks,
      o.cage_seeds, o.cross_seeds, o.hetero_seeds, absl::StrJoin(o.backends, ", "),
      o.check_solutions ? "checked by the exhaustive ss checker" : "not checked");
  if (!o.trials_for_label.empty()) {
    intro += absl::StrFormat(" Per scenario (--scenario_trials): %s.",
                             FormatTrialsForLabel(o.trials_for_label));
  }
  if (!o.certify.empty()) {
    intro += " Certified: solutions also collision-free on the robots' meshes (FCL, same "
             "timesteps), of those solved.";
  }
  if (paper) {
    intro += " These are the paper's trial counts and time limits (--paper).";
  } else {
    intro +=
        " Scaled down from the paper (which runs cage 5 tasks x 10 seeds at 150 s, cross 30 seeds "
        "at 10 s, hetero 10 seeds at 150 s, and FCL on every scenario): fewer trials, shorter "
        "limits, so fewer large teams are solved; see --paper.";
  }
  if (o.shard_count > 1) {
    intro += absl::StrFormat(
        " This is shard %d of %d of sweep %s: merge the shards for the whole table.", o.shard_index,
        o.shard_count, r->sweep_id);
  }
  if (std::find(o.backends.begin(), o.backends.end(), "fcl") == o.backends.end()) {
    intro += " FCL did not run (not in --backends), so the vs-FCL columns are empty.";
  }
  PrintSummary(*r, intro);
  std::cout << absl::StrFormat("\nWall time: %.1f s\n", r->wall_seconds);
  if (absl::Status s = WriteOutputs(*out, *r); !s.ok()) return Fail(std::string(s.message()));
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "Planner benchmark: the five team planners x cage 4/8/16, cross 4-32, hetero 4+8 and 8+16 "
      "x vamrmp/ss/fcl, a Markdown table on stdout. The default run is scaled down to about 20 "
      "minutes: fewer trials (--cage_tasks, --cage_seeds, --cross_seeds, --hetero_seeds, "
      "--scenario_trials), shorter limits (--cage_time_limit, --cross_time_limit, "
      "--hetero_time_limit) and FCL only up to 8 robots (--fcl_max_robots). --paper runs the "
      "paper's counts and limits (days on one core: shard it, see "
      "docs/reproducing-the-paper.md).");
  std::vector<char*> positional = absl::ParseCommandLine(argc, argv);
  return vamrmp::Main(std::vector<std::string>(positional.begin() + 1, positional.end()));
}
