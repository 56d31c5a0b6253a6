// The built-in scenarios written as problem files read back as the same
// problems, and plan the same way.
#include <cmath>

#include "gtest/gtest.h"
#include "experiments/scenarios.h"
#include "planners/planner_registry.h"
#include "primitives/motion_validation.h"
#include "problems/problem_file.h"

namespace vamrmp {
namespace {

void ExpectSameTeam(const Team& a, const Team& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.model(i).name(), b.model(i).name());
    EXPECT_EQ(a.model(i).description().lower, b.model(i).description().lower);
    EXPECT_EQ(a.model(i).description().upper, b.model(i).description().upper);
    const Pose& x = a.mount(i).X_WB();
    const Pose& y = b.mount(i).X_WB();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(x.rotation().r[r][c], y.rotation().r[r][c], 1e-6);
      }
    }
    EXPECT_NEAR(x.translation().x, y.translation().x, 1e-6);
    EXPECT_NEAR(x.translation().y, y.translation().y, 1e-6);
    EXPECT_NEAR(x.translation().z, y.translation().z, 1e-6);
  }
  ASSERT_EQ(a.world().size(), b.world().size());
  ASSERT_EQ(a.world().num_cylinders(), b.world().num_cylinders());
  for (std::size_t k = 0; k < a.world().num_cylinders(); ++k) {
    const Cylinder& c = a.world().cylinders()[k];
    const Cylinder& d = b.world().cylinders()[k];
    EXPECT_NEAR(c.p0.x, d.p0.x, 1e-6);
    EXPECT_NEAR(c.p0.y, d.p0.y, 1e-6);
    EXPECT_NEAR(c.p0.z, d.p0.z, 1e-6);
    EXPECT_NEAR(c.p1.x, d.p1.x, 1e-6);
    EXPECT_NEAR(c.p1.y, d.p1.y, 1e-6);
    EXPECT_NEAR(c.p1.z, d.p1.z, 1e-6);
    EXPECT_EQ(c.radius, d.radius);
  }
}

TEST(ScenarioProblemFilesTest, EveryScenarioRoundTrips) {
  for (const char* label : {"cage-4", "cage-8-empty", "cross-8", "hetero-4"}) {
    SCOPED_TRACE(label);
    const Scenario s = *MakeScenario(*ParseScenarioLabel(label));
    const Task task = *SampleTask(s, 3);
    const PlanningProblem p{s.team, task.start, task.goal};
    absl::StatusOr<std::string> text = ProblemYaml(p);
    ASSERT_TRUE(text.ok()) << text.status();
    absl::StatusOr<PlanningProblem> q = ParseProblemFile(*text, label);
    ASSERT_TRUE(q.ok()) << q.status();
    EXPECT_EQ(q->start, p.start);
    EXPECT_EQ(q->goal, p.goal);
    ExpectSameTeam(*p.team, *q->team);
  }
}

TEST(ScenarioProblemFilesTest, ARoundTrippedCrossPlansLikeTheOriginal) {
  // The cross has no rotations or obstacles, so the read problem is
  // bit-identical and a seeded planner makes the same decisions.
  const Scenario s = *MakeScenario(*ParseScenarioLabel("cross-4"));
  const Task task = *SampleTask(s, 1);
  const PlanningProblem p{s.team, task.start, task.goal};
  const PlanningProblem q = *ParseProblemFile(*ProblemYaml(p), "cross-4");
  std::unique_ptr<Planner> planner = *MakePlanner("pp_st_rrt");
  const PlannerOptions o{.seed = 2, .time_limit_seconds = 30};
  std::unique_ptr<ValidationBackend> a = MakeVamrmpBackend(p.team), b = MakeVamrmpBackend(q.team);
  const PlanResult ra = planner->Plan(p, o, *a);
  const PlanResult rb = planner->Plan(q, o, *b);
  ASSERT_TRUE(ra.solved()) << ra.status;
  ASSERT_TRUE(rb.solved()) << rb.status;
  ASSERT_EQ(ra.paths.size(), rb.paths.size());
  for (std::size_t i = 0; i < ra.paths.size(); ++i) {
    EXPECT_TRUE(std::equal(ra.paths[i].states().begin(), ra.paths[i].states().end(),
                           rb.paths[i].states().begin(), rb.paths[i].states().end()));
  }
}

}  // namespace
}  // namespace vamrmp
