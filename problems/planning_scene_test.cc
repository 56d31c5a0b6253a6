#include "problems/planning_scene.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "Eigen/Geometry"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

using ::testing::HasSubstr;

constexpr char kMbm[] = "third_party/mbm_panda/";

// Eigen's rotation of (x, y, z, w), the independent reference.
Eigen::Matrix3d EigenRotation(double x, double y, double z, double w) {
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

void ExpectRotation(const Rotation3& R, const Eigen::Matrix3d& expected) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(R.r[i][j], expected(i, j), 1e-6) << i << "," << j;
  }
}

TEST(RotationFromQuaternionTest, MatchesEigenOnRandomQuaternions) {
  std::srand(3);
  for (int k = 0; k < 1000; ++k) {
    double q[4];
    for (double& v : q) v = 2.0 * std::rand() / RAND_MAX - 1.0;
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& v : q) v /= n;
    absl::StatusOr<Rotation3> R = RotationFromQuaternion(q[0], q[1], q[2], q[3], "q");
    ASSERT_TRUE(R.ok()) << R.status();
    ExpectRotation(*R, EigenRotation(q[0], q[1], q[2], q[3]));
  }
}

TEST(RotationFromQuaternionTest, RejectsANonUnitQuaternionNamingIt) {
  absl::StatusOr<Rotation3> R = RotationFromQuaternion(0, 0, 0.5, 0.5, "scene.yaml: obj.orientation");
  ASSERT_FALSE(R.ok());
  EXPECT_THAT(R.status().message(), HasSubstr("scene.yaml: obj.orientation"));
  EXPECT_THAT(R.status().message(), HasSubstr("norm"));
}

constexpr char kScene[] = R"(
world:
  collision_objects:
    - id: table
      primitives:
        - type: box
          dimensions: [0.8, 0.6, 0.04]
      primitive_poses:
        - position: [0.5, 0.1, 0.2]
          orientation: [0, 0, 0.3826834323650898, 0.9238795325112867]
    - id: can
      header: {frame_id: world}
      pose:
        position: {x: 0, y: 0, z: 1}
        orientation: {x: 0, y: 0, z: 0, w: 1}
      primitives:
        - type: cylinder
          dimensions: [0.2, 0.03]
        - type: sphere
          dimensions: [0.05]
      primitive_poses:
        - position: [0.1, 0, 0]
          orientation: [0.7071067811865476, 0, 0, 0.7071067811865476]
        - position: [0, 0, 0.5]
          orientation: [0, 0, 0, 1]
)";

