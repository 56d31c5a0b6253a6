#include "experiments/planner_benchmark_lib.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>
#include <set>
#include <tuple>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "io/report_writer.h"
#include "experiments/summary_stats.h"
#include "experiments/timing.h"
#include "planners/solution_checker.h"
#include "primitives/baselines/mesh_certifier.h"

namespace vamrmp {
namespace {

struct TrialKey {
  std::string planner, scenario;
  int task;
  uint64_t seed;
  bool operator<(const TrialKey& o) const {
    return std::tie(planner, scenario, task, seed) <
           std::tie(o.planner, o.scenario, o.task, o.seed);
  }
};

// Paired geometric mean of reference / backend over trials both solved.
struct Speedup {
  double total = NAN, primitive = NAN;
  int pairs = 0;
};

Speedup PairedSpeedup(const std::vector<const PlannerTrial*>& mine,
                      const std::map<TrialKey, const PlannerTrial*>& reference) {
  double log_total = 0, log_prim = 0;
  int n = 0, n_prim = 0;
  for (const PlannerTrial* t : mine) {
    if (!t->solved) continue;
    auto it = reference.find({t->planner, t->scenario, t->task, t->seed});
    if (it == reference.end() || !it->second->solved) continue;
    log_total += std::log(it->second->wall_seconds / t->wall_seconds);
    ++n;
    if (t->primitive_seconds > 0 && it->second->primitive_seconds > 0) {
      log_prim += std::log(it->second->primitive_seconds / t->primitive_seconds);
      ++n_prim;
    }
  }
  Speedup s;
  s.pairs = n;
  if (n > 0) s.total = std::exp(log_total / n);
  if (n_prim > 0) s.primitive = std::exp(log_prim / n_prim);
  return s;
}

std::string SpeedupCell(const Speedup& s) {
  if (s.pairs == 0) return "-";
  return absl::StrFormat("%.1fx / %.1fx (%d)", s.total, s.primitive, s.pairs);
}

}  // namespace

std::string TrialSpec::Key() const {
  return absl::StrFormat("%s/%s/%s/%d/%d", planner, scenario, backend, task, seed);
}

std::string PlannerTrial::Key() const {
  return TrialSpec{planner, scenario, backend, task, seed}.Key();
}

namespace {

// The registry's defaults for the scenario family with the options'
// overrides on top; kInvalidArgument for an unknown planner or family.
absl::StatusOr<PlannerParams> EffectiveParams(const PlannerBenchmarkOptions& o,
                                              const std::string& planner,
                                              const std::string& scenario) {
  absl::StatusOr<PlannerParams> params = DefaultPlannerParams(planner, scenario);
  if (!params.ok()) return params.status();
  if (auto it = o.param_overrides.find(planner); it != o.param_overrides.end()) {
    for (const auto& [k, v] : it->second) (*params)[k] = v;
  }
  return params;
}

// "; panda_spheres=NAME,..." when a scenario's Pandas are not VAMP's
// spheres (so old sweeps keep their ids).
std::string PandaSpheresOf(const PlannerBenchmarkOptions& o) {
  std::vector<std::string> names;
  bool other = false;
  for (const ScenarioSpec& s : o.scenarios) {
    names.push_back(PandaSpheresName(s.panda_spheres));
    other = other || s.panda_spheres != PandaSpheres::kVamp59;
  }
  return other ? absl::StrCat("; panda_spheres=", absl::StrJoin(names, ",")) : "";
}

}  // namespace

std::string SweepDescription(const PlannerBenchmarkOptions& o) {
  std::vector<std::string> scenarios, limits, caps, params;
  for (const ScenarioSpec& s : o.scenarios) {
    scenarios.push_back(absl::StrFormat("%s-%d%s", s.name, s.size, s.obstacles ? "" : "-empty"));
  }
  for (const auto& [name, limit] : o.time_limit)
    limits.push_back(absl::StrFormat("%s:%g", name, limit));
  for (const auto& [name, cap] : o.max_robots_for_backend)
    caps.push_back(absl::StrFormat("%s:%d", name, cap));
  // The parameters every planner runs with, per scenario family in the
  // sweep: defaults and overrides, so a change of either is another sweep.
  std::set<std::string> families;
  for (const ScenarioSpec& s : o.scenarios) families.insert(s.name);
  for (const std::string& planner : o.planners) {
    for (const std::string& family : families) {
      absl::StatusOr<PlannerParams> effective = EffectiveParams(o, planner, family);
      if (!effective.ok()) {  // ListTrials rejects the sweep; the text stays deterministic
        params.push_back(absl::StrFormat("%s@%s:%s", planner, family, effective.status().message()));
        continue;
      }
      for (const auto& [k, v] : *effective) {
        params.push_back(absl::StrFormat("%s@%s.%s=%.17g", planner, family, k, v));
      }
    }
  }
  // Per-label counts only when given, so sweeps without them keep their id.
  const std::string per_label =
      o.trials_for_label.empty() ? ""
                                 : absl::StrCat(",", FormatTrialsForLabel(o.trials_for_label));
  return absl::StrFormat(
      "planner_benchmark v2; planners=%s; scenarios=%s; backends=%s; time_limits=%s; "
      "trials=cage:%dx%d,cross:%d,hetero:%d%s; task_seed=%d; seed=%d; max_robots=%s; params=%s; "
      "check=%d; checker=%s",
      absl::StrJoin(o.planners, ","), absl::StrJoin(scenarios, ","), absl::StrJoin(o.backends, ","),
      absl::StrJoin(limits, ","), o.cage_tasks, o.cage_seeds, o.cross_seeds, o.hetero_seeds,
      per_label, o.task_seed_base, o.seed_base, absl::StrJoin(caps, ","),
      absl::StrJoin(params, ","), o.check_solutions, o.checker_backend) +
         (o.certify.empty() ? "" : absl::StrCat("; certify=", o.certify)) + PandaSpheresOf(o);
}

absl::StatusOr<std::map<std::string, PlannerBenchmarkOptions::Trials>> ParseTrialsForLabel(
    const std::string& text) {
  std::map<std::string, PlannerBenchmarkOptions::Trials> out;
  for (absl::string_view entry : absl::StrSplit(text, ',', absl::SkipEmpty())) {
    const std::vector<absl::string_view> kv = absl::StrSplit(entry, absl::MaxSplits('=', 1));
    const auto bad = [&](absl::string_view why) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "'%s' is not LABEL=TASKSxSEEDS (cage) or LABEL=SEEDS: %s", entry, why));
    };
    if (kv.size() != 2 || kv[0].empty()) return bad("no label");
    PlannerBenchmarkOptions::Trials t;
    const std::vector<absl::string_view> counts = absl::StrSplit(kv[1], 'x');
    const bool cage = absl::StartsWith(kv[0], "cage-");
    if (counts.size() != (cage ? 2u : 1u)) {
      return bad(cage ? "a cage needs tasks x seeds" : "only cage scenarios have tasks x seeds");
    }
    if (!absl::SimpleAtoi(counts.back(), &t.seeds) ||
        (cage && !absl::SimpleAtoi(counts.front(), &t.tasks)) || t.seeds < 1 || t.tasks < 1) {
      return bad("counts must be positive integers");
    }
    if (!out.emplace(std::string(kv[0]), t).second) return bad("the label is given twice");
  }
  return out;
}

