#include "experiments/planner_benchmark_lib.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>
#include <set>
#include <tuple>
#include <utility>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "experiments/summary_stats.h"
#include "experiments/timing.h"
#include "planners/solution_checker.h"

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

std::string CsvEscape(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string JsonEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += absl::StrFormat("\\u%04x", c);
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

absl::StatusOr<PlannerBenchmarkResult> RunPlannerBenchmark(const PlannerBenchmarkOptions& o,
                                                           std::ostream* progress) {
  const Clock::time_point start = Clock::now();
  PlannerBenchmarkResult result;
  if (o.planners.empty() || o.scenarios.empty() || o.backends.empty()) {
    return absl::InvalidArgumentError("no planners, scenarios or backends to run");
  }
  for (const std::string& p : o.planners) {
    if (absl::StatusOr<std::unique_ptr<Planner>> made = MakePlanner(p); !made.ok()) {
      return made.status();
    }
  }
  for (const ScenarioSpec& spec : o.scenarios) {
    absl::StatusOr<Scenario> scenario = MakeScenario(spec);
    if (!scenario.ok()) return scenario.status();
    auto limit = o.time_limit.find(spec.name);
    if (limit == o.time_limit.end() || !(limit->second > 0)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("no positive time limit for scenario '%s'", spec.name));
    }
    // The backends of this scenario, made once (they keep scratch buffers).
    std::vector<std::pair<std::string, std::unique_ptr<ValidationBackend>>> backends;
    for (const std::string& b : o.backends) {
      auto cap = o.max_robots_for_backend.find(b);
      if (cap != o.max_robots_for_backend.end() && cap->second >= 0 &&
          static_cast<int>(scenario->team->size()) > cap->second) {
        result.notes.push_back(absl::StrFormat("%s skipped on %s (more than %d robots)", b,
                                               scenario->label, cap->second));
        continue;
      }
      absl::StatusOr<std::unique_ptr<ValidationBackend>> made = o.make_backend(b, scenario->team);
      if (!made.ok()) return made.status();
      backends.emplace_back(b, *std::move(made));
    }
    std::unique_ptr<ValidationBackend> checker;
    if (o.check_solutions) {
      absl::StatusOr<std::unique_ptr<ValidationBackend>> made =
          o.make_backend(o.checker_backend, scenario->team);
      if (!made.ok()) return made.status();
      checker = *std::move(made);
    }
    std::vector<std::unique_ptr<Planner>> planners;
    for (const std::string& p : o.planners) {
      absl::StatusOr<PlannerParams> defaults = DefaultPlannerParams(p, spec.name);
      if (!defaults.ok()) return defaults.status();
      PlannerParams params = *std::move(defaults);
      if (auto it = o.param_overrides.find(p); it != o.param_overrides.end()) {
        for (const auto& [k, v] : it->second) params[k] = v;
      }
      absl::StatusOr<std::unique_ptr<Planner>> made = MakePlanner(p, params);
      if (!made.ok()) return made.status();
      planners.push_back(*std::move(made));
    }
    // (task, seed) pairs of this scenario.
    std::vector<std::pair<int, uint64_t>> runs;
    if (spec.name == "cage") {
      for (int t = 0; t < o.cage_tasks; ++t) {
        for (int s = 0; s < o.cage_seeds; ++s) runs.push_back({t, uint64_t(s)});
      }
    } else {
      const int seeds = spec.name == "cross" ? o.cross_seeds : o.hetero_seeds;
      for (int s = 0; s < seeds; ++s) runs.push_back({spec.name == "cross" ? 0 : s, uint64_t(s)});
    }
    int last_task = -1;
    Task task;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto [t, s] = runs[k];
      if (t != last_task) {
        absl::StatusOr<Task> sampled = SampleTask(*scenario, o.task_seed_base + t);
        if (!sampled.ok()) return sampled.status();
        task = *std::move(sampled);
        last_task = t;
      }
      const PlanningProblem problem{scenario->team, task.start, task.goal};
      PlannerOptions po;
      po.seed = o.seed_base + s;
      po.time_limit_seconds = limit->second;
      for (const std::unique_ptr<Planner>& planner : planners) {
        for (auto& [backend_name, backend] : backends) {
          const PlanResult r = planner->Plan(problem, po, *backend);
          PlannerTrial trial;
          trial.planner = planner->name();
          trial.scenario = scenario->label;
          trial.backend = backend_name;
          trial.task = t;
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
            if (o.check_solutions) {
              const absl::Status check = CheckSolution(problem, r.paths, *checker);
              trial.checked = check.ok();
              if (!check.ok()) {
                trial.solved = false;
                trial.status = "CHECK FAILED: " + check.ToString();
                result.notes.push_back(absl::StrFormat("%s %s %s task %d seed %d: %s",
                                                       trial.planner, trial.scenario, trial.backend,
                                                       t, po.seed, trial.status));
              }
            }
          }
          if (progress != nullptr) {
            *progress << absl::StrFormat(
                "[planner_benchmark] %s %s %s task %d seed %d (%d/%d): %s in %s, MV+FFC %.0f%%\n",
                trial.planner, trial.scenario, trial.backend, t, po.seed, k + 1, runs.size(),
                trial.solved ? "solved" : "failed", FormatSeconds(trial.wall_seconds),
                trial.wall_seconds > 0 ? 100 * trial.mv_ffc_seconds / trial.wall_seconds : 0.0);
            progress->flush();
          }
          result.trials.push_back(std::move(trial));
        }
      }
    }
  }
  result.wall_seconds = SecondsSince(start);
  return result;
}

