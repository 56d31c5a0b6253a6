#include "problems/problem_file.h"

#include <cmath>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "robots/panda.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace {

using ::testing::HasSubstr;

void ExpectNear(const Vector3& a, const Vector3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
  EXPECT_NEAR(a.z, b.z, 1e-6);
}

void ExpectNear(const Pose& a, const Pose& b) {
  ExpectNear(a.translation(), b.translation());
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.rotation().r[i][j], b.rotation().r[i][j], 1e-6);
  }
}

// Every kind of robot, mount and obstacle, with rotations that exercise
// each branch of the quaternion conversion.
PlanningProblem Mixed() {
  Environment env;
  EXPECT_TRUE(env.AddCuboid({Pose::FromRpy(0.3f, -1.2f, 2.9f, {0.5f, 0.1f, 0.2f}),
                             {0.4f, 0.3f, 0.02f}})
                  .ok());
  EXPECT_TRUE(env.AddCuboid({Pose::FromRpy(kPi, 0, 0, {0, 0, 1}), {0.1f, 0.2f, 0.3f}}).ok());
  EXPECT_TRUE(env.AddCylinder({{0.475f, 0.475f, 0}, {0.475f, 0.475f, 1.8f}, 0.025f}).ok());
  EXPECT_TRUE(env.AddCylinder({{-0.45f, 0.45f, 1.6f}, {0.45f, 0.45f, 1.6f}, 0.02f}).ok());
  EXPECT_TRUE(env.AddCylinder({{0, 0, 1}, {0, 0, 0.5f}, 0.1f}).ok());  // axis -z
  EXPECT_TRUE(env.AddCapsule({{1, 1, 1}, {1.2f, 0.9f, 1.3f}, 0.05f}).ok());
  EXPECT_TRUE(env.AddSphere({{0.3f, -0.2f, 1.1f}, 0.07f}).ok());
  std::vector<TeamMember> robots = {
      {PandaModel(), Mount::Floor({0.6f, 0, 0}, kPi)},
      {PandaModel(), Mount::Ceiling({0, 0.6f, 1.8f}, -kPi / 2)},
      {*MobileSphereModel(0.25f, {-4, -3}, {4, 3}), Mount()},
      {*FlyingSphereModel(0.06f), Mount()},
  };
  PlanningProblem p;
  p.start = {{0, -0.785f, 0, -2.356f, 0, 1.571f, 0.785f},
             {0.1f, 0.2f, 0.3f, -1.4f, 0.5f, 1.6f, 0.7f},
             {-3, -2.5f},
             {1.5f, 0.1f, 0.5f}};
  p.goal = {{0.01f, -0.7f, 0.02f, -2.3f, 0.03f, 1.5f, 0.7f},
            {0.2f, 0.3f, 0.4f, -1.5f, 0.6f, 1.7f, 0.8f},
            {3, 2.5f},
            {-1.5f, -0.1f, 0.6f}};
  p.team = *Team::Create(std::move(robots), std::move(env));
  return p;
}