std::string FormatTrialsForLabel(
    const std::map<std::string, PlannerBenchmarkOptions::Trials>& trials) {
  std::vector<std::string> parts;
  for (const auto& [label, t] : trials) {
    parts.push_back(absl::StartsWith(label, "cage-")
                        ? absl::StrFormat("%s=%dx%d", label, t.tasks, t.seeds)
                        : absl::StrFormat("%s=%d", label, t.seeds));
  }
  return absl::StrJoin(parts, ",");
}

std::string SweepId(const PlannerBenchmarkOptions& o) {
  return FingerprintHex(SweepDescription(o));
}

namespace {

// The (task, seed index) pairs of a scenario, in run order: its family's
// counts, or its label's from trials_for_label.
std::vector<std::pair<int, uint64_t>> ScenarioRuns(const PlannerBenchmarkOptions& o,
                                                   const std::string& name,
                                                   const std::string& label) {
  std::vector<std::pair<int, uint64_t>> runs;
  auto given = o.trials_for_label.find(label);
  const bool own = given != o.trials_for_label.end();
  if (name == "cage") {
    const int tasks = own ? given->second.tasks : o.cage_tasks;
    const int seeds = own ? given->second.seeds : o.cage_seeds;
    for (int t = 0; t < tasks; ++t) {
      for (int s = 0; s < seeds; ++s) runs.push_back({t, uint64_t(s)});
    }
  } else {
    const int seeds = own ? given->second.seeds : name == "cross" ? o.cross_seeds : o.hetero_seeds;
    for (int s = 0; s < seeds; ++s) runs.push_back({name == "cross" ? 0 : s, uint64_t(s)});
  }
  return runs;
}

double PathLength(const PathSet& paths) {
  double length = 0;
  for (const RobotPath& p : paths) {
    const absl::Span<const float> x = p.states();
    const std::size_t d = static_cast<std::size_t>(p.dimension());
    for (std::size_t t = 1; t < p.size(); ++t) {
      double sq = 0;
      for (std::size_t j = 0; j < d; ++j) {
        const double delta = double(x[t * d + j]) - double(x[(t - 1) * d + j]);
        sq += delta * delta;
      }
      length += std::sqrt(sq);
    }
  }
  return length;
}

// One plan of `problem`, measured, and checked on `checker` when given (a
// failed check makes the trial unsolved with a "CHECK FAILED" status). The
// caller fills in scenario, backend and task.
PlannerTrial RunOneTrial(Planner& planner, const PlanningProblem& problem,
                         const PlannerOptions& po, ValidationBackend& backend,
                         ValidationBackend* checker, MeshCertifier* certifier,
                         std::string* certify_failure, PathSet* paths = nullptr) {
  PlanResult r = planner.Plan(problem, po, backend);
  PlannerTrial trial;
  trial.planner = planner.name();
  trial.seed = po.seed;
  trial.solved = r.solved();
  trial.status = r.status.ok() ? "OK" : r.status.ToString();
  trial.wall_seconds = r.stats.wall_seconds;
  trial.mv_ffc_seconds = r.stats.primitives.mv_ffc_seconds();
  trial.primitive_seconds = r.stats.primitives.total_seconds();
  trial.iterations = r.stats.iterations;
  trial.nodes = r.stats.nodes;
  trial.primitive_calls = r.stats.primitives.total_calls();
  if (r.solved()) {
    trial.path_timesteps = r.paths[0].size();
    trial.path_length = PathLength(r.paths);
    if (checker != nullptr) {
      const absl::Status check = CheckSolution(problem, r.paths, *checker);
      trial.checked = check.ok();
      if (!check.ok()) {
        trial.solved = false;
        trial.status = "CHECK FAILED: " + check.ToString();
      }
    }
    if (certifier != nullptr && trial.solved) {
      const absl::StatusOr<MeshCertificate> c = certifier->Certify(r.paths);
      trial.certified = c.ok() && c->mesh_valid;
      if (!*trial.certified) *certify_failure = c.ok() ? c->ToString() : c.status().ToString();
    }
  }
  if (paths != nullptr && r.solved()) *paths = std::move(r.paths);
  return trial;
}

// The certifier of `team` when the options ask for one (else null).
absl::StatusOr<std::unique_ptr<MeshCertifier>> MakeCertifier(const PlannerBenchmarkOptions& o,
                                                             std::shared_ptr<const Team> team) {
  if (o.certify.empty()) return std::unique_ptr<MeshCertifier>();
  absl::StatusOr<MeshCertifier> c = MeshCertifier::Create(std::move(team));
  if (!c.ok()) return c.status();
  return std::make_unique<MeshCertifier>(*std::move(c));
}

absl::Status CheckCertify(const PlannerBenchmarkOptions& o) {
  if (o.certify.empty() || o.certify == "fcl") return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrFormat("certify '%s': the only certifier is 'fcl' (meshes)", o.certify));
}

}  // namespace

