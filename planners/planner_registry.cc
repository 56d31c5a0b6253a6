#include "planners/planner_registry.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "planners/arc.h"
#include "planners/composite_rrt_connect.h"
#include "planners/mr_drrt.h"
#include "planners/ompl/ompl_planner.h"
#include "planners/pp_st_rrt.h"
#include "planners/rrt_connect.h"
#include "planners/st_cbs.h"

namespace vamrmp {
namespace {

// The space-time RRT's parameters, which PP-ST-RRT and ST-CBS share (the
// same names and meanings in both parameter structs).
template <class Params>
void BindSpaceTimeTree(ParamBinder& b, Params& p) {
  b.Double("range", &p.range);
  b.Int("batch_iterations", &p.batch_iterations);
  b.Double("initial_bound_factor", &p.initial_bound_factor);
  b.Double("bound_growth", &p.bound_growth);
  b.Double("max_bound_factor", &p.max_bound_factor);
  b.Int("sample_attempts", &p.sample_attempts);
}

// The table. Ranges are in each scenario's C-space units: radians for Panda
// joints, metres for the discs and spheres; composite ranges are in the
// product space, so they are larger than single-robot ones.
std::vector<PlannerEntry> Rows() {
  std::vector<PlannerEntry> rows;
  rows.push_back(PlannerRow<CompositeRrtConnectParams, CompositeRrtConnectPlanner>(
      "composite_rrt_connect", "RRT-Connect in the team's composite C-space, edges by MV",
      [](ParamBinder& b, CompositeRrtConnectParams& p) { b.Double("range", &p.range); },
      {{"cage", {{"range", 3.0}}}, {"cross", {{"range", 4.0}}}, {"hetero", {{"range", 3.0}}}}));
  rows.push_back(PlannerRow<PpStRrtParams, PpStRrtPlanner>(
      "pp_st_rrt", "prioritized planning, a space-time RRT per robot",
      [](ParamBinder& b, PpStRrtParams& p) {
        BindSpaceTimeTree(b, p);
        b.Int("goal_roots_per_batch", &p.goal_roots_per_batch);
      },
      {{"cage", {{"range", 2.0}}}, {"cross", {{"range", 3.0}}}, {"hetero", {{"range", 2.0}}}}));
  rows.push_back(PlannerRow<MrDrrtParams, MrDrrtPlanner>(
      "mr_drrt", "discrete RRT over per-robot PRM roadmaps, composite edges by MV",
      [](ParamBinder& b, MrDrrtParams& p) {
        b.Int("roadmap_size", &p.roadmap_size);
        b.Int("k", &p.k);
        b.Int("n_it", &p.n_it);
        b.Double("goal_bias", &p.goal_bias);
        b.Double("detour", &p.detour);
        b.Double("max_growth", &p.max_growth);
        b.Bool("lazy", &p.lazy);
      },
      // Chosen by sweeping roadmap_size {50..400} x k {5, 10, 15} in
      // planner_benchmark: 100 vertices solve every cage and hetero trial
      // (more only cost neighbour searches); on the obstacle-free cross,
      // k = 5 keeps edges short, so 16 discs coordinate in finer steps.
      {{"cage", {{"roadmap_size", 100}, {"k", 10}}},
       {"cross", {{"roadmap_size", 100}, {"k", 5}}},
       {"hetero", {{"roadmap_size", 100}, {"k", 10}}}}));
  rows.push_back(PlannerRow<ArcParams, ArcPlanner>(
      "arc", "adaptive robot coordination: single-robot paths, FFC, local Composite RRT-C repairs",
      [](ParamBinder& b, ArcParams& p) {
        b.Double("range", &p.range);
        b.Double("composite_range", &p.composite_range);
        b.Int("shortcut_attempts", &p.shortcut_attempts);
        b.Int("initial_window", &p.initial_window);
        b.Double("window_factor", &p.window_factor);
        b.Int("window_growth", &p.window_growth);
        b.Double("local_margin", &p.local_margin);
        b.Int("subproblem_iterations", &p.subproblem_iterations);
        b.Int("couple_after", &p.couple_after);
        b.Bool("wait_repair", &p.wait_repair);
        b.Bool("check_others", &p.check_others);
        b.Int("others_retries", &p.others_retries);
      },
      {{"cage", {{"range", 2.0}, {"composite_range", 3.0}}},
       {"cross", {{"range", 3.0}, {"composite_range", 4.0}, {"wait_repair", 1}}},
       {"hetero", {{"range", 2.0}, {"composite_range", 3.0}}}}));
  rows.push_back(PlannerRow<RrtConnectParams, RrtConnectPlanner>(
      "rrt_connect", "single-robot RRT-Connect (teams of one robot)",
      [](ParamBinder& b, RrtConnectParams& p) { b.Double("range", &p.range); },
      {{"cage", {{"range", 2.0}}}, {"cross", {{"range", 3.0}}}, {"hetero", {{"range", 2.0}}}}));
  rows.back().in_default_benchmark = false;  // plans one robot, not a team
  rows.push_back(PlannerRow<StCbsParams, StCbsPlanner>(
      "st_cbs", "conflict-based search, a space-time RRT per robot under constraints, FFC",
      [](ParamBinder& b, StCbsParams& p) {
        b.Int("window", &p.window);
        BindSpaceTimeTree(b, p);
        b.Int("replan_samples", &p.replan_samples);
        b.Int("max_ct_nodes", &p.max_ct_nodes);
        b.Bool("keep_prefix", &p.keep_prefix);
      },
      {{"cage", {{"range", 2.0}}}, {"cross", {{"range", 3.0}}}, {"hetero", {{"range", 2.0}}}}));
  // OMPL's RRTConnect on our primitives (planners/ompl): the baseline a user
  // would otherwise write. range 0 keeps OMPL's default (a fifth of the
  // space's largest extent). Other OMPL planners run through OmplPlanner or
  // the adapter directly (projection-based ones such as KPIECE1 need a
  // projection for a team's compound space, which OMPL does not provide).
  rows.push_back(PlannerRow<OmplRrtConnectParams, OmplRrtConnectPlanner>(
      "ompl_rrt_connect", "OMPL's RRTConnect on our checker (composite space for teams)",
      [](ParamBinder& b, OmplRrtConnectParams& p) { b.Double("range", &p.range); },
      {{"cage", {}}, {"cross", {}}, {"hetero", {}}}));
  rows.back().in_default_benchmark = false;  // a baseline row, run when named
  return rows;
}

}  // namespace

void ParamBinder::Double(const std::string& name, double* field) {
  names_.push_back(name);
  if (auto it = params_.find(name); it != params_.end()) *field = it->second;
}

void ParamBinder::Int(const std::string& name, int* field) {
  names_.push_back(name);
  auto it = params_.find(name);
  if (it == params_.end()) return;
  if (it->second != std::floor(it->second) || std::fabs(it->second) > 1e9) {
    if (bad_.ok()) {
      bad_ = absl::InvalidArgumentError(absl::StrFormat(
          "%s: parameter %s must be an integer, got %g", planner_, name, it->second));
    }
    return;
  }
  *field = static_cast<int>(it->second);
}

void ParamBinder::Bool(const std::string& name, bool* field) {
  names_.push_back(name);
  auto it = params_.find(name);
  if (it == params_.end()) return;
  if (it->second != 0 && it->second != 1) {
    if (bad_.ok()) {
      bad_ = absl::InvalidArgumentError(absl::StrFormat(
          "%s: parameter %s must be 0 or 1, got %g", planner_, name, it->second));
    }
    return;
  }
  *field = it->second == 1;
}

absl::Status ParamBinder::Finish() const {
  if (!bad_.ok()) return bad_;
  for (const auto& [name, value] : params_) {
    if (std::find(names_.begin(), names_.end(), name) == names_.end()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s has no parameter '%s' (known: %s)", planner_, name, absl::StrJoin(names_, ", ")));
    }
  }
  return absl::OkStatus();
}

const std::vector<PlannerEntry>& RegisteredPlanners() {
  static const std::vector<PlannerEntry>* rows = new std::vector<PlannerEntry>(Rows());
  return *rows;
}

const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string>* names = [] {
    auto* v = new std::vector<std::string>;
    for (const PlannerEntry& e : RegisteredPlanners()) v->push_back(e.name);
    return v;
  }();
  return *names;
}