TEST(ProblemFileTest, ARoundTripGivesTheSameProblem) {
  const PlanningProblem p = Mixed();
  absl::StatusOr<std::string> text = ProblemYaml(p);
  ASSERT_TRUE(text.ok()) << text.status();
  absl::StatusOr<PlanningProblem> q = ParseProblemFile(*text, "mixed.yaml");
  ASSERT_TRUE(q.ok()) << q.status() << "\n" << *text;
  EXPECT_EQ(q->start, p.start);
  EXPECT_EQ(q->goal, p.goal);
  ASSERT_EQ(q->team->size(), p.team->size());
  for (std::size_t i = 0; i < p.team->size(); ++i) {
    const RobotDescription& a = p.team->model(i).description();
    const RobotDescription& b = q->team->model(i).description();
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.lower, b.lower);
    EXPECT_EQ(a.upper, b.upper);
    ASSERT_EQ(a.spheres.size(), b.spheres.size());
    EXPECT_EQ(a.spheres[0].radius, b.spheres[0].radius);
    ExpectNear(p.team->mount(i).X_WB(), q->team->mount(i).X_WB());
  }
  const Environment& e = p.team->world();
  const Environment& f = q->team->world();
  ASSERT_EQ(f.num_cuboids(), e.num_cuboids());
  ASSERT_EQ(f.num_cylinders(), e.num_cylinders());
  ASSERT_EQ(f.num_capsules(), e.num_capsules());
  ASSERT_EQ(f.num_spheres(), e.num_spheres());
  for (std::size_t k = 0; k < e.num_cuboids(); ++k) {
    ExpectNear(e.cuboids()[k].X_WC, f.cuboids()[k].X_WC);
    ExpectNear(e.cuboids()[k].half_extents, f.cuboids()[k].half_extents);
  }
  for (std::size_t k = 0; k < e.num_cylinders(); ++k) {
    ExpectNear(e.cylinders()[k].p0, f.cylinders()[k].p0);
    ExpectNear(e.cylinders()[k].p1, f.cylinders()[k].p1);
    EXPECT_EQ(e.cylinders()[k].radius, f.cylinders()[k].radius);
  }
  ExpectNear(e.capsules()[0].p0, f.capsules()[0].p0);
  ExpectNear(e.capsules()[0].p1, f.capsules()[0].p1);
  ExpectNear(e.spheres()[0].center, f.spheres()[0].center);
  // Writing is deterministic. (Writing the read problem again may differ in
  // the last digit of a quaternion: rotations pass through float matrices.)
  EXPECT_EQ(*ProblemYaml(p), *text);
}

TEST(ProblemFileTest, SavesAndLoadsAFile) {
  const std::string path = std::string(std::getenv("TEST_TMPDIR")) + "/p.yaml";
  ASSERT_TRUE(SaveProblemFile(Mixed(), path).ok());
  absl::StatusOr<PlanningProblem> q = LoadProblemFile(path);
  ASSERT_TRUE(q.ok()) << q.status();
  EXPECT_EQ(q->team->size(), 4u);
  EXPECT_EQ(SaveProblemFile(Mixed(), "/no/such/dir/p.yaml").code(),
            absl::StatusCode::kPermissionDenied);
}

struct Bad {
  const char* yaml;
  const char* message;
};

TEST(ProblemFileTest, RejectsMalformedProblemsNamingFileAndField) {
  const Bad cases[] = {
      {"world: {}", "missing 'robots'"},
      {"robots: []", "robots: no robots"},
      {"robots: [{model: ur10, start: [0], goal: [0]}]", "robots[0].model: unknown model 'ur10'"},
      {"robots: [{model: mobile_sphere, radius: 0.25, start: [0], goal: [0, 0]}]",
       "robots[0].start: expected 2 numbers, got 1"},
      {"robots: [{model: mobile_sphere, radius: 0.25, start: [0, 0]}]", "missing 'goal'"},
      {"robots: [{model: mobile_sphere, radius: -1, start: [0, 0], goal: [0, 0]}]", "radius"},
      {"robots: [{model: mobile_sphere, radius: 0.2, start: [0, 0], goal: [0, 0], base: "
       "{position: [0, 0, 0], orientation: [0, 0, 0, 3]}}]",
       "robots[0].base.orientation: quaternion"},
      {"robots: [{model: mobile_sphere, radius: 0.2, start: [0, 0], goal: [0, 0]}]\nworld: "
       "{collision_objects: [{id: m, meshes: [{}]}]}",
       "object 'm' has meshes"},
  };
  for (const Bad& c : cases) {
    absl::StatusOr<PlanningProblem> p = ParseProblemFile(c.yaml, "bad.yaml");
    ASSERT_FALSE(p.ok()) << c.yaml;
    EXPECT_THAT(p.status().message(), HasSubstr("bad.yaml")) << p.status();
    EXPECT_THAT(p.status().message(), HasSubstr(c.message)) << p.status();
  }
}

}  // namespace
}  // namespace vamrmp