MarkdownTable PlannerSummaryTable(const PlannerBenchmarkResult& r) {
  MarkdownTable table({"planner", "scenario", "backend", "solved", "< 1 s", "median runtime",
                       "MV+FFC %", "vs FCL: total / prim. (pairs)",
                       "vs SS: total / prim. (pairs)"});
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
    table.AddRow({std::get<0>(key), std::get<1>(key), backend,
                  absl::StrFormat("%d/%d", solved, trials.size()), absl::StrFormat("%d", under_1s),
                  FormatSeconds(Median(runtimes)),
                  shares.empty() ? "-" : absl::StrFormat("%.0f", 100 * Median(shares)), vs("fcl"),
                  vs("ss")});
  }
  return table;
}

absl::Status WritePlannerTrialsCsv(const PlannerBenchmarkResult& r, const std::string& path) {
  std::ofstream out(path);
  if (!out) return absl::InvalidArgumentError(absl::StrFormat("cannot write '%s'", path));
  out << "planner,scenario,backend,task,seed,solved,checked,wall_s,mv_ffc_s,primitive_s,"
         "iterations,nodes,primitive_calls,path_timesteps,status\n";
  for (const PlannerTrial& t : r.trials) {
    out << absl::StrFormat("%s,%s,%s,%d,%d,%d,%d,%.9g,%.9g,%.9g,%d,%d,%d,%d,%s\n", t.planner,
                           t.scenario, t.backend, t.task, t.seed, t.solved, t.checked,
                           t.wall_seconds, t.mv_ffc_seconds, t.primitive_seconds, t.iterations,
                           t.nodes, t.primitive_calls, t.path_timesteps, CsvEscape(t.status));
  }
  if (!out) return absl::InternalError(absl::StrFormat("writing '%s' failed", path));
  return absl::OkStatus();
}

absl::Status WritePlannerTrialsJson(const PlannerBenchmarkResult& r, const std::string& path) {
  std::ofstream out(path);
  if (!out) return absl::InvalidArgumentError(absl::StrFormat("cannot write '%s'", path));
  out << "{\n  \"notes\": [";
  for (std::size_t k = 0; k < r.notes.size(); ++k) {
    out << (k ? ", " : "") << "\"" << JsonEscape(r.notes[k]) << "\"";
  }
  out << "],\n  \"wall_seconds\": " << r.wall_seconds << ",\n  \"trials\": [\n";
  for (std::size_t k = 0; k < r.trials.size(); ++k) {
    const PlannerTrial& t = r.trials[k];
    out << absl::StrFormat(
        "    {\"planner\": \"%s\", \"scenario\": \"%s\", \"backend\": \"%s\", \"task\": %d, "
        "\"seed\": %d, \"solved\": %s, \"checked\": %s, \"wall_s\": %.9g, \"mv_ffc_s\": %.9g, "
        "\"primitive_s\": %.9g, \"iterations\": %d, \"nodes\": %d, \"primitive_calls\": %d, "
        "\"path_timesteps\": %d, \"status\": \"%s\"}%s\n",
        t.planner, t.scenario, t.backend, t.task, t.seed, t.solved ? "true" : "false",
        t.checked ? "true" : "false", t.wall_seconds, t.mv_ffc_seconds, t.primitive_seconds,
        t.iterations, t.nodes, t.primitive_calls, t.path_timesteps, JsonEscape(t.status),
        k + 1 < r.trials.size() ? "," : "");
  }
  out << "  ]\n}\n";
  if (!out) return absl::InternalError(absl::StrFormat("writing '%s' failed", path));
  return absl::OkStatus();
}

}  // namespace vamrmp
