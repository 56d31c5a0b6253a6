#include "planners/planner_registry.h"

#include <cmath>
#include <functional>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "planners/composite_rrt_connect.h"
#include "planners/ompl/ompl_planner.h"
#include "planners/pp_st_rrt.h"
#include "planners/rrt_connect.h"

namespace vamrmp {
namespace {

// Binds parameter names to fields of a planner's params struct.
class ParamBinder {
 public:
  ParamBinder(const std::string& planner, const PlannerParams& params)
      : planner_(planner), params_(params) {}

  void Double(const std::string& name, double* field) {
    known_.push_back(name);
    if (auto it = params_.find(name); it != params_.end()) *field = it->second;
  }
  void Int(const std::string& name, int* field) {
    known_.push_back(name);
    if (auto it = params_.find(name); it != params_.end()) {
      if (it->second != std::floor(it->second) || std::fabs(it->second) > 1e9) {
        bad_ = absl::InvalidArgumentError(absl::StrFormat(
            "%s: parameter %s must be an integer, got %g", planner_, name, it->second));
      }
      *field = static_cast<int>(it->second);
    }
  }
  absl::Status Finish() const {
    if (!bad_.ok()) return bad_;
    for (const auto& [name, value] : params_) {
      if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s has no parameter '%s' (known: %s)", planner_, name, absl::StrJoin(known_, ", ")));
      }
    }
    return absl::OkStatus();
  }

 private:
  std::string planner_;
  const PlannerParams& params_;
  std::vector<std::string> known_;
  absl::Status bad_;
};

}  // namespace

const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string> names = {"composite_rrt_connect", "pp_st_rrt",
                                                 "rrt_connect", "ompl_rrt_connect",
                                                 "ompl_kpiece1"};
  return names;
}

absl::StatusOr<PlannerParams> ParsePlannerParams(const std::string& text) {
  PlannerParams params;
  if (text.empty()) return params;
  for (absl::string_view entry : absl::StrSplit(text, ',')) {
    entry = absl::StripAsciiWhitespace(entry);
    const std::vector<std::string> kv = absl::StrSplit(entry, absl::MaxSplits('=', 1));
    double value = 0;
    if (kv.size() != 2 || kv[0].empty() || !absl::SimpleAtod(kv[1], &value) ||
        !std::isfinite(value)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("planner parameter '%s' is not name=number", entry));
    }
    params[kv[0]] = value;
  }
  return params;
}

absl::StatusOr<std::unique_ptr<Planner>> MakePlanner(const std::string& name,
                                                     const PlannerParams& params) {
  ParamBinder bind(name, params);
  std::unique_ptr<Planner> planner;
  if (name == "rrt_connect") {
    RrtConnectParams p;
    bind.Double("range", &p.range);
    planner = std::make_unique<RrtConnectPlanner>(p);
  } else if (name == "composite_rrt_connect") {
    CompositeRrtConnectParams p;
    bind.Double("range", &p.range);
    planner = std::make_unique<CompositeRrtConnectPlanner>(p);
  } else if (name == "pp_st_rrt") {
    PpStRrtParams p;
    bind.Double("range", &p.range);
    bind.Int("batch_iterations", &p.batch_iterations);
    bind.Double("initial_bound_factor", &p.initial_bound_factor);
    bind.Double("bound_growth", &p.bound_growth);
    bind.Double("max_bound_factor", &p.max_bound_factor);
    bind.Int("goal_roots_per_batch", &p.goal_roots_per_batch);
    bind.Int("sample_attempts", &p.sample_attempts);
    planner = std::make_unique<PpStRrtPlanner>(p);
  } else if (name == "ompl_rrt_connect" || name == "ompl_kpiece1") {
    OmplPlannerParams p;
    p.algorithm = name == "ompl_rrt_connect" ? OmplAlgorithm::kRrtConnect : OmplAlgorithm::kKpiece1;
    bind.Double("range", &p.range);
    planner = std::make_unique<OmplPlanner>(p);
  } else {
    return absl::InvalidArgumentError(absl::StrFormat("unknown planner '%s' (known: %s)", name,
                                                      absl::StrJoin(PlannerNames(), ", ")));
  }
  if (absl::Status s = bind.Finish(); !s.ok()) return s;
  return planner;
}

}  // namespace vamrmp
