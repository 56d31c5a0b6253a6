// The validation experiment of the paper (Sec. IV-B, its validation figure):
// random cage motions with valid endpoints, every MV variant of "vamrmp" and
// both baselines on the same motions in one process, early-terminating and
// exhaustive. The library behind //experiments:cage_validation.
//
//   ValidationExperimentOptions o;
//   o.sizes = {4};
//   o.motions = 20;
//   absl::StatusOr<ValidationExperimentResult> r = RunValidationExperiment(o, &std::cerr);
//   std::cout << ValidationSummaryTable(*r).ToString();
#ifndef VAMRMP_EXPERIMENTS_VALIDATION_EXPERIMENT_H_
#define VAMRMP_EXPERIMENTS_VALIDATION_EXPERIMENT_H_

#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "experiments/markdown_table.h"
#include "experiments/timing.h"
#include "primitives/validation_backend.h"
#include "robots/panda.h"

namespace vamrmp {

// One way of validating: a backend and, for "vamrmp", an MV variant.
struct ValidationMethod {
  std::string backend;  // "vamrmp", "ss" or "fcl"
  MvOrder order = MvOrder::kCombined;
  Packing packing = Packing::kRake;
  // Certified windows (primitives/motion_validation.h; combined rake only,
  // and only with early termination: exhaustive runs check every state).
  // The four variants without them are the paper's Alg. 1.
  bool windows = false;
  std::string Name() const;  // "combined-rake", ..., "combined-rake-windows", "ss", "fcl"
};

// The four vamrmp variants of Alg. 1, combined rake with certified windows,
// and the two baselines.
std::vector<ValidationMethod> AllValidationMethods();
// Parses "combined-rake", "hierarchical-linear", "combined-rake-windows", "ss", "fcl", ...
absl::StatusOr<ValidationMethod> ParseValidationMethod(const std::string& name);

struct ValidationExperimentOptions {
  std::vector<int> sizes = {4, 8, 16};
  std::vector<bool> obstacles = {true, false};
  int motions = 100;
  uint64_t seed = 1;
  std::vector<ValidationMethod> methods = AllValidationMethods();
  bool early_termination = true;
  bool exhaustive = true;
  // Exhaustive FCL is by far the slowest run: time it on every k-th motion
  // only (1 = all); its speedups are then over that subset (the table says so).
  int fcl_exhaustive_every = 1;
  TimingOptions timing;
  // The Pandas' sphere model (robots/panda.h): VAMP's by default.
  PandaSpheres panda_spheres = PandaSpheres::kVamp59;
};

// The times and efforts of one method on one motion, in one mode.
struct MethodRun {
  double seconds = -1;  // median per call; -1 = not run (subsampled)
  Effort effort;
  bool valid = false;
};

struct MotionRecord {
  std::string setting;  // "cage-4", "cage-4-empty", ...
  int motion = 0;
  std::size_t timesteps = 0;
  bool sphere_valid = false;  // the sphere model's label ("ss")
  bool fcl_valid = false;     // FCL's label on the meshes (if "fcl" ran)
  bool fcl_ran = false;
  // Sphere-pair tests one exhaustive check of this motion stands for, before
  // any culling: per timestep, every robot's spheres against every obstacle
  // and its self-collision pairs, and every sphere pair of every robot pair.
  double nominal_pair_checks = 0;
  std::vector<MethodRun> early, exhaustive;  // parallel to options.methods
};

struct ValidationExperimentResult {
  ValidationExperimentOptions options;
  std::vector<MotionRecord> motions;
  std::vector<std::string> settings;  // in run order
  std::string simd_target;            // the SIMD target "vamrmp" ran on
  double wall_seconds = 0;
  // This core's measured FMA throughput on that target (simd/peak.h), and
  // the sphere-pair tests per second it would allow at
  // kFlopsPerSpherePairTest float operations each (3 subtractions, 3
  // multiplications, 2 additions, 1 addition of radii, 1 comparison).
  double peak_flops = 0;
  double peak_pair_checks_per_second = 0;
};

inline constexpr double kFlopsPerSpherePairTest = 10;

// Optional hooks of a run: motions already measured (by setting and index,
// e.g. read back from an interrupted run's log), which are taken as they are
// instead of being measured again, and a callback after each newly measured
// motion (a failing status stops the run and is returned).
struct ValidationExperimentHooks {
  const std::map<std::pair<std::string, int>, MotionRecord>* done = nullptr;
  std::function<absl::Status(const MotionRecord&)> on_motion;
};

// Progress lines go to `progress` (may be null).
absl::StatusOr<ValidationExperimentResult> RunValidationExperiment(
    const ValidationExperimentOptions& options, std::ostream* progress,
    const ValidationExperimentHooks& hooks = {});

// The text that fixes what a run measures (every option, and the SIMD target
// `vamrmp` runs on), for the header of a motion log: a log is resumed only by
// a run with the same description.
std::string ValidationRunDescription(const ValidationExperimentOptions& options);

// The motion log (JSON Lines): a header line with the description, then one
// line per motion as it is measured, so an interrupted run keeps every
// motion it finished. MotionLogHeader / MotionRecordJson give the lines;
// ReadMotionLog reads a log back (a cut-off last line is dropped) and fails
// with kFailedPrecondition if it was written by a run of another
// description, kInvalidArgument naming the line if it is malformed.
std::string MotionLogHeader(const ValidationExperimentOptions& options);
std::string MotionRecordJson(const ValidationExperimentOptions& options, const MotionRecord& m);
absl::StatusOr<std::map<std::pair<std::string, int>, MotionRecord>> ReadMotionLog(
    const std::string& path, const ValidationExperimentOptions& options);

// One row of the paper's validation table, as numbers (NaN where a
// reference did not run).
struct ValidationSummaryRow {
  std::string setting;         // "cage-4", "cage-4-empty", ...
  bool early = true;           // early termination, else exhaustive
  std::string method;          // ValidationMethod::Name()
  int valid = 0, motions = 0;  // the sphere model's valid/total
  int fcl_disagrees = 0, fcl_labels = 0;
  int motions_used = 0;               // motions this row's sums cover (FCL may be subsampled)
  double seconds = 0;                 // summed median time over those motions
  double vs_fcl = 0, vs_ss = 0;       // ratios of summed times
  double effort = 0;                  // executed / available checks
  double pair_checks_per_second = 0;  // exhaustive rows only
};
std::vector<ValidationSummaryRow> ValidationSummaryRows(const ValidationExperimentResult& r);

// The paper's table: one row per (setting, mode, method) with valid/total,
// FCL label disagreements, speedup over FCL and over SS (ratios of summed
// times over the same motions), and effort (executed / available checks).
MarkdownTable ValidationSummaryTable(const ValidationExperimentResult& r);

// Every raw time, one row per (motion, method, mode); the JSON also holds
// the summary rows (what experiments/plots.py draws).
absl::Status WriteValidationCsv(const ValidationExperimentResult& r, const std::string& path);
absl::Status WriteValidationJson(const ValidationExperimentResult& r, const std::string& path);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_VALIDATION_EXPERIMENT_H_