TEST(PlanningSceneTest, ReadsBoxesCylindersAndSpheresWithTheirPoses) {
  absl::StatusOr<Environment> env = ParsePlanningScene(kScene, "scene.yaml");
  ASSERT_TRUE(env.ok()) << env.status();
  ASSERT_EQ(env->num_cuboids(), 1u);
  ASSERT_EQ(env->num_cylinders(), 1u);
  ASSERT_EQ(env->num_spheres(), 1u);
  const Cuboid& box = env->cuboids()[0];
  EXPECT_FLOAT_EQ(box.half_extents.x, 0.4f);
  EXPECT_FLOAT_EQ(box.half_extents.y, 0.3f);
  EXPECT_FLOAT_EQ(box.half_extents.z, 0.02f);
  EXPECT_FLOAT_EQ(box.X_WC.translation().x, 0.5f);
  EXPECT_FLOAT_EQ(box.X_WC.translation().z, 0.2f);
  ExpectRotation(box.X_WC.rotation(), EigenRotation(0, 0, 0.3826834323650898, 0.9238795325112867));
  // The cylinder's axis is its primitive z, rotated 90 degrees about x
  // (z -> -y), at the object's pose (0, 0, 1) plus (0.1, 0, 0).
  const Cylinder& can = env->cylinders()[0];
  const Eigen::Vector3d axis = EigenRotation(0.7071067811865476, 0, 0, 0.7071067811865476) *
                               Eigen::Vector3d(0, 0, 0.1);
  EXPECT_NEAR(can.p0.x, 0.1 - axis.x(), 1e-6);
  EXPECT_NEAR(can.p0.y, -axis.y(), 1e-6);
  EXPECT_NEAR(can.p0.z, 1 - axis.z(), 1e-6);
  EXPECT_NEAR(can.p1.y, axis.y(), 1e-6);
  EXPECT_NEAR(can.p1.z, 1 + axis.z(), 1e-6);
  EXPECT_FLOAT_EQ(can.radius, 0.03f);
  EXPECT_FLOAT_EQ(env->spheres()[0].center.z, 1.5f);
  EXPECT_FLOAT_EQ(env->spheres()[0].radius, 0.05f);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int Count(const std::string& text, const std::string& word) {
  int n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(PlanningSceneTest, LoadsMotionBenchMakerScenesWithEveryPrimitive) {
  for (const char* file : {"box_panda/scene0001.yaml", "table_pick_panda/scene0042.yaml",
                           "bookshelf_small_panda/scene0100.yaml"}) {
    const std::string path = std::string(kMbm) + file;
    absl::StatusOr<Environment> env = LoadPlanningScene(path);
    ASSERT_TRUE(env.ok()) << env.status();
    // Counted in the text, independently of the parser.
    const std::string text = ReadFile(path);
    EXPECT_EQ(int(env->num_cuboids()), Count(text, "type: box")) << file;
    EXPECT_EQ(int(env->num_cylinders()), Count(text, "type: cylinder")) << file;
    EXPECT_GT(env->size(), 2u) << file;
  }
}

struct BadScene {
  const char* yaml;
  const char* message;
};

TEST(PlanningSceneTest, RejectsWhatItCannotRepresentNamingFileAndField) {
  const BadScene cases[] = {
      {"world: {collision_objects: [{id: part, meshes: [{vertices: []}], mesh_poses: []}]}",
       "object 'part' has meshes"},
      {"world: {collision_objects: [{id: c, primitives: [{type: cone, dimensions: [1, 1]}], "
       "primitive_poses: [{position: [0, 0, 0]}]}]}",
       "primitive type 'cone' is not supported"},
      {"world: {collision_objects: [{id: b, primitives: [{type: box, dimensions: [1, -1, 1]}], "
       "primitive_poses: [{position: [0, 0, 0]}]}]}",
       "object 'b': sizes must be positive"},
      {"world: {collision_objects: [{id: b, primitives: [{type: box, dimensions: [1, 1]}], "
       "primitive_poses: [{position: [0, 0, 0]}]}]}",
       "world.collision_objects[0].primitives[0].dimensions: expected 3 numbers, got 2"},
      {"world: {collision_objects: [{id: q, primitives: [{type: sphere, dimensions: [1]}], "
       "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 2, 0]}]}]}",
       "primitive_poses[0].orientation: quaternion"},
      {"world: {collision_objects: [{id: n, primitives: [{type: sphere, dimensions: [1]}], "
       "primitive_poses: []}]}",
       "object 'n' has 1 primitives but 0 poses"},
      {"world: {collision_objects: [{id: f, header: {frame_id: camera}, primitives: [{type: "
       "sphere, dimensions: [1]}], primitive_poses: [{position: [0, 0, 0]}]}]}",
       "object 'f' is in frame 'camera'"},
      {"world: {collision_objects: [{id: x, operation: 1, primitives: [{type: sphere, "
       "dimensions: [1]}], primitive_poses: [{position: [0, 0, 0]}]}]}",
       "operation '1' is not supported"},
      {"world: {collision_objects: [{id: p, primitives: [{type: sphere, dimensions: [.nan]}], "
       "primitive_poses: [{position: [0, 0, 0]}]}]}",
       "expected a finite number"},
      {"robot_state: {}", "missing 'world'"},
      {"world: {collision_objects: [{id: a\n  - ]", "malformed YAML at line"},
  };
  for (const BadScene& c : cases) {
    absl::StatusOr<Environment> env = ParsePlanningScene(c.yaml, "bad.yaml");
    ASSERT_FALSE(env.ok()) << c.yaml;
    EXPECT_EQ(env.status().code(), absl::StatusCode::kInvalidArgument) << env.status();
    EXPECT_THAT(env.status().message(), HasSubstr("bad.yaml")) << env.status();
    EXPECT_THAT(env.status().message(), HasSubstr(c.message)) << env.status();
  }
}

TEST(PlanningSceneTest, AMissingFileIsNotFoundNamingThePath) {
  absl::StatusOr<Environment> env = LoadPlanningScene("no/such/scene.yaml");
  EXPECT_EQ(env.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(env.status().message(), HasSubstr("no/such/scene.yaml"));
}

}  // namespace
}  // namespace vamrmp
