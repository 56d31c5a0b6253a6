// The project's main job: the paper's validation table (Sec. IV-B) on Panda
// Cage motions, every MV variant side by side with FCL and sequential spheres.
//
//   bazel run //experiments:cage_validation                     # default run, a few minutes
//   bazel run //experiments:cage_validation -- --motions=500    # the paper's size
//   bazel run //experiments:cage_validation -- --sizes=4 --obstacles=on --output=r.json
//   bazel run //experiments:cage_validation -- --motions=500 --log=v.jsonl --resume
//
// The Markdown table goes to stdout, progress to stderr, every raw time to
// --output (.csv or .json, at the end; the JSON is what `bazel run
// //experiments:plots` draws the coloured table from). --log appends each
// motion as it is measured; --resume continues an interrupted --log. Both
// paths are checked before the run.
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "io/report_writer.h"
#include "experiments/validation_experiment.h"
#include "simd/width.h"

ABSL_FLAG(std::string, sizes, "4,8,16", "Panda team sizes (4, 8, 16), comma-separated");
ABSL_FLAG(std::string, obstacles, "both", "cage cylinders: on, off or both");
ABSL_FLAG(int, motions, 100, "random motions per setting (the paper: 500)");
ABSL_FLAG(uint64_t, seed, 1, "seed of the random motions");
ABSL_FLAG(std::string, methods,
          "combined-rake,combined-linear,hierarchical-rake,hierarchical-linear,"
          "combined-rake-windows,ss,fcl",
          "methods to run: vamrmp variants, ss and fcl");
ABSL_FLAG(std::string, modes, "early,exhaustive", "early, exhaustive or both");
ABSL_FLAG(int, fcl_exhaustive_every, 4,
          "time exhaustive FCL on every k-th motion only (1 = all); the slowest run by far");
ABSL_FLAG(int, samples, 5, "timed samples per call; the median is reported");
ABSL_FLAG(std::string, output, "", "write every raw time here at the end (.csv or .json)");
ABSL_FLAG(std::string, log, "",
          "motion log (.jsonl): every motion appended as it is measured, for --resume");
ABSL_FLAG(bool, resume, false,
          "continue the run in --log: motions it holds are taken from it, not measured again");
// The Pandas' sphere model.
ABSL_FLAG(std::string, panda_spheres, "vamp59",
          "the Pandas' sphere model: vamp59 (the paper's), own50 or covering (robots/panda.h)");

