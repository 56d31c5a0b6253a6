// Planner benchmark results in OMPL's benchmark log format, the format
// `ompl_benchmark_statistics` (Debian ompl-demos) turns into the SQLite
// database Planner Arena (plannerarena.org) opens. One log file, i.e. one
// OMPL "experiment", per scenario label; each planner x backend pair is one
// OMPL planner ("composite_rrt_connect [vamrmp]").
//
//   absl::StatusOr<std::vector<std::string>> files = WriteOmplBenchmarkLogs(result, "out/run.log");
//   // out/run.cage-4.log, out/run.cross-16.log, ...; then:
//   //   ompl_benchmark_statistics out/run.*.log -d run.db
//
// Run properties: time, solved, correct solution (passed the exhaustive
// check), solution length (summed C-space path length), solution timesteps,
// MV+FFC time, primitive time, primitive calls, iterations, graph states,
// task and seed.
#ifndef VAMRMP_EXPERIMENTS_OMPL_BENCHMARK_LOG_H_
#define VAMRMP_EXPERIMENTS_OMPL_BENCHMARK_LOG_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "experiments/planner_benchmark_lib.h"

namespace vamrmp {

// The file of one scenario: "dir/run.log" + "cage-4" -> "dir/run.cage-4.log".
// `path` must end in ".log" (kInvalidArgument otherwise).
absl::StatusOr<std::string> OmplLogPathFor(const std::string& path, const std::string& label);

// The log of one scenario label, as text.
std::string OmplBenchmarkLog(const PlannerBenchmarkResult& result, const std::string& label);

// Writes one log per scenario label in `result`; returns the files written.
absl::StatusOr<std::vector<std::string>> WriteOmplBenchmarkLogs(
    const PlannerBenchmarkResult& result, const std::string& path);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_OMPL_BENCHMARK_LOG_H_
