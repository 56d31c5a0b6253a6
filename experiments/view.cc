// Viewer pages of the trials in a planner benchmark result file (the trial
// log of --output, .jsonl, or the --json file): each chosen trial is planned
// again from its seeds (result files hold numbers, not paths; planners are
// deterministic given the seed) and written as a self-contained HTML page
// (viewer/solution_page.h) to open in a browser, from file://.
//
//   bazel run //experiments:view -- --out=pages run.jsonl                # first solved per planner x scenario
//   bazel run //experiments:view -- --out=pages --trials=all run.json
//   bazel run //experiments:view -- --out=pages --trials=pp_st_rrt/cage-4/vamrmp/0/1 run.jsonl
//
// A re-planned trial whose outcome or iteration count differs from the log
// (it hit the time limit on one run but not the other) is still written, and
// its page and the output say so.
#include <iostream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_format.h"
#include "io/report_writer.h"
#include "experiments/trial_log.h"
#include "experiments/trial_pages.h"

ABSL_FLAG(std::string, out, "", "directory for the pages (created if missing)");
ABSL_FLAG(std::string, trials, "first",
          "which trials: first (the first solved per planner x scenario), all (every solved), "
          "or trial keys / key prefixes, comma-separated (planner/scenario/backend/task/seed)");
ABSL_FLAG(double, time_limit_factor, 10,
          "re-plan with this many times each trial's logged time limit");

namespace vamrmp {
namespace {

int Fail(const std::string& message) {
  std::cerr << "view: " << message << "\n";
  return 2;
}

int Main(const std::vector<std::string>& files) {
  const std::string out = UserPath(absl::GetFlag(FLAGS_out));
  if (out.empty()) return Fail("--out: name the directory for the pages");
  if (files.size() != 1) {
    return Fail("name one result file (a trial log .jsonl or a --json .json file)");
  }
  if (!(absl::GetFlag(FLAGS_time_limit_factor) > 0)) {
    return Fail(absl::StrFormat("--time_limit_factor: %g is not positive",
                                absl::GetFlag(FLAGS_time_limit_factor)));
  }
  if (absl::Status s = CheckWritableDirectory(out); !s.ok()) return Fail(std::string(s.message()));
  absl::StatusOr<TrialSelection> selection = TrialSelection::Parse(absl::GetFlag(FLAGS_trials));
  if (!selection.ok()) return Fail("--trials: " + std::string(selection.status().message()));
  absl::StatusOr<TrialLog> log = ReadResultFile(UserPath(files[0]));
  if (!log.ok()) return Fail(std::string(log.status().message()));
  absl::StatusOr<SweepSettings> sweep = ParseSweepSettings(log->header);
  if (!sweep.ok()) return Fail(std::string(sweep.status().message()));
  int written = 0, differing = 0;
  for (const PlannerTrial& trial : log->trials) {
    if (!selection->Take(trial)) continue;
    absl::StatusOr<ReplayedTrial> again =
        ReplayTrial(trial, *sweep, absl::GetFlag(FLAGS_time_limit_factor));
    if (!again.ok()) return Fail(std::string(again.status().message()));
    std::string note;
    if (!again->same_as_logged) {
      ++differing;
      note = absl::StrFormat(
          "Planned again, this run differs from the log (%d iterations, the log has %d).",
          again->iterations, trial.iterations);
    }
    absl::StatusOr<std::string> file = WriteTrialPage(out, trial, again->problem, again->paths, note);
    if (!file.ok()) return Fail(std::string(file.status().message()));
    std::cerr << "[view] " << trial.Key() << " -> " << *file << (note.empty() ? "" : " (")
              << note << (note.empty() ? "" : ")") << "\n";
    ++written;
  }
  if (written == 0) {
    return Fail(absl::StrFormat("no trial of %s matches --trials=%s (%d trials in the file)",
                                files[0], absl::GetFlag(FLAGS_trials), log->trials.size()));
  }
  std::cout << absl::StrFormat("%d pages in %s%s\n", written, out,
                               differing ? absl::StrFormat(" (%d re-planned differently)", differing)
                                         : "");
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "Viewer pages (HTML) of the trials in a planner benchmark result file: view --out=DIR "
      "[--trials=first|all|KEYS] RESULTS.jsonl|RESULTS.json");
  std::vector<char*> positional = absl::ParseCommandLine(argc, argv);
  return vamrmp::Main(std::vector<std::string>(positional.begin() + 1, positional.end()));
}
