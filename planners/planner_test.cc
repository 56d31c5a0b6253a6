#include "planners/planner.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/solution_checker.h"

namespace vamrmp {
namespace {

using planners_testing::DiscSwap;

TEST(ValidateProblemTest, AcceptsAValidProblem) {
  const PlanningProblem p = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(p.team);
  EXPECT_TRUE(ValidateProblem(p, *mv).ok());
}

TEST(ValidateProblemTest, RejectsWrongDimensionNanAndBounds) {
  PlanningProblem p = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(p.team);
  PlanningProblem bad = p;
  bad.start[2] = {1.0f, 2.0f, 3.0f};
  absl::Status s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("start"), absl::string_view::npos) << s;
  bad = p;
  bad.goal[1][0] = std::numeric_limits<float>::quiet_NaN();
  s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("goal"), absl::string_view::npos) << s;
  bad = p;
  bad.goal[3][1] = 7.5f;  // bounds are [-5, 5]
  s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("7.5"), absl::string_view::npos) << s;
  bad = p;
  bad.start.pop_back();
  EXPECT_EQ(ValidateProblem(bad, *mv).code(), absl::StatusCode::kInvalidArgument);
}

TEST(ValidateProblemTest, RejectsCollisions) {
  PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(p.team);
  PlanningProblem bad = p;
  bad.start[1] = {0.1f, 0.0f};  // inside the obstacle at the origin
  absl::Status s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("start: robot 1"), absl::string_view::npos) << s;
  bad = p;
  bad.goal[3] = bad.goal[2];  // two discs on the same spot
  s = ValidateProblem(bad, *mv);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("goal: robots 2 and 3 collide"), absl::string_view::npos) << s;
}

TEST(ValidateProblemTest, RejectsABackendOfAnotherTeam) {
  const PlanningProblem p = DiscSwap(4);
  const PlanningProblem q = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(q.team);
  EXPECT_EQ(ValidateProblem(p, *mv).code(), absl::StatusCode::kInvalidArgument);
  PlanningProblem none = p;
  none.team = nullptr;
  EXPECT_EQ(ValidateProblem(none, *mv).code(), absl::StatusCode::kInvalidArgument);
}

TEST(ValidateOptionsTest, RejectsNonPositiveLimits) {
  PlannerOptions o;
  EXPECT_TRUE(ValidateOptions(o).ok());
  o.time_limit_seconds = 0;
  EXPECT_FALSE(ValidateOptions(o).ok());
  o.time_limit_seconds = std::nan("");
  EXPECT_FALSE(ValidateOptions(o).ok());
  o.time_limit_seconds = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(ValidateOptions(o).ok());
  EXPECT_FALSE(Deadline(o.time_limit_seconds).Expired());
}

TEST(PadToCommonLengthTest, PadsWithTheLastState) {
  PathSet paths;
  paths.push_back(*RobotPath::FromStates(2, {0, 0, 1, 1}));
  paths.push_back(*RobotPath::FromStates(1, {5, 6, 7, 8}));
  PadToCommonLength(&paths);
  ASSERT_EQ(paths[0].size(), 4u);
  EXPECT_EQ(paths[0].StateAt(3)[0], 1.0f);
  EXPECT_EQ(paths[1].size(), 4u);
}

// The checker itself: it must reject each broken rule.
TEST(SolutionCheckerTest, RejectsEachBrokenRule) {
  const PlanningProblem p = DiscSwap(2);  // discs at (0, -3) and (0, 3) swap
  // A valid solution by hand: robot 0 detours via x = -2, robot 1 via x = +2.
  auto straight = [](std::vector<std::vector<float>> waypoints) {
    RobotPath path(2);
    path.Append(waypoints[0].data());
    for (std::size_t k = 1; k < waypoints.size(); ++k) {
      path.AppendMotion(waypoints[k].data(), MotionTimesteps(waypoints[k - 1], waypoints[k]));
    }
    return path;
  };
  PathSet good = {straight({{0, -3}, {-2, -3}, {-2, 3}, {0, 3}}),
                  straight({{0, 3}, {2, 3}, {2, -3}, {0, -3}})};
  PadToCommonLength(&good);
  EXPECT_TRUE(CheckSolution(p, good).ok()) << CheckSolution(p, good);

  PathSet collide = {straight({{0, -3}, {0, 3}}), straight({{0, 3}, {0, -3}})};
  const absl::Status c = CheckSolution(p, collide);
  EXPECT_EQ(c.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(c.message().find("robots 0 and 1"), absl::string_view::npos) << c;

  PathSet unsynced = good;
  unsynced[0].Append(p.goal[0].data());
  EXPECT_FALSE(CheckSolution(p, unsynced).ok());

  PathSet too_fast = {*RobotPath::FromStates(2, {0, -3, -2, -3, -2, 3, 0, 3}),
                      *RobotPath::FromStates(2, {0, 3, 2, 3, 2, -3, 0, -3})};
  const absl::Status f = CheckSolution(p, too_fast);
  EXPECT_NE(f.message().find("more than 1/128"), absl::string_view::npos) << f;

  PathSet wrong_goal = {straight({{0, -3}, {-2, -3}, {-2, 3}, {0.5f, 3}}), good[1]};
  PadToCommonLength(&wrong_goal);
  EXPECT_FALSE(CheckSolution(p, wrong_goal).ok());

  const PlanningProblem o = DiscSwap(2, /*obstacle=*/true);
  PathSet through_obstacle = {straight({{0, -3}, {-0.3f, 0}, {0, 3}}),
                              straight({{0, 3}, {2, 3}, {2, -3}, {0, -3}})};
  PadToCommonLength(&through_obstacle);
  const absl::Status e = CheckSolution(o, through_obstacle);
  EXPECT_NE(e.message().find("robot 0 collides with the environment"), absl::string_view::npos)
      << e;
}

}  // namespace
}  // namespace vamrmp
