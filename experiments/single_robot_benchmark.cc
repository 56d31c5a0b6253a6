// Single-robot speed, where the field's best SIMD planner sets the bar: our
// RRT-Connect on a fixed set of random valid queries in the Panda Cage (one
// Panda at the +x floor mount, the cage's cylinders; endpoints uniform
// configurations free of the cage and the arm, or with --endpoints=tcp_in_cage
// also with the tool centre point inside the cage as the cage scenario draws
// them) and random straight motions between valid states validated from
// their endpoints (and, for the comparison with planners that validate at a
// coarser resolution, the same motions on a coarser grid as paths), on each
// backend in one run; optionally the same planner on MotionBenchMaker
// families (the focused form of //experiments:mbm_benchmark: our planner
// only, every problem timed as the median of repeats).
//
//   bazel run //experiments:single_robot_benchmark                  # 50 queries, 1000 motions
//   bazel run //experiments:single_robot_benchmark -- --ranges=1,1.5,2,3   # range sweep
//   F=third_party/mbm_panda/box_panda                                # one family, ours only
//   bazel run //experiments:single_robot_benchmark -- --families=$F --backends=vamrmp
//
// Markdown tables on stdout: per range and backend, solved, median, p95 and
// mean planning time (the whole Plan() call), the median in thread CPU time
// (which waits for a core on a loaded machine do not inflate), the medians of
// validity checks (backend calls), states checked and solution timesteps, the
// median share of time in the backend, and the median paired speedup over the
// last backend listed, in CPU time (a loaded machine preempts the long
// baseline runs more, inflating wall-time ratios); per backend the mean time
// of one motion. Every solution is re-checked by the independent checker
// (exhaustive scalar spheres), and the paths of every backend are compared
// with the first one's (a seed must give the same path on every sphere
// backend).
#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "experiments/certified_windows_flag.h"
#include "experiments/markdown_table.h"
#include "experiments/single_robot_benchmark_lib.h"
#include "experiments/summary_stats.h"
#include "planners/rrt_connect.h"
#include "planners/search_context.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"
#include "problems/mbm_problems.h"
#include "robots/panda.h"

ABSL_FLAG(int, queries, 50, "random valid cage queries (0: none)");
ABSL_FLAG(uint64_t, query_seed, 1, "seed of the query and motion set");
ABSL_FLAG(int, motions_per_query, 20, "random straight motions per query");
ABSL_FLAG(std::string, endpoints, "any_valid",
          "how cage query endpoints are drawn: any_valid (any configuration free of the cage and "
          "itself) or tcp_in_cage (the scenario's rule: tool centre point inside the cage too)");
ABSL_FLAG(uint64_t, seed, 1, "planner seed");
ABSL_FLAG(int, repeats, 11, "runs per query (median) and passes over the motions");
ABSL_FLAG(std::string, backends, "vamrmp,ss", "backends, comma-separated; the last is the baseline");
ABSL_FLAG(std::string, ranges, "", "RRT-Connect ranges, comma-separated (default: the planner's)");
ABSL_FLAG(double, time_limit, 10, "seconds per query");
ABSL_FLAG(double, coarse_motion_resolution, 32,
          "also time the motions discretised at this many states per unit of C-space distance "
          "and validated as paths: the work of a planner validating at that resolution (VAMP: "
          "32; ours: the paper's 128); 0: off");
ABSL_FLAG(std::string, families, "", "MotionBenchMaker family folders, comma-separated");
ABSL_FLAG(int, max_problems, 0, "the first N problems of each family (0: all)");

