#include "experiments/ompl_benchmark_log.h"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <map>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "io/report_writer.h"

namespace vamrmp {
namespace {

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

std::string Now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm;
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

// The parser splits run values on "; " and a property line on spaces: no
// value may hold "; " or a newline.
std::string Real(double v) { return JsonNumber(v) == "null" ? "nan" : absl::StrFormat("%.9g", v); }

}  // namespace

absl::StatusOr<std::string> OmplLogPathFor(const std::string& path, const std::string& label) {
  if (!absl::EndsWith(path, ".log") || path.size() <= 4) {
    return absl::InvalidArgumentError(
        absl::StrFormat("--ompl_log: '%s' must end in .log (one file per scenario is written "
                        "next to it, e.g. run.cage-4.log)",
                        path));
  }
  return absl::StrCat(path.substr(0, path.size() - 4), ".", label, ".log");
}

std::string OmplBenchmarkLog(const PlannerBenchmarkResult& r, const std::string& label) {
  // Trials of this scenario by OMPL planner (planner [backend]), in order.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const PlannerTrial*>> by_planner;
  double total = 0;
  for (const PlannerTrial& t : r.trials) {
    if (t.scenario != label) continue;
    const std::string name = absl::StrFormat("%s [%s]", t.planner, t.backend);
    if (!by_planner.count(name)) order.push_back(name);
    by_planner[name].push_back(&t);
    total += t.wall_seconds;
  }
  std::size_t runs = 0;
  for (const auto& [name, trials] : by_planner) runs = std::max(runs, trials.size());
  auto limit = r.time_limits.find(label);
  const double time_limit = limit == r.time_limits.end() ? 0 : limit->second;

  std::string out;
  absl::StrAppend(&out, "VA-MRMP version 1.0\n");
  absl::StrAppend(&out, "Experiment vamrmp_planner_benchmark_", label, "\n");
  absl::StrAppend(&out, "2 experiment properties\n");
  absl::StrAppend(&out, "scenario VARCHAR(128) = ", label, "\n");
  absl::StrAppend(&out, "sweep_id VARCHAR(128) = ", r.sweep_id, "\n");
  absl::StrAppend(&out, "Running on ", HostName(), "\n");
  absl::StrAppend(&out, "Starting at ", Now(), "\n");
  absl::StrAppend(&out, "<<<|\n", r.sweep, "\n|>>>\n");
  absl::StrAppend(&out, "<<<|\n|>>>\n");  // cpuinfo: not collected
  // Planner seeds differ per trial (the "seed" run property); OMPL's single
  // experiment seed is not meaningful here.
  absl::StrAppend(&out, "0 is the random seed\n");
  absl::StrAppend(&out, Real(time_limit), " seconds per run\n");
  absl::StrAppend(&out, "0 MB per run\n");
  absl::StrAppend(&out, runs, " runs per planner\n");
  absl::StrAppend(&out, Real(total), " seconds spent to collect the data\n");
  absl::StrAppend(&out, "0 enum types\n");
  absl::StrAppend(&out, order.size(), " planners\n");
  for (const std::string& name : order) {
    const std::vector<const PlannerTrial*>& trials = by_planner[name];
    absl::StrAppend(&out, name, "\n");
    absl::StrAppend(&out, "2 common properties\n");
    absl::StrAppend(&out, "planner STRING = ", trials.front()->planner, "\n");
    absl::StrAppend(&out, "backend STRING = ", trials.front()->backend, "\n");
    absl::StrAppend(&out,
                    "12 properties for each run\n"
                    "time REAL\n"
                    "solved BOOLEAN\n"
                    "correct solution BOOLEAN\n"
                    "solution length REAL\n"
                    "solution timesteps INTEGER\n"
                    "mv ffc time REAL\n"
                    "primitive time REAL\n"
                    "primitive calls INTEGER\n"
                    "iterations INTEGER\n"
                    "graph states INTEGER\n"
                    "task INTEGER\n"
                    "seed INTEGER\n");
    absl::StrAppend(&out, trials.size(), " runs\n");
    for (const PlannerTrial* t : trials) {
      absl::StrAppend(&out, Real(t->wall_seconds), "; ", t->solved ? 1 : 0, "; ",
                      t->solved && t->checked ? 1 : 0, "; ",
                      t->solved ? Real(t->path_length) : "nan", "; ", t->path_timesteps, "; ",
                      Real(t->mv_ffc_seconds), "; ", Real(t->primitive_seconds), "; ",
                      t->primitive_calls, "; ", t->iterations, "; ", t->nodes, "; ", t->task, "; ",
                      t->seed, "; \n");
    }
    absl::StrAppend(&out, ".\n");
  }
  return out;
}

absl::StatusOr<std::vector<std::string>> WriteOmplBenchmarkLogs(const PlannerBenchmarkResult& r,
                                                                const std::string& path) {
  std::vector<std::string> labels;
  for (const PlannerTrial& t : r.trials) {
    if (std::find(labels.begin(), labels.end(), t.scenario) == labels.end()) {
      labels.push_back(t.scenario);
    }
  }
  std::vector<std::string> files;
  for (const std::string& label : labels) {
    absl::StatusOr<std::string> file = OmplLogPathFor(path, label);
    if (!file.ok()) return file.status();
    if (absl::Status s = WriteWholeFile(*file, OmplBenchmarkLog(r, label)); !s.ok()) return s;
    files.push_back(*file);
  }
  return files;
}

}  // namespace vamrmp
