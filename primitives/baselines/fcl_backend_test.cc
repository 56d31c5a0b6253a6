#include "primitives/baselines/fcl_backend.h"

#include <cstdio>
#include <random>
#include <string>

#include "gtest/gtest.h"
#include "primitives/baselines/sequential_sphere.h"
#include "robots/panda.h"
#include "robots/point_robots.h"
#include "robots/robot_loader.h"

namespace vamrmp {
namespace {

std::shared_ptr<const Team> TwoPandas(float distance, Environment env = Environment()) {
  return *Team::Create({{PandaModel(), Mount::Floor({0, 0, 0})},
                        {PandaModel(), Mount::Floor({distance, 0, 0}, kPi)}},
                       std::move(env));
}

PathSet States(const std::vector<std::vector<float>>& q) {
  PathSet p;
  for (const auto& qi : q) p.push_back(*RobotPath::FromStates(static_cast<int>(qi.size()), qi));
  return p;
}

std::vector<float> Ready() {
  const auto r = PandaReadyConfiguration();
  return {r.begin(), r.end()};
}

TEST(FclBackendTest, ClearCasesAgreeWithTheSphereModel) {
  // Far apart: free. Bases 5 cm apart: the columns overlap.
  EXPECT_TRUE(*MakeFclBackend(TwoPandas(2.0f)).value()->MotionValidation(States({Ready(), Ready()})));
  EXPECT_FALSE(*MakeFclBackend(TwoPandas(0.05f)).value()->MotionValidation(States({Ready(), Ready()})));
  // A ball in the hand (3 cm past the hand frame) collides; moved 0.5 m up
  // it does not.
  const LinkPose X_BH = *PandaModel().LinkPoseChecked(Ready(), "panda_hand");
  const Vector3 tcp{static_cast<float>(X_BH.p[0] + 0.03 * X_BH.R[0][2]),
                    static_cast<float>(X_BH.p[1] + 0.03 * X_BH.R[1][2]),
                    static_cast<float>(X_BH.p[2] + 0.03 * X_BH.R[2][2])};
  for (const float lift : {0.0f, 0.5f}) {
    Environment env;
    ASSERT_TRUE(env.AddSphere({{tcp.x, tcp.y, tcp.z + lift}, 0.03f}).ok());
    auto fcl = MakeFclBackend(TwoPandas(2.0f, env)).value();
    EXPECT_EQ(*fcl->StateValid(0, Ready()), lift > 0) << "lift " << lift;
  }
}

// The meshes sit in the right frames: on random Panda states in clutter,
// FCL's label on Franka's meshes seldom differs from the sphere model's (on
// about half of them if a link were misplaced). fcl_robot_test checks the
// clear-cut states one relation at a time; this is the whole backend.
TEST(FclBackendTest, LabelsMostlyAgreeOnRandomStates) {
  Environment env;
  for (const float x : {-0.4f, 0.4f}) {
    ASSERT_TRUE(env.AddCylinder({{x, 0.3f, 0}, {x, 0.3f, 1.5f}, 0.03f}).ok());
  }
  ASSERT_TRUE(env.AddSphere({{0.4f, -0.2f, 0.6f}, 0.1f}).ok());
  auto team = TwoPandas(0.9f, env);
  auto fcl = MakeFclBackend(team).value();
  auto ss = MakeSequentialSphereBackend(team);
  std::mt19937 rng(4);
  int differ = 0, valid = 0;
  const int kStates = 1000;
  for (int k = 0; k < kStates; ++k) {
    std::vector<std::vector<float>> q(2, std::vector<float>(7));
    for (auto& qi : q) {
      for (int j = 0; j < 7; ++j) {
        const RobotDescription& d = team->model(0).description();
        qi[j] = std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
      }
    }
    const bool a = *ss->MotionValidation(States(q)), b = *fcl->MotionValidation(States(q));
    differ += a != b;
    valid += a;
  }
  EXPECT_GT(valid, kStates / 10);
  EXPECT_LT(valid, kStates * 9 / 10);
  EXPECT_LT(differ, kStates * 15 / 100) << differ << " of " << kStates << " labels differ";
  std::printf("%d of %d labels differ\n", differ, kStates);
}

TEST(FclBackendTest, DiscsMeetWhereTheSpheresDo) {
  // Two discs of radius 0.25 head-on along x: spheres are exact in FCL, so
  // the first conflict is the sphere model's.
  const RobotModel disc = *MobileSphereModel(0.25f);
  auto team = *Team::Create({{disc, Mount()}, {disc, Mount()}}, Environment());
  auto paths = *DiscretiseCompositeMotion({{-2, 0}, {2, 0}}, {{2, 0}, {-2, 0}});
  const auto fcl = *MakeFclBackend(team).value()->FindFirstConflict(paths);
  const auto ss = *MakeSequentialSphereBackend(team)->FindFirstConflict(paths);
  ASSERT_TRUE(fcl.has_value() && ss.has_value());
  EXPECT_EQ(*fcl, *ss);
}

// A mesh file that fails to load makes the backend an error that names the
// link and the file, not a crash.
TEST(FclBackendTest, MeshThatFailsToLoadIsAnError) {
  RobotFiles files;
  files.urdf = "primitives/baselines/testdata/missing_mesh.urdf";
  files.base_link = "base";
  files.tip_link = "arm";
  const RobotModel broken = LoadRobotModel(files).value();
  auto team = *Team::Create({{PandaModel(), Mount()}, {broken, Mount::Floor({1, 0, 0})}},
                            Environment());
  const absl::Status s = MakeFclBackend(team).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kNotFound) << s;
  EXPECT_NE(s.message().find("missing.stl"), std::string::npos) << s;
  EXPECT_NE(s.message().find("'arm'"), std::string::npos) << s;
  EXPECT_EQ(MakeFclBackend(nullptr).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace vamrmp
