// Viewer pages (viewer/solution_page.h) of planner benchmark trials: which
// trials get one, what the page and its file are called, and how a trial of
// a result file is planned again, deterministically from its seeds, since
// result files hold numbers, not paths. Used by `planner_benchmark
// --view=DIR` and `//experiments:view`.
//
//   absl::StatusOr<TrialSelection> pick = TrialSelection::Parse("first");
//   absl::StatusOr<TrialLog> log = ReadResultFile("run.jsonl");
//   absl::StatusOr<ReplayedTrial> again = ReplayTrial(log->trials[0], *ParseSweepSettings(log->header));
//   WriteTrialPage("pages/", log->trials[0], again->problem, again->paths, "");
#ifndef VAMRMP_EXPERIMENTS_TRIAL_PAGES_H_
#define VAMRMP_EXPERIMENTS_TRIAL_PAGES_H_

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "experiments/planner_benchmark_lib.h"
#include "experiments/trial_log.h"
#include "planners/planner.h"
#include "primitives/path.h"

namespace vamrmp {

// Which trials get a page. "first": the first solved trial of each planner
// x scenario (one page each, the default); "all": every solved trial; else a
// comma-separated list of trial keys or key prefixes
// ("planner/scenario/backend/task/seed", e.g. "pp_st_rrt/cage-4/"): every
// matching trial, solved or not (an unsolved one shows its straight start
// -> goal motion).
class TrialSelection {
 public:
  static absl::StatusOr<TrialSelection> Parse(const std::string& spec);
  // Whether `trial` gets a page; "first" remembers what it has taken.
  bool Take(const PlannerTrial& trial);

 private:
  enum class Mode { kFirst, kAll, kKeys } mode_ = Mode::kFirst;
  std::vector<std::string> prefixes_;
  std::set<std::pair<std::string, std::string>> taken_;  // (planner, scenario)
};

// "<planner>_<scenario>_<backend>_task<T>_seed<S>.html".
std::string TrialPageFileName(const PlannerTrial& trial);

// Writes the page of `paths` (the trial's solution; if empty, the straight
// start -> goal motion of `problem`) into directory `dir` (created if
// missing), titled with the trial; `note` is appended to its description.
// Returns the file's path.
absl::StatusOr<std::string> WriteTrialPage(const std::string& dir, const PlannerTrial& trial,
                                           const PlanningProblem& problem, const PathSet& paths,
                                           const std::string& note);

// How the trials of a result file ran, from its sweep description
// (SweepDescription): the task seed base, every planner's parameters per
// scenario family, the time limits per scenario label.
struct SweepSettings {
  uint64_t task_seed_base = 1;
  std::map<std::string, PlannerParams> params;  // "planner@family"
  std::map<std::string, double> time_limits;    // scenario label
};
absl::StatusOr<SweepSettings> ParseSweepSettings(const TrialLogHeader& header);

// A trial planned again: its scenario and task, and the planner run with its
// seed, parameters and backend. Planners are deterministic given the seed,
// so a trial that was solved within its limit is solved again with the same
// paths (and iterations: `same_as_logged` says whether they match). The
// time limit is `time_limit_factor` x the logged one, so a loaded machine
// does not cut the search short.
struct ReplayedTrial {
  PlanningProblem problem;
  PathSet paths;  // empty if not solved
  uint64_t iterations = 0;
  bool same_as_logged = false;
};
absl::StatusOr<ReplayedTrial> ReplayTrial(const PlannerTrial& trial, const SweepSettings& sweep,
                                          double time_limit_factor = 10);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_TRIAL_PAGES_H_