const std::vector<std::string>& DefaultBenchmarkPlanners() {
  static const std::vector<std::string>* names = [] {
    auto* v = new std::vector<std::string>;
    for (const PlannerEntry& e : RegisteredPlanners()) {
      if (e.in_default_benchmark) v->push_back(e.name);
    }
    return v;
  }();
  return *names;
}

absl::StatusOr<const PlannerEntry*> FindPlanner(const std::string& name) {
  for (const PlannerEntry& e : RegisteredPlanners()) {
    if (e.name == name) return &e;
  }
  return absl::InvalidArgumentError(absl::StrFormat("unknown planner '%s' (known: %s)", name,
                                                    absl::StrJoin(PlannerNames(), ", ")));
}

absl::StatusOr<std::unique_ptr<Planner>> MakePlanner(const std::string& name,
                                                     const PlannerParams& params) {
  absl::StatusOr<const PlannerEntry*> entry = FindPlanner(name);
  if (!entry.ok()) return entry.status();
  return (*entry)->make(params);
}

const std::vector<std::string>& ScenarioFamilies() {
  static const std::vector<std::string>* families =
      new std::vector<std::string>{"cage", "cross", "hetero"};
  return *families;
}

absl::StatusOr<PlannerParams> DefaultPlannerParams(const std::string& planner,
                                                   const std::string& family) {
  absl::StatusOr<const PlannerEntry*> entry = FindPlanner(planner);
  if (!entry.ok()) return entry.status();
  auto it = (*entry)->defaults.find(family);
  if (it == (*entry)->defaults.end()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s has no defaults for scenario family '%s' (known: %s)", planner, family,
                        absl::StrJoin(ScenarioFamilies(), ", ")));
  }
  return it->second;
}

absl::StatusOr<PlannerParams> ParsePlannerParams(const std::string& text) {
  PlannerParams params;
  if (text.empty()) return params;
  for (absl::string_view entry : absl::StrSplit(text, ',')) {
    entry = absl::StripAsciiWhitespace(entry);
    const std::vector<absl::string_view> kv = absl::StrSplit(entry, absl::MaxSplits('=', 1));
    double value = 0;
    if (kv.size() != 2 || absl::StripAsciiWhitespace(kv[0]).empty() ||
        !absl::SimpleAtod(kv[1], &value) || !std::isfinite(value)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("planner parameter '%s' is not name=number", entry));
    }
    const std::string name(absl::StripAsciiWhitespace(kv[0]));
    if (params.count(name) != 0) {
      return absl::InvalidArgumentError(
          absl::StrFormat("planner parameter '%s' is given twice", name));
    }
    params[name] = value;
  }
  return params;
}

}  // namespace vamrmp
