// Planners by name: one table of rows (name, factory, accepted parameters,
// default parameters per scenario family), so experiments take
// `--planners=composite_rrt_connect,pp_st_rrt` and `--planner_params=range=2`
// and gain a new planner without code changes.
//
//   absl::StatusOr<PlannerParams> params = DefaultPlannerParams("pp_st_rrt", "cage");
//   absl::StatusOr<std::unique_ptr<Planner>> planner = MakePlanner("pp_st_rrt", *params);
//   PlanResult r = (*planner)->Plan(problem, options, *backend);
//
// Adding a planner = its library + one row in Rows() of planner_registry.cc
// (and the library in the registry's BUILD deps):
//
//   PlannerRow<MyParams, MyPlanner>(
//       "my_planner", "one line for --help",
//       [](ParamBinder& b, MyParams& p) {     // every tunable field, by name
//         b.Double("range", &p.range);
//         b.Int("roadmap_size", &p.roadmap_size);
//         b.Bool("use_wait", &p.use_wait);    // 0 or 1
//       },
//       {{"cage", {{"range", 2.0}}},           // defaults per scenario family:
//        {"cross", {{"range", 3.0}}},          // one entry for each of
//        {"hetero", {{"range", 2.0}}}}),       // ScenarioFamilies() (tested)
//
// MyPlanner must be constructible from MyParams; a parameter left out of a
// family's defaults keeps MyParams' default value.
#ifndef VAMRMP_PLANNERS_PLANNER_REGISTRY_H_
#define VAMRMP_PLANNERS_PLANNER_REGISTRY_H_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "planners/planner.h"

namespace vamrmp {

// Parameter name -> value (integers and booleans too, checked when bound).
using PlannerParams = std::map<std::string, double>;

// "name=value,name=value" (empty: no parameters); kInvalidArgument naming
// the malformed entry.
absl::StatusOr<PlannerParams> ParsePlannerParams(const std::string& text);

// Binds parameter names to fields of a planner's params struct: a field is
// overwritten iff its name is in the given PlannerParams.
class ParamBinder {
 public:
  ParamBinder(std::string planner, PlannerParams params)
      : planner_(std::move(planner)), params_(std::move(params)) {}

  void Double(const std::string& name, double* field);
  // The value must be an integer of magnitude at most 1e9.
  void Int(const std::string& name, int* field);
  // The value must be 0 or 1.
  void Bool(const std::string& name, bool* field);

  // The names bound so far, in binding order.
  const std::vector<std::string>& names() const { return names_; }
  // OK, or kInvalidArgument naming the first bad value or a given parameter
  // that no field took (listing the known names).
  absl::Status Finish() const;

 private:
  std::string planner_;
  PlannerParams params_;
  std::vector<std::string> names_;
  absl::Status bad_;
};

// One row of the registry.
struct PlannerEntry {
  std::string name;
  std::string description;
  // The parameter names the planner accepts, in binding order.
  std::vector<std::string> parameters;
  // Scenario family -> defaults (a subset of `parameters`).
  std::map<std::string, PlannerParams> defaults;
  // Makes the planner; kInvalidArgument for an unknown parameter or a bad
  // value (the planner's CheckParams included).
  std::function<absl::StatusOr<std::unique_ptr<Planner>>(const PlannerParams&)> make;
  // Whether experiments run it when no planner is named: the paper's team
  // planners do; single-robot planners and baselines are opt-in.
  bool in_default_benchmark = true;
};

// A row for PlannerT constructed from Params, whose fields `bind` names.
template <class Params, class PlannerT>
PlannerEntry PlannerRow(std::string name, std::string description,
                        void (*bind)(ParamBinder&, Params&),
                        std::map<std::string, PlannerParams> defaults) {
  PlannerEntry e;
  {
    Params unused;
    ParamBinder names(name, {});
    bind(names, unused);
    e.parameters = names.names();
  }
  e.name = name;
  e.description = std::move(description);
  e.defaults = std::move(defaults);
  e.make = [name, bind](const PlannerParams& values)
      -> absl::StatusOr<std::unique_ptr<Planner>> {
    Params p;
    ParamBinder binder(name, values);
    bind(binder, p);
    if (absl::Status s = binder.Finish(); !s.ok()) return s;
    std::unique_ptr<Planner> planner = std::make_unique<PlannerT>(p);
    if (absl::Status s = planner->CheckParams(); !s.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(name, ": ", s.message()));
    }
    return planner;
  };
  return e;
}

// Every row, in the order experiments list the planners.
const std::vector<PlannerEntry>& RegisteredPlanners();
// Their names, in that order.
const std::vector<std::string>& PlannerNames();
// The names of the rows with in_default_benchmark, in that order (what
// planner_benchmark runs by default: the paper's five team planners).
const std::vector<std::string>& DefaultBenchmarkPlanners();
// The row of `name`; kInvalidArgument for an unknown name (listing the
// known ones).
absl::StatusOr<const PlannerEntry*> FindPlanner(const std::string& name);

absl::StatusOr<std::unique_ptr<Planner>> MakePlanner(const std::string& name,
                                                     const PlannerParams& params = {});

// The scenario families planners are tuned for: "cage", "cross", "hetero".
const std::vector<std::string>& ScenarioFamilies();
// The planner's tuned parameters for a family (the paper tunes per
// scenario, constant across backends). kInvalidArgument for an unknown
// planner or family, naming it.
absl::StatusOr<PlannerParams> DefaultPlannerParams(const std::string& planner,
                                                   const std::string& family);

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_PLANNER_REGISTRY_H_
