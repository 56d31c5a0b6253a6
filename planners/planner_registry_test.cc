#include "planners/planner_registry.h"

#include <set>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

TEST(PlannerRegistryTest, MakesEveryRegisteredPlannerUnderItsName) {
  ASSERT_EQ(PlannerNames().size(), RegisteredPlanners().size());
  std::set<std::string> unique;
  for (std::size_t k = 0; k < PlannerNames().size(); ++k) {
    const std::string& name = PlannerNames()[k];
    EXPECT_EQ(RegisteredPlanners()[k].name, name);
    EXPECT_TRUE(unique.insert(name).second) << "duplicate row " << name;
    absl::StatusOr<std::unique_ptr<Planner>> p = MakePlanner(name);
    ASSERT_TRUE(p.ok()) << p.status();
    EXPECT_EQ((*p)->name(), name);
    EXPECT_FALSE(RegisteredPlanners()[k].description.empty()) << name;
  }
  for (const std::string name : {"composite_rrt_connect", "pp_st_rrt", "rrt_connect"}) {
    EXPECT_TRUE(unique.count(name)) << name;
  }
}

// The default benchmark is the paper's five team planners, in registry
// order; the single-robot planner and the OMPL baseline run only when named.
TEST(PlannerRegistryTest, DefaultBenchmarkIsThePapersFiveTeamPlanners) {
  EXPECT_EQ(DefaultBenchmarkPlanners(),
            (std::vector<std::string>{"composite_rrt_connect", "pp_st_rrt", "mr_drrt", "arc",
                                      "st_cbs"}));
  std::vector<std::string> flagged;
  for (const PlannerEntry& e : RegisteredPlanners()) {
    if (e.in_default_benchmark) flagged.push_back(e.name);
  }
  EXPECT_EQ(flagged, DefaultBenchmarkPlanners());
  for (const std::string name : {"rrt_connect", "ompl_rrt_connect"}) {
    ASSERT_TRUE(FindPlanner(name).ok()) << name;
    EXPECT_FALSE((*FindPlanner(name))->in_default_benchmark) << name;
  }
}

TEST(PlannerRegistryTest, EveryRowHasDefaultsForEveryFamilyThatMakeAPlanner) {
  for (const PlannerEntry& e : RegisteredPlanners()) {
    EXPECT_EQ(e.defaults.size(), ScenarioFamilies().size()) << e.name;
    for (const std::string& family : ScenarioFamilies()) {
      absl::StatusOr<PlannerParams> d = DefaultPlannerParams(e.name, family);
      ASSERT_TRUE(d.ok()) << d.status();
      for (const auto& [param, value] : *d) {
        EXPECT_NE(std::find(e.parameters.begin(), e.parameters.end(), param), e.parameters.end())
            << e.name << " " << family << " " << param;
      }
      absl::StatusOr<std::unique_ptr<Planner>> p = MakePlanner(e.name, *d);
      EXPECT_TRUE(p.ok()) << e.name << " " << family << ": " << p.status();
    }
  }
  // The tuning differs per family where the C-spaces differ.
  EXPECT_NE(DefaultPlannerParams("composite_rrt_connect", "cross")->at("range"),
            DefaultPlannerParams("composite_rrt_connect", "cage")->at("range"));
  absl::StatusOr<PlannerParams> bad = DefaultPlannerParams("pp_st_rrt", "maze");
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("maze"), absl::string_view::npos) << bad.status();
  bad = DefaultPlannerParams("no_such_planner", "cage");
  EXPECT_NE(bad.status().message().find("no_such_planner"), absl::string_view::npos);
}

TEST(PlannerRegistryTest, ListsTheAcceptedParameters) {
  const PlannerEntry* pp = *FindPlanner("pp_st_rrt");
  EXPECT_EQ(pp->parameters.front(), "range");
  EXPECT_NE(std::find(pp->parameters.begin(), pp->parameters.end(), "batch_iterations"),
            pp->parameters.end());
  const PlannerEntry* c = *FindPlanner("composite_rrt_connect");
  EXPECT_EQ(c->parameters, std::vector<std::string>{"range"});
}

TEST(PlannerRegistryTest, RejectsUnknownNamesParametersAndBadValues) {
  absl::StatusOr<std::unique_ptr<Planner>> p = MakePlanner("st_cbz");
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(p.status().message().find("st_cbz"), absl::string_view::npos);
  EXPECT_NE(p.status().message().find("pp_st_rrt"), absl::string_view::npos);  // the known list
  p = MakePlanner("composite_rrt_connect", {{"batch_iterations", 3}});
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(p.status().message().find("batch_iterations"), absl::string_view::npos);
  p = MakePlanner("pp_st_rrt", {{"batch_iterations", 3.5}});
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(p.status().message().find("integer"), absl::string_view::npos);
  // The planner's own check runs when it is made.
  p = MakePlanner("rrt_connect", {{"range", -1}});
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(p.status().message().find("range"), absl::string_view::npos) << p.status();
}

TEST(ParamBinderTest, BindsGivenValuesOnlyAndChecksTypes) {
  double d = 1;
  int i = 2;
  bool b = false;
  ParamBinder ok("x", {{"d", 0.5}, {"b", 1}});
  ok.Double("d", &d);
  ok.Int("i", &i);
  ok.Bool("b", &b);
  EXPECT_TRUE(ok.Finish().ok());
  EXPECT_EQ(d, 0.5);
  EXPECT_EQ(i, 2);
  EXPECT_TRUE(b);
  EXPECT_EQ(ok.names(), (std::vector<std::string>{"d", "i", "b"}));
  ParamBinder bad_bool("x", {{"b", 2}});
  bad_bool.Bool("b", &b);
  EXPECT_NE(bad_bool.Finish().message().find("0 or 1"), absl::string_view::npos);
  ParamBinder unknown("x", {{"q", 2}});
  unknown.Int("i", &i);
  EXPECT_NE(unknown.Finish().message().find("'q'"), absl::string_view::npos);
}

TEST(PlannerRegistryTest, ParsesParameters) {
  absl::StatusOr<PlannerParams> p = ParsePlannerParams("range=1.5, batch_iterations=128");
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_EQ(p->at("range"), 1.5);
  EXPECT_EQ(p->at("batch_iterations"), 128);
  EXPECT_TRUE(ParsePlannerParams("")->empty());
  EXPECT_FALSE(ParsePlannerParams("range").ok());
  EXPECT_FALSE(ParsePlannerParams("range=fast").ok());
  EXPECT_FALSE(ParsePlannerParams("=3").ok());
  EXPECT_FALSE(ParsePlannerParams("range=nan").ok());
  EXPECT_EQ(ParsePlannerParams("range = 2")->at("range"), 2);
  const absl::Status twice = ParsePlannerParams("range=1,range=2").status();
  EXPECT_NE(twice.message().find("twice"), absl::string_view::npos) << twice;
}

}  // namespace
}  // namespace vamrmp