namespace vamrmp {
namespace {

int Fail(const std::string& message) {
  std::cerr << "cage_validation: " << message << "\n";
  return 2;
}

int Main() {
  ValidationExperimentOptions o;
  absl::StatusOr<PandaSpheres> spheres = ParsePandaSpheres(absl::GetFlag(FLAGS_panda_spheres));
  if (!spheres.ok()) return Fail("--panda_spheres: " + std::string(spheres.status().message()));
  o.panda_spheres = *spheres;
  o.sizes.clear();
  for (const absl::string_view s : absl::StrSplit(absl::GetFlag(FLAGS_sizes), ',')) {
    int n = 0;
    if (!absl::SimpleAtoi(s, &n) || (n != 4 && n != 8 && n != 16)) {
      return Fail(absl::StrFormat("--sizes: '%s' is not one of 4, 8, 16", s));
    }
    o.sizes.push_back(n);
  }
  const std::string obstacles = absl::GetFlag(FLAGS_obstacles);
  if (obstacles == "on") {
    o.obstacles = {true};
  } else if (obstacles == "off") {
    o.obstacles = {false};
  } else if (obstacles != "both") {
    return Fail(absl::StrFormat("--obstacles: '%s' is not on, off or both", obstacles));
  }
  o.motions = absl::GetFlag(FLAGS_motions);
  if (o.motions <= 0) return Fail(absl::StrFormat("--motions: %d is not positive", o.motions));
  o.seed = absl::GetFlag(FLAGS_seed);
  o.methods.clear();
  for (const absl::string_view m : absl::StrSplit(absl::GetFlag(FLAGS_methods), ',')) {
    absl::StatusOr<ValidationMethod> method = ParseValidationMethod(std::string(m));
    if (!method.ok()) return Fail("--methods: " + std::string(method.status().message()));
    o.methods.push_back(*method);
  }
  o.early_termination = o.exhaustive = false;
  for (const absl::string_view m : absl::StrSplit(absl::GetFlag(FLAGS_modes), ',')) {
    if (m == "early") {
      o.early_termination = true;
    } else if (m == "exhaustive") {
      o.exhaustive = true;
    } else {
      return Fail(absl::StrFormat("--modes: '%s' is not early or exhaustive", m));
    }
  }
  o.fcl_exhaustive_every = absl::GetFlag(FLAGS_fcl_exhaustive_every);
  if (o.fcl_exhaustive_every <= 0) {
    return Fail(
        absl::StrFormat("--fcl_exhaustive_every: %d is not positive", o.fcl_exhaustive_every));
  }
  o.timing.samples = absl::GetFlag(FLAGS_samples);
  if (o.timing.samples <= 0) return Fail("--samples must be positive");
  const std::string output = UserPath(absl::GetFlag(FLAGS_output));
  if (!output.empty() && !absl::EndsWith(output, ".csv") && !absl::EndsWith(output, ".json")) {
    return Fail(absl::StrFormat("--output: '%s' must end in .csv or .json", output));
  }
  const std::string log_path = UserPath(absl::GetFlag(FLAGS_log));
  if (!log_path.empty() && !absl::EndsWith(log_path, ".jsonl")) {
    return Fail(absl::StrFormat("--log: '%s' must end in .jsonl", log_path));
  }
  const bool resume = absl::GetFlag(FLAGS_resume);
  if (resume && log_path.empty()) return Fail("--resume needs --log (the motion log to continue)");
  // Found now, not after the run.
  for (const std::string& path : {output, log_path}) {
    if (path.empty()) continue;
    if (absl::Status s = CheckWritable(path); !s.ok()) return Fail(std::string(s.message()));
  }
  // The motion log: resumed (its motions are kept) or started.
  std::map<std::pair<std::string, int>, MotionRecord> done;
  ReportFile log;
  ValidationExperimentHooks hooks;
  if (!log_path.empty()) {
    absl::StatusOr<std::map<std::pair<std::string, int>, MotionRecord>> old =
        ReadMotionLog(log_path, o);
    if (old.ok() && !resume) {
      return Fail(absl::StrFormat("'%s' exists: pass --resume to continue that run, or remove it",
                                  log_path));
    }
    if (!old.ok() && old.status().code() != absl::StatusCode::kNotFound) {
      return Fail(std::string(old.status().message()));
    }
    if (old.ok()) done = *std::move(old);
    if (absl::Status s = log.Open(log_path); !s.ok()) return Fail(std::string(s.message()));
    if (absl::Status s = log.Line(MotionLogHeader(o)); !s.ok())
      return Fail(std::string(s.message()));
    for (const auto& [key, m] : done) {
      if (absl::Status s = log.Line(MotionRecordJson(o, m)); !s.ok()) {
        return Fail(std::string(s.message()));
      }
    }
    if (resume) {
      std::cerr << absl::StrFormat("[cage_validation] resuming %s: %d motions done\n", log_path,
                                   done.size());
    }
    hooks.done = &done;
    hooks.on_motion = [&](const MotionRecord& m) { return log.Line(MotionRecordJson(o, m)); };
  }

  std::cerr << absl::StrFormat(
      "[cage_validation] SIMD target %s (build config %s), %d motions per setting\n",
      ActiveSimdTargetName(), SimdBuildConfig(), o.motions);
  absl::StatusOr<ValidationExperimentResult> r = RunValidationExperiment(o, &std::cerr, hooks);
  if (!r.ok()) return Fail(std::string(r.status().message()));
  if (absl::Status s = log.Close(); !s.ok()) return Fail(std::string(s.message()));

  std::cout << "# Validation: Panda Cage motions with valid endpoints\n\n"
            << absl::StrFormat(
                   "%d motions per setting, seed %d, SIMD target %s. Times are medians of %d "
                   "samples per motion, summed over the motions; speedups are ratios of those "
                   "sums over the same motions. valid/total is the sphere model's label; FCL "
                   "disagrees counts motions whose mesh label differs. Effort = executed / "
                   "available (timestep, relation) checks. Pair checks/s (exhaustive) counts "
                   "the sphere-pair tests an unculled check would make.",
                   o.motions, o.seed, r->simd_target, o.timing.samples);
  if (o.fcl_exhaustive_every > 1) {
    std::cout << absl::StrFormat(
        " Exhaustive FCL ran on every %d-th motion; exhaustive rows compare over those motions.",
        o.fcl_exhaustive_every);
  }
  std::cout << absl::StrFormat(
      "\n\nPeak estimate of this core on %s: %.3g flop/s (FMA chains, simd/peak.h), i.e. "
      "%.3g sphere-pair tests/s at %.0f float operations each. The exhaustive rows count "
      "nominal tests, as if nothing were culled: above the peak, the difference is what the "
      "group and robot bounding spheres skip.",
      r->simd_target, r->peak_flops, r->peak_pair_checks_per_second, kFlopsPerSpherePairTest);
  std::cout << "\n\n" << ValidationSummaryTable(*r).ToString();
  std::cout << absl::StrFormat("\nWall time: %.1f s\n", r->wall_seconds);
  if (!output.empty()) {
    const absl::Status s = absl::EndsWith(output, ".csv") ? WriteValidationCsv(*r, output)
                                                          : WriteValidationJson(*r, output);
    if (!s.ok()) return Fail(std::string(s.message()));
    std::cerr << "[cage_validation] wrote " << output << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "Reproduces the paper's validation table: MV variants vs FCL and sequential spheres.\n"
      "  bazel run //experiments:cage_validation -- --motions=500");
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
