#include "experiments/mbm_benchmark_lib.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "io/report_writer.h"
#include "experiments/summary_stats.h"
#include "experiments/timing.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"
#include "primitives/team.h"
#include "problems/mbm_problems.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

struct Method {
  std::string label, planner, backend;
};

absl::StatusOr<std::vector<Method>> ParseMethods(const std::vector<std::string>& labels) {
  std::vector<Method> out;
  for (const std::string& label : labels) {
    const std::vector<std::string> parts = absl::StrSplit(label, '/');
    if (parts.size() != 2 || parts[0].empty() || parts[1].empty()) {
      return absl::InvalidArgumentError(
          absl::StrFormat("method '%s' is not planner/backend (e.g. rrt_connect/vamrmp)", label));
    }
    if (absl::StatusOr<std::unique_ptr<Planner>> p = MakePlanner(parts[0]); !p.ok()) {
      return p.status();
    }
    const std::vector<std::string>& backends = ValidationBackendNames();
    if (std::find(backends.begin(), backends.end(), parts[1]) == backends.end()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "method '%s': unknown backend '%s' (known: %s)", label, parts[1],
          absl::StrJoin(backends, ", ")));
    }
    out.push_back({label, parts[0], parts[1]});
  }
  return out;
}

}  // namespace

absl::StatusOr<MbmBenchmarkResult> RunMbmBenchmark(const MbmBenchmarkOptions& o,
                                                   std::ostream* progress) {
  if (o.families.empty()) return absl::InvalidArgumentError("no problem families given");
  if (!(o.time_limit_seconds > 0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("time limit %g is not positive", o.time_limit_seconds));
  }
  if (o.max_problems < 0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("max_problems %d is negative", o.max_problems));
  }
  if (o.repeats < 1) {
    return absl::InvalidArgumentError(absl::StrFormat("repeats %d is not positive", o.repeats));
  }
  if (!(o.repeat_budget_seconds >= 0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("repeat budget %g s is negative", o.repeat_budget_seconds));
  }
  absl::StatusOr<std::vector<Method>> methods = ParseMethods(o.methods);
  if (!methods.ok()) return methods.status();

  const RobotModel panda = PandaModel();
  // Load every family before any trial: a bad file is found at once.
  std::vector<std::pair<std::string, std::vector<MbmProblem>>> families;
  for (const std::string& folder : o.families) {
    absl::StatusOr<std::vector<MbmProblem>> problems =
        LoadMbmFamily(folder, panda.description().joint_names);
    if (!problems.ok()) return problems.status();
    if (o.max_problems > 0 && problems->size() > std::size_t(o.max_problems)) {
      problems->resize(o.max_problems);
    }
    const std::string family = problems->front().name.substr(0, problems->front().name.find('/'));
    families.emplace_back(family, *std::move(problems));
  }

  MbmBenchmarkResult result;
  const auto wall_start = std::chrono::steady_clock::now();
  for (auto& [family, problems] : families) {
    int invalid = 0;
    for (MbmProblem& mbm : problems) {
      absl::StatusOr<std::shared_ptr<const Team>> team =
          Team::Create({{panda, Mount()}}, std::move(mbm.environment));
      if (!team.ok()) return team.status();
      const PlanningProblem problem{*team, {mbm.request.start}, {mbm.request.goal}};
      for (const Method& m : *methods) {
        absl::StatusOr<std::unique_ptr<Planner>> planner = MakePlanner(m.planner);
        absl::StatusOr<std::unique_ptr<ValidationBackend>> backend =
            MakeValidationBackend(m.backend, *team);
        if (!planner.ok()) return planner.status();
        if (!backend.ok()) return backend.status();
        const PlannerOptions plan_options{.seed = o.seed,
                                          .time_limit_seconds = o.time_limit_seconds};
        double cpu_start = ThreadCpuSeconds();
        const PlanResult r = (*planner)->Plan(problem, plan_options, **backend);
        std::vector<double> cpu_seconds = {ThreadCpuSeconds() - cpu_start};
        std::vector<double> seconds = {r.stats.wall_seconds};
        std::vector<double> primitive_seconds = {r.stats.primitives.total_seconds()};
        double spent = r.stats.wall_seconds;
        while (static_cast<int>(seconds.size()) < o.repeats && spent < o.repeat_budget_seconds) {
          cpu_start = ThreadCpuSeconds();
          const PlanResult again = (*planner)->Plan(problem, plan_options, **backend);
          const double cpu = ThreadCpuSeconds() - cpu_start;
          // A seeded search repeats itself; a time limit hit only on some
          // runs (a slow machine) would make the runs disagree: keep the first.
          if (again.status.code() != r.status.code() ||
              again.stats.primitives.total_calls() != r.stats.primitives.total_calls()) {
            result.notes.push_back(absl::StrFormat(
                "%s %s: run %d ended differently (%s) from the first; timed the runs before it",
                mbm.name, m.label, seconds.size() + 1, again.status.ToString()));
            break;
          }
          seconds.push_back(again.stats.wall_seconds);
          cpu_seconds.push_back(cpu);
          primitive_seconds.push_back(again.stats.primitives.total_seconds());
          spent += again.stats.wall_seconds;
        }
        MbmTrial t;
        t.family = family;
        t.problem = mbm.name;
        t.method = m.label;
        t.solved = r.solved();
        t.status = r.solved() ? "OK" : std::string(r.status.message());
        t.seconds = Median(seconds);
        t.cpu_seconds = Median(cpu_seconds);
        t.primitive_seconds = Median(primitive_seconds);
        t.runs = static_cast<int>(seconds.size());
        t.validity_checks = r.stats.primitives.total_calls();
        t.path_timesteps = r.solved() ? r.paths[0].size() : 0;
        if (r.solved() && o.check_solutions) {
          // Checked on the collision model the method planned with: the
          // exhaustive scalar sphere checker for the sphere backends, FCL on
          // the meshes for "fcl" (the two models disagree on ~1-3% of states,
          // so a mesh-valid path can touch the spheres and the other way
          // round).
          const std::string checker_name = m.backend == "fcl" ? "fcl" : "ss";
          absl::StatusOr<std::unique_ptr<ValidationBackend>> checker =
              MakeValidationBackend(checker_name, *team);
          if (!checker.ok()) return checker.status();
          const absl::Status check = CheckSolution(problem, r.paths, **checker);
          t.checked = check.ok();
          if (!check.ok()) {
            t.solved = false;
            t.status = "CHECK FAILED: " + std::string(check.message());
            result.notes.push_back(absl::StrFormat("%s %s: %s", mbm.name, m.label, t.status));
          }
        }
        if (r.status.code() == absl::StatusCode::kInvalidArgument) ++invalid;
        if (progress != nullptr) {
          *progress << absl::StrFormat("[mbm_benchmark] %s %s: %s in %s\n", mbm.name, m.label,
                                       t.solved ? "solved" : t.status, FormatSeconds(t.seconds));
        }
        result.trials.push_back(std::move(t));
      }
    }
    if (invalid > 0) {
      result.notes.push_back(absl::StrFormat(
          "%s: %d trials rejected the problem (start or goal in collision for that backend's "
          "model, or out of bounds)",
          family, invalid));
    }
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

PlannerBenchmarkResult ToPlannerBenchmarkResult(const MbmBenchmarkResult& r,
                                                const MbmBenchmarkOptions& o) {
  PlannerBenchmarkResult out;
  // The run's identity, as the planner benchmark's sweeps carry one (OMPL's
  // log needs a value): the options as text and their fingerprint.
  out.sweep = absl::StrFormat("mbm_benchmark; families=%s; methods=%s; time_limit=%g; seed=%d; "
                              "max_problems=%d; check=%d; repeats=%d; repeat_budget=%g",
                              absl::StrJoin(o.families, ","), absl::StrJoin(o.methods, ","),
                              o.time_limit_seconds, o.seed, o.max_problems, o.check_solutions,
                              o.repeats, o.repeat_budget_seconds);
  out.sweep_id = FingerprintHex(out.sweep);
  out.notes = r.notes;
  out.wall_seconds = r.wall_seconds;
  for (const MbmTrial& t : r.trials) {
    PlannerTrial p;
    const std::size_t slash = t.method.find('/');
    p.planner = t.method.substr(0, slash);
    p.backend = t.method.substr(slash + 1);
    p.scenario = t.family;
    // "family/0042" -> 42 (names are made by LoadMbmFamily, so the number parses).
    const std::size_t at = t.problem.rfind('/');
    if (!absl::SimpleAtoi(t.problem.substr(at + 1), &p.task)) p.task = -1;
    p.seed = o.seed;
    p.solved = t.solved;
    p.status = t.status;
    p.wall_seconds = t.seconds;
    p.primitive_seconds = t.primitive_seconds;
    p.primitive_calls = t.validity_checks;
    p.path_timesteps = t.path_timesteps;
    p.checked = t.checked;
    out.time_limits[t.family] = o.time_limit_seconds;
    out.trials.push_back(std::move(p));
  }
  out.trials_in_sweep = out.trials.size();
  return out;
}

MarkdownTable MbmSummaryTable(const MbmBenchmarkResult& r, const std::string& reference) {
  MarkdownTable table({"family", "method", "solved", "< 1 s", "median", "p95", "median CPU",
                       "median checks", absl::StrFormat("vs %s (pairs)", reference), "in CPU time"});
  std::vector<std::pair<std::string, std::string>> order;  // family, method
  std::map<std::pair<std::string, std::string>, std::vector<const MbmTrial*>> groups;
  std::map<std::pair<std::string, std::string>, const MbmTrial*> by_problem;  // problem, method
  for (const MbmTrial& t : r.trials) {
    const auto key = std::make_pair(t.family, t.method);
    if (groups.find(key) == groups.end()) order.push_back(key);
    groups[key].push_back(&t);
    by_problem[{t.problem, t.method}] = &t;
  }
  for (const auto& key : order) {
    const std::vector<const MbmTrial*>& trials = groups[key];
    std::vector<double> times, cpu_times, checks, ratios, cpu_ratios;
    int solved = 0, fast = 0;
    for (const MbmTrial* t : trials) {
      if (!t->solved) continue;
      ++solved;
      fast += t->seconds < 1.0;
      times.push_back(t->seconds);
      cpu_times.push_back(t->cpu_seconds);
      checks.push_back(double(t->validity_checks));
      const auto ref = by_problem.find({t->problem, reference});
      if (ref != by_problem.end() && ref->second->solved && key.second != reference) {
        ratios.push_back(ref->second->seconds / t->seconds);
        cpu_ratios.push_back(ref->second->cpu_seconds / t->cpu_seconds);
      }
    }
    const std::string speedup =
        ratios.empty() ? "-" : absl::StrFormat("%.0fx (%d)", Median(ratios), ratios.size());
    table.AddRow({key.first, key.second, absl::StrFormat("%d/%d", solved, trials.size()),
                  absl::StrFormat("%d", fast), FormatSeconds(Median(times)),
                  FormatSeconds(Percentile(times, 95)), FormatSeconds(Median(cpu_times)),
                  checks.empty() ? "-" : absl::StrFormat("%.0f", Median(checks)), speedup,
                  cpu_ratios.empty() ? "-" : absl::StrFormat("%.0fx", Median(cpu_ratios))});
  }
  return table;
}

}  // namespace vamrmp
