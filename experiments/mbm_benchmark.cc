// The MotionBenchMaker single-arm benchmark: one Panda, every problem of every
// family folder, our RRT-Connect on each backend next to OMPL's RRTConnect on
// our checker and on FCL (the baseline a user would otherwise write).
//
//   bazel run //experiments:mbm_benchmark                      # the 3 vendored families
//   bazel run //experiments:mbm_benchmark -- --families=/data/mbm/cage_panda --max_problems=20
//   bazel run //experiments:mbm_benchmark -- --methods=rrt_connect/vamrmp,ompl_rrt_connect/fcl
//
// A Markdown table on stdout (per family and method: solved, < 1 s, median and
// 95th-percentile time, median validity checks, median paired speedup over
// --reference), progress on stderr.
#include <iostream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "experiments/mbm_benchmark_lib.h"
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
ABSL_FLAG(bool, check, true, "re-check every solution with the independent checker");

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
  o.check_solutions = absl::GetFlag(FLAGS_check);
  absl::StatusOr<MbmBenchmarkResult> r = RunMbmBenchmark(o, &std::cerr);
  if (!r.ok()) return Fail(std::string(r.status().message()));
  std::cout << "# MotionBenchMaker benchmark (one Panda)\n\n"
            << absl::StrFormat(
                   "Families: %s. Time limit %g s per problem and method, seed %d. Times are the "
                   "whole Plan() call (checks of start and goal included); validity checks count "
                   "every backend call (states and motions); the speedup is the median over "
                   "problems both solved of %s's time over the method's. Every solution was %s.",
                   absl::StrJoin(o.families, ", "), o.time_limit_seconds, o.seed, o.reference,
                   o.check_solutions ? "re-checked by the independent checker on its method's model (spheres: ss; meshes: fcl)" : "not checked")
            << "\n\n"
            << MbmSummaryTable(*r, o.reference).ToString();
  for (const std::string& note : r->notes) std::cout << "\nNote: " << note;
  std::cout << absl::StrFormat("\n\nWall time: %.1f s\n", r->wall_seconds);
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("MotionBenchMaker single-arm benchmark (see the file comment).");
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
