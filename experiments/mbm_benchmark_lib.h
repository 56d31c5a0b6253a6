// The single-arm MotionBenchMaker benchmark (the one the field's SIMD
// planners report on): every problem of every family folder solved by each
// method, a method being a planner from the registry on a validation backend
// ("rrt_connect/vamrmp", "ompl_rrt_connect/fcl", ...). One Panda at the
// world origin; obstacles from the problem's PlanningScene.
//
//   MbmBenchmarkOptions o;  o.families = {"third_party/mbm_panda/box_panda"};
//   absl::StatusOr<MbmBenchmarkResult> r = RunMbmBenchmark(o, &std::cerr);
//   std::cout << MbmSummaryTable(*r).ToString();
#ifndef VAMRMP_EXPERIMENTS_MBM_BENCHMARK_LIB_H_
#define VAMRMP_EXPERIMENTS_MBM_BENCHMARK_LIB_H_

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "experiments/markdown_table.h"
#include "experiments/planner_benchmark_lib.h"

namespace vamrmp {

struct MbmBenchmarkOptions {
  // Folders of sceneNNNN.yaml / requestNNNN.yaml pairs.
  std::vector<std::string> families;
  // "planner/backend": registry planner names, backend names.
  std::vector<std::string> methods = {"rrt_connect/vamrmp", "rrt_connect/ss",
                                      "rrt_connect/fcl", "ompl_rrt_connect/vamrmp",
                                      "ompl_rrt_connect/fcl"};
  // The method speedups are measured against.
  std::string reference = "ompl_rrt_connect/fcl";
  double time_limit_seconds = 10;
  uint64_t seed = 1;
  // 0 = every problem; otherwise the first N of each family.
  int max_problems = 0;
  // Each trial is planned up to `repeats` times with the same seed (the same
  // search, so the same answer) and its time is the median of the runs;
  // repeating stops once the runs took `repeat_budget_seconds` together, so
  // the fast methods are measured many times and the slow ones once.
  int repeats = 1;
  double repeat_budget_seconds = 1.0;
  // Re-check every solution with the independent checker (outside timing),
  // on the method's collision model: spheres ("ss") or meshes ("fcl").
  bool check_solutions = true;
};

struct MbmTrial {
  std::string family, problem, method;
  bool solved = false;
  std::string status;  // "OK" or the reason
  double seconds = 0, primitive_seconds = 0;  // medians over the runs
  double cpu_seconds = 0;  // the same run's thread CPU time (not inflated by a loaded machine)
  int runs = 0;
  uint64_t validity_checks = 0;  // backend calls: states and motions
  std::size_t path_timesteps = 0;
  bool checked = false;
};

struct MbmBenchmarkResult {
  std::vector<MbmTrial> trials;
  std::vector<std::string> notes;
  double wall_seconds = 0;
};

// Fails on an unknown method, a family that does not load, or bad options.
absl::StatusOr<MbmBenchmarkResult> RunMbmBenchmark(const MbmBenchmarkOptions& options,
                                                   std::ostream* progress);

// One row per family x method: solved k/N, solved within 1 s, median and
// 95th-percentile time of solved problems, median CPU time, median validity
// checks, and the median over problems both solved of the reference's time
// over this method's, in wall time (with the pair count) and in CPU time.
MarkdownTable MbmSummaryTable(const MbmBenchmarkResult& result, const std::string& reference);

// The trials in the planner benchmark's form, for its CSV/JSON writers and
// OMPL's benchmark log (one experiment per family): planner and backend from
// the method, scenario = family, task = the problem's number, primitive calls
// = validity checks. MV+FFC time is 0: a single arm makes no multi-robot
// primitive calls.
PlannerBenchmarkResult ToPlannerBenchmarkResult(const MbmBenchmarkResult& result,
                                                const MbmBenchmarkOptions& options);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_MBM_BENCHMARK_LIB_H_
