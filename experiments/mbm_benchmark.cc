// The MotionBenchMaker single-arm benchmark: one Panda, every problem of every
// family folder, our RRT-Connect on each backend next to OMPL's RRTConnect on
// our checker and on FCL (the baseline a user would otherwise write).
//
//   bazel run //experiments:mbm_benchmark                      # the 3 vendored families
//   bazel run //experiments:mbm_benchmark -- --families=/data/mbm/cage_panda --max_problems=20
//   bazel run //experiments:mbm_benchmark -- --methods=rrt_connect/vamrmp,ompl_rrt_connect/fcl
//   bazel run //experiments:mbm_benchmark -- --repeats=21   # median of 21 runs (fast methods)
//
// A Markdown table on stdout (per family and method: solved, < 1 s, median and
// 95th-percentile time, median validity checks, median paired speedup over
// --reference), progress on stderr; --csv, --json and --ompl_log keep every
// trial (the planner benchmark's formats; OMPL's log opens in Planner Arena).
#include <iostream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "experiments/certified_windows_flag.h"
#include "experiments/mbm_benchmark_lib.h"
#include "experiments/ompl_benchmark_log.h"
#include "experiments/planner_benchmark_lib.h"
#include "io/report_writer.h"
#include "problems/mbm_problems.h"

ABSL_FLAG(std::string, families, "",
          "problem family folders, comma-separated (default: every family in --problems_root)");
ABSL_FLAG(std::string, problems_root, "third_party/mbm_panda",
          "a folder of family folders, used when --families is empty");
ABSL_FLAG(std::string, methods,
          "rrt_connect/vamrmp,rrt_connect/ss,rrt_connect/fcl,ompl_rrt_connect/vamrmp,"
          "ompl_rrt_connect/fcl",
          "planner/backend pairs, comma-separated");
ABSL_FLAG(std::string, reference, "ompl_rrt_connect/fcl", "the method speedups are measured against");
ABSL_FLAG(double, time_limit, 10, "seconds per problem and method");
ABSL_FLAG(int, max_problems, 0, "the first N problems of each family (0: all)");
ABSL_FLAG(uint64_t, seed, 1, "planner seed");
ABSL_FLAG(int, repeats, 1,
          "plan each problem up to N times per method (same seed) and time the median run");
ABSL_FLAG(double, repeat_budget, 1.0,
          "stop repeating a trial once its runs took this many seconds together");
ABSL_FLAG(bool, check, true, "re-check every solution with the independent checker");
ABSL_FLAG(std::string, csv, "", "write every trial here (.csv)");
ABSL_FLAG(std::string, json, "", "write every trial here (.json)");
ABSL_FLAG(std::string, ompl_log, "",
          "write OMPL benchmark logs (for Planner Arena): FILE.log -> FILE.<family>.log");

namespace vamrmp {
namespace {

int Fail(const std::string& message) {
  std::cerr << "mbm_benchmark: " << message << "\n";
  return 2;
}

std::vector<std::string> List(const std::string& s) {
  std::vector<std::string> out;
  for (absl::string_view v : absl::StrSplit(s, ',', absl::SkipEmpty())) out.emplace_back(v);
  return out;
}

int Main() {
  ApplyCertifiedWindowsFlag();
  MbmBenchmarkOptions o;
  o.families = List(absl::GetFlag(FLAGS_families));
  if (o.families.empty()) {
    absl::StatusOr<std::vector<std::string>> found =
        ListMbmFamilies(absl::GetFlag(FLAGS_problems_root));
    if (!found.ok()) return Fail("--problems_root: " + std::string(found.status().message()));
    o.families = *found;
  }
  o.methods = List(absl::GetFlag(FLAGS_methods));
  o.reference = absl::GetFlag(FLAGS_reference);
  o.time_limit_seconds = absl::GetFlag(FLAGS_time_limit);
  o.max_problems = absl::GetFlag(FLAGS_max_problems);
  o.seed = absl::GetFlag(FLAGS_seed);
  o.repeats = absl::GetFlag(FLAGS_repeats);
  o.repeat_budget_seconds = absl::GetFlag(FLAGS_repeat_budget);
  o.check_solutions = absl::GetFlag(FLAGS_check);
  // Output paths are checked before the run, not found unwritable after it.
  const std::string csv = UserPath(absl::GetFlag(FLAGS_csv));
  const std::string json = UserPath(absl::GetFlag(FLAGS_json));
  const std::string ompl_log = UserPath(absl::GetFlag(FLAGS_ompl_log));
  for (const auto& [flag, path] : {std::pair<const char*, const std::string&>{"csv", csv},
                                   {"json", json}, {"ompl_log", ompl_log}}) {
    if (path.empty()) continue;
    if (absl::Status s = CheckWritable(path); !s.ok()) {
      return Fail(absl::StrCat("--", flag, ": ", s.message()));
    }
  }
  if (!ompl_log.empty()) {
    if (absl::StatusOr<std::string> p = OmplLogPathFor(ompl_log, "family"); !p.ok()) {
      return Fail("--ompl_log: " + std::string(p.status().message()));
    }
  }
  absl::StatusOr<MbmBenchmarkResult> r = RunMbmBenchmark(o, &std::cerr);
  if (!r.ok()) return Fail(std::string(r.status().message()));
  std::cout << "# MotionBenchMaker benchmark (one Panda)\n\n"
            << absl::StrFormat(
                   "Families: %s. Time limit %g s per problem and method, seed %d. Times are the "
                   "whole Plan() call (checks of start and goal included), the median of up to %d "
                   "runs per trial within %g s; validity checks count "
                   "every backend call (states and motions); the speedup is the median over "
                   "problems both solved of %s's time over the method's, in wall time and in the "
                   "planning thread's CPU time (which a loaded machine inflates less). Every "
                   "solution was %s.",
                   absl::StrJoin(o.families, ", "), o.time_limit_seconds, o.seed, o.repeats,
                   o.repeat_budget_seconds, o.reference,
                   o.check_solutions ? "re-checked by the independent checker on its method's model (spheres: ss; meshes: fcl)" : "not checked")
            << "\n\n"
            << MbmSummaryTable(*r, o.reference).ToString();
  for (const std::string& note : r->notes) std::cout << "\nNote: " << note;
  std::cout << absl::StrFormat("\n\nWall time: %.1f s\n", r->wall_seconds);
  const PlannerBenchmarkResult trials = ToPlannerBenchmarkResult(*r, o);
  if (!csv.empty()) {
    if (absl::Status s = WritePlannerTrialsCsv(trials, csv); !s.ok()) {
      return Fail(std::string(s.message()));
    }
  }
  if (!json.empty()) {
    if (absl::Status s = WritePlannerTrialsJson(trials, json); !s.ok()) {
      return Fail(std::string(s.message()));
    }
  }
  if (!ompl_log.empty()) {
    absl::StatusOr<std::vector<std::string>> files = WriteOmplBenchmarkLogs(trials, ompl_log);
    if (!files.ok()) return Fail(std::string(files.status().message()));
    for (const std::string& f : *files) std::cerr << "[mbm_benchmark] wrote " << f << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("MotionBenchMaker single-arm benchmark (see the file comment).");
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
