#include "experiments/scenarios.h"

#include "experiments/internal/status_test_util.h"
#include "gtest/gtest.h"
#include "primitives/baselines/sequential_sphere.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

// The composite configuration is valid by an independent backend ("ss"):
// every robot free of itself and the obstacles, no two robots touching.
void ExpectValidComposite(const Scenario& s, const std::vector<std::vector<float>>& q) {
  ASSERT_TRUE(s.team->CheckComposite(q).ok());
  PathSet paths;
  for (std::size_t i = 0; i < q.size(); ++i) {
    VAMRMP_ASSERT_OK_AND_ASSIGN(RobotPath p, RobotPath::FromStates(s.team->dimensions()[i], q[i]));
    paths.push_back(std::move(p));
  }
  auto ss = MakeSequentialSphereBackend(s.team);
  VAMRMP_ASSERT_OK_AND_ASSIGN(const bool valid, ss->MotionValidation(paths));
  EXPECT_TRUE(valid) << s.label;
}

Vector3 TcpInWorld(const Scenario& s, std::size_t i, const std::vector<float>& q) {
  return s.team->mount(i).ToWorld(PandaTcpPoseScalar(q.data()).translation());
}

TEST(ScenariosTest, CageTasksAreValidWithTheToolInsideTheCage) {
  for (const int n : {4, 8, 16}) {
    for (const bool obstacles : {true, false}) {
      auto s = MakeScenario({"cage", n, obstacles});
      ASSERT_TRUE(s.ok()) << s.status();
      EXPECT_EQ(s->team->size(), static_cast<std::size_t>(n));
      EXPECT_EQ(s->team->world().size(), obstacles ? 12u : 0u);
      auto task = SampleTask(*s, 11);
      ASSERT_TRUE(task.ok()) << task.status();
      ExpectValidComposite(*s, task->start);
      ExpectValidComposite(*s, task->goal);
      for (std::size_t i = 0; i < task->start.size(); ++i) {
        EXPECT_TRUE(CageInterior().Contains(TcpInWorld(*s, i, task->start[i])));
        EXPECT_TRUE(CageInterior().Contains(TcpInWorld(*s, i, task->goal[i])));
      }
    }
  }
}

TEST(ScenariosTest, SameSeedSameTaskOtherSeedOtherTask) {
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Scenario s, MakeScenario({"cage", 4, true}));
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Task a, SampleTask(s, 5));
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Task b, SampleTask(s, 5));
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Task c, SampleTask(s, 6));
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_NE(a.start, c.start);
  EXPECT_NE(a.start, a.goal);
}

TEST(ScenariosTest, CrossRowsSwap) {
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Scenario s, MakeScenario({"cross", 16, true}));
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Task t, SampleTask(s, 1));
  ASSERT_EQ(t.start.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(t.goal[i][0], t.start[i][0]);
    EXPECT_EQ(t.goal[i][1], -t.start[i][1]);
  }
  ExpectValidComposite(s, t.start);
  ExpectValidComposite(s, t.goal);
}

TEST(ScenariosTest, HeteroPandaGoalsReachIntoTheCorridor) {
  auto s = MakeScenario({"hetero", 4, true});
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->team->size(), 12u);
  EXPECT_EQ(s->label, "hetero-4+8");
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Task t, SampleTask(*s, 3));
  ExpectValidComposite(*s, t.start);
  ExpectValidComposite(*s, t.goal);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(HeteroCorridor().Contains(TcpInWorld(*s, i, t.goal[i])));
  for (std::size_t k = 4; k < 12; ++k) EXPECT_EQ(t.goal[k][0], -t.start[k][0]) << "spheres swap ends";
}

TEST(ScenariosTest, BadNamesAndSizesAreRejected) {
  EXPECT_NE(std::string(MakeScenario({"maze", 4, true}).status().message()).find("unknown scenario 'maze'"),
            std::string::npos);
  EXPECT_FALSE(MakeScenario({"cage", 5, true}).ok());
  EXPECT_FALSE(MakeScenario({"cross", 7, true}).ok());
  EXPECT_FALSE(MakeScenario({"hetero", 6, true}).ok());
  EXPECT_FALSE(MakeScenario({"cross", 4, false}).ok());
  EXPECT_TRUE(ParseScenarioLabel("cage-8-empty").ok());
  // ScenarioLabel is the label MakeScenario gives.
  for (const ScenarioSpec& spec : {ScenarioSpec{"cage", 8, false}, ScenarioSpec{"cross", 16, true},
                                  ScenarioSpec{"hetero", 4, true}}) {
    VAMRMP_ASSERT_OK_AND_ASSIGN(const Scenario made, MakeScenario(spec));
    EXPECT_EQ(ScenarioLabel(spec), made.label);
  }
  EXPECT_EQ(ScenarioLabel({"hetero", 8, true}), "hetero-8+16");
  EXPECT_FALSE(ParseScenarioLabel("cage-x").ok());
  EXPECT_FALSE(ParseScenarioLabel("cage-8-full").ok());
  VAMRMP_ASSERT_OK_AND_ASSIGN(const ScenarioSpec spec, ParseScenarioLabel("cage-16-empty"));
  EXPECT_EQ(spec.name, "cage");
  EXPECT_EQ(spec.size, 16);
  EXPECT_FALSE(spec.obstacles);
}

}  // namespace
}  // namespace vamrmp