namespace vamrmp {
namespace {

int Fail(const std::string& message) {
  std::cerr << "single_robot_benchmark: " << message << "\n";
  return 2;
}

std::vector<std::string> List(const std::string& s) {
  std::vector<std::string> out;
  for (absl::string_view v : absl::StrSplit(s, ',', absl::SkipEmpty())) out.emplace_back(v);
  return out;
}

struct Settings {
  std::vector<std::string> backends;
  std::vector<double> ranges;
  PlannerOptions options;
  int repeats = 1;
};

// Plans `problems` for every range and backend and adds one row each to
// `table` (label in its first column); checks and path comparisons go to
// `notes`.
absl::Status PlanAll(const std::string& label, const std::vector<PlanningProblem>& problems,
                     const Settings& s, MarkdownTable* table, std::vector<std::string>* notes) {
  for (const double range : s.ranges) {
    std::map<std::string, std::vector<QueryTiming>> timings;
    for (const std::string& backend : s.backends) {
      std::cerr << absl::StrFormat("[single_robot_benchmark] %s range %g %s: %d problems x %d runs\n",
                                   label, range, backend, problems.size(), s.repeats);
      absl::StatusOr<std::vector<QueryTiming>> t =
          TimeRrtConnect(problems, {.range = range}, s.options, backend, s.repeats);
      if (!t.ok()) return t.status();
      timings[backend] = *std::move(t);
    }
    const std::vector<QueryTiming>& first = timings[s.backends.front()];
    const std::vector<QueryTiming>& base = timings[s.backends.back()];
    int unchecked = 0, differing = 0;
    for (std::size_t k = 0; k < problems.size(); ++k) {
      if (!first[k].solved) continue;
      std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", problems[k].team);
      if (absl::Status c = CheckSolution(problems[k], first[k].paths, *ss); !c.ok()) {
        ++unchecked;
        notes->push_back(absl::StrFormat("%s query %d range %g: CHECK FAILED: %s", label, k,
                                         range, c.message()));
      }
      for (const std::string& b : s.backends) {
        const QueryTiming& o = timings[b][k];
        // A backend that ran out of time has no path to compare.
        if (o.solved && !IdenticalPaths(first[k].paths, o.paths)) ++differing;
      }
    }
    if (differing > 0) {
      notes->push_back(absl::StrFormat("%s range %g: %d solutions differ between backends",
                                       label, range, differing));
    }
    for (const std::string& b : s.backends) {
      std::vector<double> times, cpu_times, checks, states, timesteps, shares, ratios;
      for (std::size_t k = 0; k < problems.size(); ++k) {
        const QueryTiming& q = timings[b][k];
        if (!q.solved) continue;
        times.push_back(q.seconds);
        cpu_times.push_back(q.cpu_seconds);
        checks.push_back(double(q.validity_checks));
        states.push_back(double(q.states_checked));
        timesteps.push_back(double(q.path_timesteps));
        shares.push_back(q.primitive_share);
        if (base[k].solved && b != s.backends.back()) {
          ratios.push_back(base[k].cpu_seconds / q.cpu_seconds);
        }
      }
      double mean = 0;
      for (double t : times) mean += t / double(times.size());
      table->AddRow({label, absl::StrFormat("%g", range), b,
                     absl::StrFormat("%d/%d", times.size(), problems.size()),
                     FormatSeconds(Median(times)), FormatSeconds(Percentile(times, 95)),
                     times.empty() ? "-" : FormatSeconds(mean), FormatSeconds(Median(cpu_times)),
                     checks.empty() ? "-" : absl::StrFormat("%.0f", Median(checks)),
                     states.empty() ? "-" : absl::StrFormat("%.0f", Median(states)),
                     timesteps.empty() ? "-" : absl::StrFormat("%.0f", Median(timesteps)),
                     shares.empty() ? "-" : absl::StrFormat("%.0f%%", 100 * Median(shares)),
                     ratios.empty() ? "-" : absl::StrFormat("%.1fx", Median(ratios))});
    }
    if (unchecked > 0) {
      return absl::InternalError(absl::StrFormat("%s: %d solutions failed the independent check",
                                                 label, unchecked));
    }
  }
  return absl::OkStatus();
}

int Main() {
  Settings s;
  s.backends = List(absl::GetFlag(FLAGS_backends));
  if (s.backends.empty()) return Fail("--backends is empty");
  for (const std::string& r : List(absl::GetFlag(FLAGS_ranges))) {
    double v = 0;
    if (!absl::SimpleAtod(r, &v)) return Fail(absl::StrCat("--ranges: '", r, "' is not a number"));
    if (absl::Status st = CheckRrtConnectParams({.range = v}); !st.ok()) {
      return Fail("--ranges: " + std::string(st.message()));
    }
    s.ranges.push_back(v);
  }
  if (s.ranges.empty()) s.ranges.push_back(RrtConnectParams().range);
  ApplyCertifiedWindowsFlag();
  s.options.seed = absl::GetFlag(FLAGS_seed);
  s.options.time_limit_seconds = absl::GetFlag(FLAGS_time_limit);
  // Checked here, not only by each Plan(): a rejected option would
  // otherwise show as a table of unsolved queries.
  if (absl::Status st = ValidateOptions(s.options); !st.ok()) {
    return Fail("--time_limit: " + std::string(st.message()));
  }
  s.repeats = absl::GetFlag(FLAGS_repeats);
  const int queries = absl::GetFlag(FLAGS_queries);
  if (queries < 0) return Fail(absl::StrFormat("--queries=%d is negative", queries));
  const int max_problems = absl::GetFlag(FLAGS_max_problems);
  if (max_problems < 0) return Fail(absl::StrFormat("--max_problems=%d is negative", max_problems));
  const double coarse = absl::GetFlag(FLAGS_coarse_motion_resolution);
  if (absl::Status st = CheckStatesPerUnit(coarse); !st.ok()) {
    return Fail("--coarse_motion_resolution: " + std::string(st.message()));
  }
  if (queries == 0 && absl::GetFlag(FLAGS_families).empty()) {
    return Fail("nothing to run: --queries=0 and no --families");
  }

  MarkdownTable plans({"problems", "range", "backend", "solved", "median", "p95", "mean",
                       "median CPU",
                       "median checks", "states checked", "path timesteps", "in backend",
                       absl::StrFormat("vs %s (CPU)", s.backends.back())});
  std::vector<std::string> notes;
  std::string motion_report;
  if (queries > 0) {
    absl::StatusOr<CageEndpoints> endpoints = ParseCageEndpoints(absl::GetFlag(FLAGS_endpoints));
    if (!endpoints.ok()) return Fail("--endpoints: " + std::string(endpoints.status().message()));
    absl::StatusOr<SingleRobotQueries> q =
        CageQueries(queries, absl::GetFlag(FLAGS_query_seed),
                    absl::GetFlag(FLAGS_motions_per_query), *endpoints);
    if (!q.ok()) return Fail(std::string(q.status().message()));
    if (absl::Status st = PlanAll("cage", q->problems, s, &plans, &notes); !st.ok()) {
      return Fail(std::string(st.message()));
    }
    if (!q->motions.empty()) {
      // The paper's grid from the endpoints, then (optionally) a coarser
      // grid as paths: one table, a row per (grid, backend).
      std::vector<double> grids = {0};
      if (coarse > 0) grids.push_back(coarse);
      MarkdownTable motions({"grid (states per unit)", "backend", "valid", "states per motion",
                             "mean per motion", "mean CPU",
                             absl::StrFormat("vs %s (CPU)", s.backends.back())});
      for (double grid : grids) {
        std::vector<MotionTiming> m;
        for (const std::string& b : s.backends) {
          absl::StatusOr<MotionTiming> t = TimeMotions(q->team, q->motions, b, s.repeats, grid);
          if (!t.ok()) return Fail(std::string(t.status().message()));
          m.push_back(*t);
        }
        const std::string name =
            grid == 0 ? "128 (paper), from endpoints" : absl::StrFormat("%g, as paths", grid);
        for (std::size_t i = 0; i < m.size(); ++i) {
          if (m[i].valid != m[0].valid) {
            notes.push_back(absl::StrFormat("motions (%s): %s finds %d valid, %s %d", name,
                                            s.backends[i], m[i].valid, s.backends[0],
                                            m[0].valid));
          }
          motions.AddRow(
              {name, s.backends[i], absl::StrFormat("%d/%d", m[i].valid, q->motions.size()),
               absl::StrFormat("%.0f", m[i].mean_states), FormatSeconds(m[i].mean_seconds),
               FormatSeconds(m[i].mean_cpu_seconds),
               absl::StrFormat("%.1fx", m.back().mean_cpu_seconds / m[i].mean_cpu_seconds)});
        }
      }
      motion_report = absl::StrFormat(
          "\n## Random straight motions in the cage (%d, between valid states drawn as the "
          "queries' endpoints; RobotMotionValid, median of %d passes)\n\n%s",
          q->motions.size(), s.repeats, motions.ToString());
    }
  }
  const RobotModel panda = PandaModel();
  for (const std::string& folder : List(absl::GetFlag(FLAGS_families))) {
    absl::StatusOr<std::vector<MbmProblem>> family =
        LoadMbmFamily(folder, panda.description().joint_names);
    if (!family.ok()) return Fail(std::string(family.status().message()));
    if (max_problems > 0 && family->size() > std::size_t(max_problems)) {
      family->resize(max_problems);
    }
    std::vector<PlanningProblem> problems;
    int rejected = 0;
    for (MbmProblem& p : *family) {
      absl::StatusOr<std::shared_ptr<const Team>> team =
          Team::Create({{panda, Mount()}}, std::move(p.environment));
      if (!team.ok()) return Fail(std::string(team.status().message()));
      PlanningProblem problem{*team, {p.request.start}, {p.request.goal}};
      std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", *team);
      // Problems whose start or goal the sphere model rejects are left out.
      if (!ValidateProblem(problem, *ss).ok()) {
        ++rejected;
        continue;
      }
      problems.push_back(std::move(problem));
    }
    const std::string label = family->front().name.substr(0, family->front().name.find('/'));
    if (rejected > 0) {
      notes.push_back(absl::StrFormat("%s: %d problems left out (start or goal collides with "
                                      "the sphere model)", label, rejected));
    }
    if (absl::Status st = PlanAll(label, problems, s, &plans, &notes); !st.ok()) {
      return Fail(std::string(st.message()));
    }
  }
  std::cout << absl::StrFormat(
                   "# Single-robot benchmark (one Panda)\n\nRRT-Connect, planner seed %d, "
                   "time limit %g s; time of a problem = median of %d runs of the whole Plan() "
                   "call; the speedup is the median over problems both solved, in CPU time. Cage queries: "
                   "%d from seed %d, endpoints %s. Every solution re-checked by the exhaustive scalar checker.\n\n",
                   s.options.seed, s.options.time_limit_seconds, s.repeats, queries,
                   absl::GetFlag(FLAGS_query_seed), absl::GetFlag(FLAGS_endpoints))
            << plans.ToString() << motion_report;
  for (const std::string& n : notes) std::cout << "\nNote: " << n;
  std::cout << "\n";
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("Single-robot RRT-Connect and motion checks (see the file comment).");
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