absl::StatusOr<TrialList> ListTrials(const PlannerBenchmarkOptions& o) {
  if (o.planners.empty() || o.scenarios.empty() || o.backends.empty()) {
    return absl::InvalidArgumentError("no planners, scenarios or backends to run");
  }
  if (absl::Status s = CheckCertify(o); !s.ok()) return s;
  if (o.cage_tasks <= 0 || o.cage_seeds <= 0 || o.cross_seeds <= 0 || o.hetero_seeds <= 0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "trial counts must be positive (cage %d tasks x %d seeds, cross %d, hetero %d)",
        o.cage_tasks, o.cage_seeds, o.cross_seeds, o.hetero_seeds));
  }
  for (const std::string& p : o.planners) {
    if (absl::StatusOr<std::unique_ptr<Planner>> made = MakePlanner(p); !made.ok()) {
      return made.status();
    }
  }
  const std::vector<std::string>& known = ValidationBackendNames();
  for (const std::string& b : o.backends) {
    if (std::find(known.begin(), known.end(), b) == known.end()) {
      return absl::InvalidArgumentError(
          absl::StrFormat("unknown backend '%s' (known: %s)", b, absl::StrJoin(known, ", ")));
    }
  }
  TrialList list;
  std::set<std::string> labels;
  for (const ScenarioSpec& spec : o.scenarios) {
    absl::StatusOr<Scenario> scenario = MakeScenario(spec);
    if (!scenario.ok()) return scenario.status();
    if (!labels.insert(scenario->label).second) {
      return absl::InvalidArgumentError(
          absl::StrFormat("scenario '%s' is listed twice", scenario->label));
    }
    auto limit = o.time_limit.find(spec.name);
    if (limit == o.time_limit.end() || !(limit->second > 0)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("no positive time limit for scenario '%s'", spec.name));
    }
    std::vector<std::string> backends;
    for (const std::string& b : o.backends) {
      auto cap = o.max_robots_for_backend.find(b);
      if (cap != o.max_robots_for_backend.end() && cap->second >= 0 &&
          static_cast<int>(scenario->team->size()) > cap->second) {
        list.notes.push_back(absl::StrFormat("%s skipped on %s (more than %d robots)", b,
                                             scenario->label, cap->second));
        continue;
      }
      backends.push_back(b);
    }
    for (const auto& [t, s] : ScenarioRuns(o, spec.name, scenario->label)) {
      for (const std::string& p : o.planners) {
        for (const std::string& b : backends) {
          list.trials.push_back({p, scenario->label, b, t, o.seed_base + s});
        }
      }
    }
  }
  for (const auto& [label, t] : o.trials_for_label) {
    if (!labels.count(label)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "trial counts are given for scenario '%s', which is not in the sweep (%s)", label,
          absl::StrJoin(labels, ", ")));
    }
    if (t.tasks < 1 || t.seeds < 1 || (t.tasks != 1 && !absl::StartsWith(label, "cage-"))) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "trial counts of '%s': %d tasks x %d seeds (positive; tasks only for cage scenarios)",
          label, t.tasks, t.seeds));
    }
  }
  return list;
}

