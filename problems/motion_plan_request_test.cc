#include "problems/motion_plan_request.h"

#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::vector<std::string> kPanda = {"panda_joint1", "panda_joint2", "panda_joint3",
                                         "panda_joint4", "panda_joint5", "panda_joint6",
                                         "panda_joint7"};

TEST(MotionPlanRequestTest, ReadsAMotionBenchMakerRequestByJointName) {
  absl::StatusOr<JointRequest> r =
      LoadMotionPlanRequest("third_party/mbm_panda/table_pick_panda/request0001.yaml", kPanda);
  ASSERT_TRUE(r.ok()) << r.status();
  // The values as written in the file (finger joints ignored).
  EXPECT_THAT(r->start, ElementsAre(0.0f, -0.785f, 0.0f, -2.356f, 0.0f, 1.571f, 0.785f));
  EXPECT_THAT(r->goal, ElementsAre(float(-1.451140183264752), float(-0.9510103288438848),
                                   float(2.419034489081648), float(-1.139058262758865),
                                   float(-2.647403722074262), float(2.824576369312635),
                                   float(0.8869533207576928)));
  EXPECT_EQ(r->group_name, "panda_arm");
}

TEST(MotionPlanRequestTest, GoalJointsMayComeInAnyOrder) {
  constexpr char kText[] = R"(
start_state: {joint_state: {name: [b, a], position: [2, 1]}}
goal_constraints:
  - joint_constraints: [{joint_name: b, position: 4}, {joint_name: a, position: 3}]
)";
  absl::StatusOr<JointRequest> r = ParseMotionPlanRequest(kText, "r.yaml", {"a", "b"});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_THAT(r->start, ElementsAre(1.0f, 2.0f));
  EXPECT_THAT(r->goal, ElementsAre(3.0f, 4.0f));
}

struct BadRequest {
  const char* yaml;
  const char* message;
};

TEST(MotionPlanRequestTest, RejectsInconsistentRequestsNamingFileAndField) {
  const BadRequest cases[] = {
      {"start_state: {joint_state: {name: [a, b], position: [1, 2]}}", "no goal"},
      {"start_state: {joint_state: {name: [a, b], position: [1, 2]}}\ngoal_constraints: []",
       "goal_constraints: no goal"},
      {"start_state: {joint_state: {name: [a, b], position: [1, 2]}}\ngoal_constraints: "
       "[{joint_constraints: [{joint_name: a, position: 0}, {joint_name: z, position: 0}]}]",
       "unknown joint 'z'"},
      {"start_state: {joint_state: {name: [a, b], position: [1, 2]}}\ngoal_constraints: "
       "[{joint_constraints: [{joint_name: a, position: 0}]}]",
       "no goal for planning joint 'b'"},
      {"start_state: {joint_state: {name: [a], position: [1]}}\ngoal_constraints: "
       "[{joint_constraints: [{joint_name: a, position: 0}, {joint_name: b, position: 0}]}]",
       "start_state.joint_state.name: no position for planning joint 'b'"},
      {"start_state: {joint_state: {name: [a, b], position: [1]}}", "1 positions for 2 joint names"},
      {"start_state: {joint_state: {name: [a, b], position: [1, 2]}}\ngoal_constraints: "
       "[{joint_constraints: [{joint_name: a, position: 0}, {joint_name: b, position: 0}]}, "
       "{joint_constraints: []}]",
       "2 alternative goals"},
      {"start_state: {joint_state: {name: [a, b], position: [1, 2]}}\ngoal_constraints: "
       "[{joint_constraints: [{joint_name: a, position: x}, {joint_name: b, position: 0}]}]",
       "goal_constraints[0].joint_constraints[0].position: expected a number, got 'x'"},
      {"goal_constraints: []", "missing 'start_state'"},
  };
  for (const BadRequest& c : cases) {
    absl::StatusOr<JointRequest> r = ParseMotionPlanRequest(c.yaml, "bad.yaml", {"a", "b"});
    ASSERT_FALSE(r.ok()) << c.yaml;
    EXPECT_THAT(r.status().message(), HasSubstr("bad.yaml")) << r.status();
    EXPECT_THAT(r.status().message(), HasSubstr(c.message)) << r.status();
  }
}

}  // namespace
}  // namespace vamrmp
