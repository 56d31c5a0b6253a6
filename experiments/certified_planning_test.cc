// planner_benchmark's --certify=fcl on the 4-Panda cage: with VAMP's
// spheres some sphere-valid solutions collide as meshes; with the covering
// model (robots/spherize_lib.h) none does.
#include <algorithm>
#include <string>

#include "experiments/internal/status_test_util.h"
#include "experiments/planner_benchmark_lib.h"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

PlannerBenchmarkOptions CageFour(PandaSpheres spheres) {
  PlannerBenchmarkOptions o;
  o.planners = {"st_cbs", "arc"};
  ScenarioSpec cage{"cage", 4, true};
  cage.panda_spheres = spheres;
  o.scenarios = {cage};
  o.backends = {"vamrmp"};
  o.cage_tasks = 3;
  o.cage_seeds = 1;
  o.time_limit["cage"] = 60;
  o.certify = "fcl";
  return o;
}

TEST(CertifiedPlanningTest, OnlyTheCoveringModelsSolutionsAllHoldAsMeshes) {
  VAMRMP_ASSERT_OK_AND_ASSIGN(const PlannerBenchmarkResult vamp,
                              RunPlannerBenchmark(CageFour(PandaSpheres::kVamp59), nullptr));
  VAMRMP_ASSERT_OK_AND_ASSIGN(const PlannerBenchmarkResult covering,
                              RunPlannerBenchmark(CageFour(PandaSpheres::kCovering), nullptr));
  int vamp_collides = 0, covering_solved = 0;
  for (const PlannerTrial& t : vamp.trials) {
    ASSERT_EQ(t.certified.has_value(), t.solved) << t.Key();
    if (t.solved && !*t.certified) ++vamp_collides;
  }
  for (const PlannerTrial& t : covering.trials) {
    ASSERT_EQ(t.certified.has_value(), t.solved) << t.Key();
    if (!t.solved) continue;
    ++covering_solved;
    EXPECT_TRUE(*t.certified) << t.Key() << " collides as meshes";
  }
  EXPECT_GT(vamp_collides, 0) << "VAMP's spheres leave centimetres of mesh uncovered";
  EXPECT_GT(covering_solved, 0);
  EXPECT_NE(vamp.sweep.find("certify=fcl"), std::string::npos);
  EXPECT_NE(covering.sweep.find("panda_spheres=covering"), std::string::npos);
  const MarkdownTable table = PlannerSummaryTable(covering);
  ASSERT_EQ(table.header().back(), "certified");
  for (const auto& row : table.cells()) {
    EXPECT_EQ(row.back().substr(0, row.back().find('/')), row[3].substr(0, row[3].find('/')))
        << "every solved trial certified";
  }
  const std::string json = PlannerTrialJson(covering.trials[0]);
  EXPECT_NE(json.find("\"certified\": "), std::string::npos) << json;
}

TEST(CertifiedPlanningTest, AnUnknownCertifierIsAnError) {
  PlannerBenchmarkOptions o = CageFour(PandaSpheres::kVamp59);
  o.certify = "meshes";
  const absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("certify 'meshes'"), std::string::npos) << r.status();
  // Without --certify the table keeps its columns.
  o.certify = "";
  o.cage_tasks = 1;
  o.planners = {"st_cbs"};
  VAMRMP_ASSERT_OK_AND_ASSIGN(const PlannerBenchmarkResult plain, RunPlannerBenchmark(o, nullptr));
  EXPECT_NE(PlannerSummaryTable(plain).header().back(), "certified");
  EXPECT_EQ(plain.sweep.find("certify"), std::string::npos);
}

}  // namespace
}  // namespace vamrmp