absl::StatusOr<PlannerBenchmarkResult> RunPlannerBenchmark(const PlannerBenchmarkOptions& o,
                                                           std::ostream* progress,
                                                           const PlannerBenchmarkHooks& hooks) {
  const Clock::time_point start = Clock::now();
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "shard %d of %d: the index must be in [0, shard_count) and shard_count >= 1", o.shard_index,
        o.shard_count));
  }
  absl::StatusOr<TrialList> list = ListTrials(o);
  if (!list.ok()) return list.status();
  PlannerBenchmarkResult result;
  result.sweep_id = SweepId(o);
  result.sweep = SweepDescription(o);
  result.trials_in_sweep = list->trials.size();
  result.notes = list->notes;
  // This shard's trials that are still to run, grouped by scenario label.
  std::map<std::string, std::vector<const TrialSpec*>> todo;
  std::size_t total = 0;
  for (std::size_t k = 0; k < list->trials.size(); ++k) {
    const TrialSpec& spec = list->trials[k];
    if (static_cast<int>(k % o.shard_count) != o.shard_index) continue;
    if (hooks.skip != nullptr && hooks.skip->count(spec.Key())) continue;
    todo[spec.scenario].push_back(&spec);
    ++total;
  }
  std::size_t done = 0;
  for (const ScenarioSpec& spec : o.scenarios) {
    absl::StatusOr<Scenario> scenario = MakeScenario(spec);
    if (!scenario.ok()) return scenario.status();
    const double limit = o.time_limit.at(spec.name);
    result.time_limits[scenario->label] = limit;
    auto mine = todo.find(scenario->label);
    if (mine == todo.end()) continue;
    // The backends and planners of this scenario, made once (they keep
    // scratch buffers).
    std::map<std::string, std::unique_ptr<ValidationBackend>> backends;
    std::map<std::string, std::unique_ptr<Planner>> planners;
    for (const TrialSpec* t : mine->second) {
      if (!backends.count(t->backend)) {
        absl::StatusOr<std::unique_ptr<ValidationBackend>> made =
            o.make_backend(t->backend, scenario->team);
        if (!made.ok()) return made.status();
        backends[t->backend] = *std::move(made);
      }
      if (!planners.count(t->planner)) {
        const std::string& p = t->planner;
        absl::StatusOr<PlannerParams> params = EffectiveParams(o, p, spec.name);
        if (!params.ok()) return params.status();
        absl::StatusOr<std::unique_ptr<Planner>> made = MakePlanner(p, *params);
        if (!made.ok()) return made.status();
        planners[p] = *std::move(made);
      }
    }
    std::unique_ptr<ValidationBackend> checker;
    if (o.check_solutions) {
      absl::StatusOr<std::unique_ptr<ValidationBackend>> made =
          o.make_backend(o.checker_backend, scenario->team);
      if (!made.ok()) return made.status();
      checker = *std::move(made);
    }
    absl::StatusOr<std::unique_ptr<MeshCertifier>> certifier = MakeCertifier(o, scenario->team);
    if (!certifier.ok()) return certifier.status();
    int last_task = -1;
    Task task;
    for (const TrialSpec* spec_trial : mine->second) {
      const int t = spec_trial->task;
      if (t != last_task) {
        absl::StatusOr<Task> sampled = SampleTask(*scenario, o.task_seed_base + t);
        if (!sampled.ok()) return sampled.status();
        task = *std::move(sampled);
        last_task = t;
      }
      const PlanningProblem problem{scenario->team, task.start, task.goal};
      PlannerOptions po;
      po.seed = spec_trial->seed;
      po.time_limit_seconds = limit;
      Planner& planner = *planners[spec_trial->planner];
      PathSet paths;
      std::string certify_failure;
      PlannerTrial trial =
          RunOneTrial(planner, problem, po, *backends[spec_trial->backend], checker.get(),
                      certifier->get(), &certify_failure, hooks.on_paths ? &paths : nullptr);
      trial.scenario = scenario->label;
      trial.backend = spec_trial->backend;
      trial.task = t;
      if (absl::StartsWith(trial.status, "CHECK FAILED")) {
        result.notes.push_back(CheckFailureNote(trial));
      }
      if (!certify_failure.empty()) {
        result.notes.push_back(CertifyFailureNote(trial, certify_failure));
      }
      ++done;
      if (progress != nullptr) {
        *progress << absl::StrFormat(
            "[planner_benchmark] %s %s %s task %d seed %d (%d/%d): %s in %s, MV+FFC %.0f%%\n",
            trial.planner, trial.scenario, trial.backend, t, po.seed, done, total,
            trial.solved ? "solved" : "failed", FormatSeconds(trial.wall_seconds),
            trial.wall_seconds > 0 ? 100 * trial.mv_ffc_seconds / trial.wall_seconds : 0.0);
        progress->flush();
      }
      if (hooks.on_trial) {
        if (absl::Status s = hooks.on_trial(trial); !s.ok()) return s;
      }
      if (hooks.on_paths) {
        if (absl::Status s = hooks.on_paths(trial, problem, paths); !s.ok()) return s;
      }
      result.trials.push_back(std::move(trial));
    }
  }
  result.wall_seconds = SecondsSince(start);
  return result;
}

