// Trial logs of the planner benchmark: one JSON object per line (JSON
// Lines), written as each trial finishes, so an interrupted run keeps every
// trial it finished, `--resume` continues it, and the shards of a sweep run
// on many machines merge into one result.
//
//   absl::StatusOr<TrialLogWriter> log = TrialLogWriter::Open(path, header, /*resume=*/false,
//   &old); hooks.on_trial = [&](const PlannerTrial& t) { return log->Add(t); };
//   absl::StatusOr<PlannerBenchmarkResult> all = MergeTrialLogs({"shard-0.jsonl",
//   "shard-1.jsonl"});
//
// Line 1 is the header: {"record": "sweep", "sweep_id", "sweep" (the
// description), "shard_index", "shard_count", "trials_in_sweep",
// "time_limit.<scenario label>"...}; then {"record": "note", "text"} and
// {"record": "trial", ...PlannerTrialJson's fields} lines in any order.
#ifndef VAMRMP_EXPERIMENTS_TRIAL_LOG_H_
#define VAMRMP_EXPERIMENTS_TRIAL_LOG_H_

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "experiments/planner_benchmark_lib.h"
#include "io/report_writer.h"

namespace vamrmp {

struct TrialLogHeader {
  std::string sweep_id, sweep;
  int shard_index = 0, shard_count = 1;
  std::size_t trials_in_sweep = 0;
  std::map<std::string, double> time_limits;  // per scenario label
};

// The header of the run `options` describe (time limits per scenario label).
absl::StatusOr<TrialLogHeader> TrialLogHeaderFor(const PlannerBenchmarkOptions& options);

struct TrialLog {
  std::string path;
  TrialLogHeader header;
  std::vector<PlannerTrial> trials;
  std::vector<std::string> notes;
  // The last line was cut off (an interrupted write) and was dropped.
  bool truncated = false;
};

// Reads a trial log. kInvalidArgument naming the file and line for anything
// malformed but a cut-off last line (dropped, `truncated` set); kNotFound if
// the file does not exist.
absl::StatusOr<TrialLog> ReadTrialLog(const std::string& path);

// Reads the --json file of a run (WritePlannerTrialsJson's layout: one
// trial object per line) into the same form: header.sweep_id, sweep and
// time_limits, the trials and notes. kInvalidArgument naming the file and
// line for anything else. ReadResultFile picks by extension: .jsonl is a
// trial log, .json this.
absl::StatusOr<TrialLog> ReadPlannerTrialsJson(const std::string& path);
absl::StatusOr<TrialLog> ReadResultFile(const std::string& path);

class TrialLogWriter {
 public:
  // Starts the log at `path`. Without `resume` the file must not exist (a
  // finished or interrupted run is never overwritten by accident). With
  // `resume`, an existing file must hold the same sweep and shard (else
  // kFailedPrecondition naming both); its complete records are kept (a
  // cut-off last line is dropped), returned in `*previous`, and new records
  // follow them. A missing file with `resume` starts a new log.
  static absl::StatusOr<std::unique_ptr<TrialLogWriter>> Open(const std::string& path,
                                                              const TrialLogHeader& header,
                                                              bool resume, TrialLog* previous);

  absl::Status Add(const PlannerTrial& trial);
  absl::Status AddNote(const std::string& text);
  absl::Status Close() { return file_.Close(); }

 private:
  TrialLogWriter() = default;
  ReportFile file_;
};

// The union of shard logs of one sweep, as one result (trials in the sweep's
// order of shards given; notes without repeats). kFailedPrecondition naming
// the files when they come from different sweeps, or two hold the same shard
// or the same trial. A missing shard is not an error: the notes say how many
// of the sweep's trials are present.
absl::StatusOr<PlannerBenchmarkResult> MergeTrialLogs(const std::vector<std::string>& paths);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_TRIAL_LOG_H_
