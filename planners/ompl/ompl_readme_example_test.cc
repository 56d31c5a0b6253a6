// The README's OMPL example, compiled and run so it stays true: one Panda
// planned by OMPL's RRTConnect, PRM and KPIECE1 on our SIMD checker.
#include "gtest/gtest.h"
#include "ompl/base/ProblemDefinition.h"
#include "ompl/base/ScopedState.h"
#include "ompl/geometric/planners/kpiece/KPIECE1.h"
#include "ompl/geometric/planners/prm/PRM.h"
#include "ompl/geometric/planners/rrt/RRTConnect.h"
#include "planners/ompl/ompl_adapter.h"
#include "primitives/motion_validation.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

TEST(OmplReadmeExampleTest, PlansOnePandaWithThreeOmplPlanners) {
  Environment world;
  ASSERT_TRUE(world.AddSphere({{0.3f, 0.3f, 0.5f}, 0.08f}).ok());
  // --- README example begins ---
  std::shared_ptr<const Team> team = *Team::Create({{PandaModel(), Mount()}}, world);
  std::unique_ptr<ValidationBackend> backend = MakeVamrmpBackend(team);  // or "ss", "fcl"
  PrimitiveStats stats;
  MeteredBackend checker(*backend, &stats);
  ob::SpaceInformationPtr si = MakeOmplSetup(&checker, /*seed=*/1)->si;
  ob::ScopedState<> start(si), goal(si);
  ToOmplState(*team, {{0, -0.785f, 0, -2.356f, 0, 1.571f, 0.785f}}, start.get());
  ToOmplState(*team, {{1.2f, 0.3f, 0, -1.8f, 0, 2.0f, 0.785f}}, goal.get());
  for (ob::PlannerPtr planner : {ob::PlannerPtr(std::make_shared<og::RRTConnect>(si)),
                                 ob::PlannerPtr(std::make_shared<og::PRM>(si)),
                                 ob::PlannerPtr(std::make_shared<og::KPIECE1>(si))}) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    planner->setProblemDefinition(pdef);
    ob::PlannerStatus solved = planner->solve(5.0);  // seconds
    // --- README example ends ---
    EXPECT_EQ(solved, ob::PlannerStatus::EXACT_SOLUTION) << planner->getName();
  }
  EXPECT_GT(stats.total_calls(), 0u);
  EXPECT_TRUE(checker.ok());
}

}  // namespace
}  // namespace vamrmp