MarkdownTable PlannerSummaryTable(const PlannerBenchmarkResult& r) {
  const bool certified = std::any_of(r.trials.begin(), r.trials.end(),
                                     [](const PlannerTrial& t) { return t.certified.has_value(); });
  std::vector<std::string> header = {"planner", "scenario", "backend", "solved", "< 1 s",
                                     "median runtime", "MV+FFC %", "vs FCL: total / prim. (pairs)",
                                     "vs SS: total / prim. (pairs)"};
  if (certified) header.push_back("certified");
  MarkdownTable table(header);
  std::map<std::string, std::map<TrialKey, const PlannerTrial*>> by_backend;
  // Configurations in the order they ran.
  std::vector<std::tuple<std::string, std::string, std::string>> order;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const PlannerTrial*>>
      groups;
  for (const PlannerTrial& t : r.trials) {
    by_backend[t.backend][{t.planner, t.scenario, t.task, t.seed}] = &t;
    const auto key = std::make_tuple(t.planner, t.scenario, t.backend);
    if (groups.find(key) == groups.end()) order.push_back(key);
    groups[key].push_back(&t);
  }
  // Rows grouped by planner, then scenario (first appearance), then backend.
  std::stable_sort(order.begin(), order.end(),
                   [&](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  for (const auto& key : order) {
    const std::vector<const PlannerTrial*>& trials = groups[key];
    int solved = 0, under_1s = 0;
    std::vector<double> runtimes, shares;
    for (const PlannerTrial* t : trials) {
      if (!t->solved) continue;
      ++solved;
      if (t->wall_seconds < 1.0) ++under_1s;
      runtimes.push_back(t->wall_seconds);
      shares.push_back(t->wall_seconds > 0 ? t->mv_ffc_seconds / t->wall_seconds : 0);
    }
    const std::string& backend = std::get<2>(key);
    auto vs = [&](const std::string& ref) {
      if (ref == backend || by_backend.find(ref) == by_backend.end()) return std::string("-");
      return SpeedupCell(PairedSpeedup(trials, by_backend[ref]));
    };
    std::vector<std::string> row = {
        std::get<0>(key), std::get<1>(key), backend,
        absl::StrFormat("%d/%d", solved, trials.size()), absl::StrFormat("%d", under_1s),
        FormatSeconds(Median(runtimes)),
        shares.empty() ? "-" : absl::StrFormat("%.0f", 100 * Median(shares)), vs("fcl"),
        vs("ss")};
    if (certified) {
      int asked = 0, valid = 0;
      for (const PlannerTrial* t : trials) {
        if (!t->certified.has_value()) continue;
        ++asked;
        valid += *t->certified ? 1 : 0;
      }
      row.push_back(asked == 0 ? "-" : absl::StrFormat("%d/%d", valid, asked));
    }
    table.AddRow(std::move(row));
  }
  return table;
}

absl::Status WritePlannerTrialsCsv(const PlannerBenchmarkResult& r, const std::string& path) {
  std::string out =
      "planner,scenario,backend,task,seed,solved,checked,wall_s,mv_ffc_s,primitive_s,"
      "iterations,nodes,primitive_calls,path_timesteps,path_length,status,certified\n";
  for (const PlannerTrial& t : r.trials) {
    out +=
        CsvRow({t.planner, t.scenario, t.backend, absl::StrCat(t.task), absl::StrCat(t.seed),
                absl::StrCat(int(t.solved)), absl::StrCat(int(t.checked)),
                absl::StrFormat("%.9g", t.wall_seconds), absl::StrFormat("%.9g", t.mv_ffc_seconds),
                absl::StrFormat("%.9g", t.primitive_seconds), absl::StrCat(t.iterations),
                absl::StrCat(t.nodes), absl::StrCat(t.primitive_calls),
                absl::StrCat(t.path_timesteps), absl::StrFormat("%.9g", t.path_length), t.status,
                t.certified.has_value() ? absl::StrCat(int(*t.certified)) : ""});
    out += '\n';
  }
  return WriteWholeFile(path, out);
}

std::string CheckFailureNote(const PlannerTrial& t) {
  return absl::StrFormat("%s %s %s task %d seed %d: %s", t.planner, t.scenario, t.backend, t.task,
                         t.seed, t.status);
}

std::string CertifyFailureNote(const PlannerTrial& t, const std::string& what) {
  return absl::StrFormat("%s %s %s task %d seed %d: %s", t.planner, t.scenario, t.backend, t.task,
                         t.seed, what);
}

std::string PlannerTrialJson(const PlannerTrial& t) {
  return absl::StrFormat(
      "{\"planner\": %s, \"scenario\": %s, \"backend\": %s, \"task\": %d, \"seed\": %d, "
      "\"solved\": %s, \"checked\": %s, \"wall_s\": %s, \"mv_ffc_s\": %s, \"primitive_s\": %s, "
      "\"iterations\": %d, \"nodes\": %d, \"primitive_calls\": %d, \"path_timesteps\": %d, "
      "\"path_length\": %s, \"status\": %s, \"certified\": %s}",
      JsonString(t.planner), JsonString(t.scenario), JsonString(t.backend), t.task, t.seed,
      t.solved ? "true" : "false", t.checked ? "true" : "false", JsonNumber(t.wall_seconds),
      JsonNumber(t.mv_ffc_seconds), JsonNumber(t.primitive_seconds), t.iterations, t.nodes,
      t.primitive_calls, t.path_timesteps, JsonNumber(t.path_length), JsonString(t.status),
      t.certified.has_value() ? (*t.certified ? "true" : "false") : "null");
}

absl::Status WritePlannerTrialsJson(const PlannerBenchmarkResult& r, const std::string& path) {
  std::string out = "{\n  \"experiment\": \"planner_benchmark\",\n";
  absl::StrAppend(&out, "  \"sweep_id\": ", JsonString(r.sweep_id),
                  ",\n  \"sweep\": ", JsonString(r.sweep),
                  ",\n  \"trials_in_sweep\": ", r.trials_in_sweep, ",\n");
  out += "  \"time_limits\": {";
  bool first = true;
  for (const auto& [label, limit] : r.time_limits) {
    absl::StrAppend(&out, first ? "" : ", ", JsonString(label), ": ", JsonNumber(limit));
    first = false;
  }
  out += "},\n  \"notes\": [";
  for (std::size_t k = 0; k < r.notes.size(); ++k) {
    absl::StrAppend(&out, k ? ", " : "", JsonString(r.notes[k]));
  }
  absl::StrAppend(&out, "],\n  \"wall_seconds\": ", JsonNumber(r.wall_seconds),
                  ",\n  \"trials\": [\n");
  for (std::size_t k = 0; k < r.trials.size(); ++k) {
    absl::StrAppend(&out, "    ", PlannerTrialJson(r.trials[k]),
                    k + 1 < r.trials.size() ? ",\n" : "\n");
  }
  out += "  ]\n}\n";
  return WriteWholeFile(path, out);
}

absl::StatusOr<PlannerBenchmarkResult> RunProblemBenchmark(const PlanningProblem& problem,
                                                           const ProblemBenchmarkOptions& p,
                                                           const PlannerBenchmarkOptions& o,
                                                           std::ostream* progress) {
  const Clock::time_point start = Clock::now();
  if (problem.team == nullptr) return absl::InvalidArgumentError("the problem has no team");
  if (!(p.time_limit_seconds > 0) || p.seeds < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "problem benchmark: time limit %g and seeds %d must be positive", p.time_limit_seconds,
        p.seeds));
  }
  if (o.planners.empty() || o.backends.empty()) {
    return absl::InvalidArgumentError("no planners or backends to run");
  }
  if (absl::Status s = CheckCertify(o); !s.ok()) return s;
  std::vector<std::unique_ptr<Planner>> planners;
  for (const std::string& name : o.planners) {
    absl::StatusOr<PlannerParams> params = EffectiveParams(o, name, p.family);
    if (!params.ok()) return params.status();
    absl::StatusOr<std::unique_ptr<Planner>> made = MakePlanner(name, *params);
    if (!made.ok()) return made.status();
    planners.push_back(*std::move(made));
  }
  std::vector<std::unique_ptr<ValidationBackend>> backends;
  for (const std::string& b : o.backends) {
    absl::StatusOr<std::unique_ptr<ValidationBackend>> made = o.make_backend(b, problem.team);
    if (!made.ok()) return made.status();
    backends.push_back(*std::move(made));
  }
  std::unique_ptr<ValidationBackend> checker;
  if (o.check_solutions) {
    absl::StatusOr<std::unique_ptr<ValidationBackend>> made =
        o.make_backend(o.checker_backend, problem.team);
    if (!made.ok()) return made.status();
    checker = *std::move(made);
  }
  absl::StatusOr<std::unique_ptr<MeshCertifier>> certifier = MakeCertifier(o, problem.team);
  if (!certifier.ok()) return certifier.status();
  PlannerBenchmarkResult result;
  result.time_limits[p.label] = p.time_limit_seconds;
  const std::size_t total = planners.size() * backends.size() * std::size_t(p.seeds);
  for (int s = 0; s < p.seeds; ++s) {
    PlannerOptions po;
    po.seed = o.seed_base + uint64_t(s);
    po.time_limit_seconds = p.time_limit_seconds;
    for (const std::unique_ptr<Planner>& planner : planners) {
      for (std::size_t b = 0; b < backends.size(); ++b) {
        std::string certify_failure;
        PlannerTrial trial = RunOneTrial(*planner, problem, po, *backends[b], checker.get(),
                                         certifier->get(), &certify_failure);
        trial.scenario = p.label;
        trial.backend = o.backends[b];
        if (absl::StartsWith(trial.status, "CHECK FAILED")) {
          result.notes.push_back(CheckFailureNote(trial));
        }
        if (!certify_failure.empty()) {
          result.notes.push_back(CertifyFailureNote(trial, certify_failure));
        }
        if (progress != nullptr) {
          *progress << absl::StrFormat("[planner_benchmark] %s %s %s seed %d (%d/%d): %s in %s\n",
                                       trial.planner, trial.scenario, trial.backend, po.seed,
                                       result.trials.size() + 1, total,
                                       trial.solved ? "solved" : "failed",
                                       FormatSeconds(trial.wall_seconds));
        }
        result.trials.push_back(std::move(trial));
      }
    }
  }
  result.wall_seconds = SecondsSince(start);
  return result;
}

}  // namespace vamrmp
