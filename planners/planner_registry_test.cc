#include "planners/planner_registry.h"

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

TEST(PlannerRegistryTest, MakesEveryRegisteredPlanner) {
  for (const std::string& name : PlannerNames()) {
    absl::StatusOr<std::unique_ptr<Planner>> p = MakePlanner(name, {{"range", 1.5}});
    ASSERT_TRUE(p.ok()) << p.status();
    EXPECT_EQ((*p)->name(), name);
  }
}

TEST(PlannerRegistryTest, RejectsUnknownNamesAndParameters) {
  absl::StatusOr<std::unique_ptr<Planner>> p = MakePlanner("no_such_planner");
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(p.status().message().find("no_such_planner"), absl::string_view::npos);
  p = MakePlanner("composite_rrt_connect", {{"batch_iterations", 3}});
  EXPECT_NE(p.status().message().find("batch_iterations"), absl::string_view::npos);
  p = MakePlanner("pp_st_rrt", {{"batch_iterations", 3.5}});
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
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
}

}  // namespace
}  // namespace vamrmp
