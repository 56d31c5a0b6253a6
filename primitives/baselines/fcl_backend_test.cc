#include "primitives/baselines/fcl_backend.h"

#include <random>

#include "gtest/gtest.h"
#include "primitives/baselines/sequential_sphere.h"
#include "robots/panda.h"
#include "robots/point_robots.h"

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
  EXPECT_TRUE(*MakeFclBackend(TwoPandas(2.0f))->MotionValidation(States({Ready(), Ready()})));
  EXPECT_FALSE(*MakeFclBackend(TwoPandas(0.05f))->MotionValidation(States({Ready(), Ready()})));
  // A ball in the hand (3 cm past the hand frame) collides; moved 0.5 m up
  // it does not.
  const LinkPose X_BH = *PandaModel().LinkPoseChecked(Ready(), "panda_hand");
  const Vector3 tcp{static_cast<float>(X_BH.p[0] + 0.03 * X_BH.R[0][2]),
                    static_cast<float>(X_BH.p[1] + 0.03 * X_BH.R[1][2]),
                    static_cast<float>(X_BH.p[2] + 0.03 * X_BH.R[2][2])};
  for (const float lift : {0.0f, 0.5f}) {
    Environment env;
    ASSERT_TRUE(env.AddSphere({{tcp.x, tcp.y, tcp.z + lift}, 0.03f}).ok());
    auto fcl = MakeFclBackend(TwoPandas(2.0f, env));
    EXPECT_EQ(*fcl->StateValid(0, Ready()), lift > 0) << "lift " << lift;
  }
}

// The meshes sit in the right frames: on random Panda states in clutter,
// FCL's label rarely differs from the sphere model's (it would differ on
// about half of them if a link were misplaced).
TEST(FclBackendTest, LabelsMostlyAgreeOnRandomStates) {
  Environment env;
  for (const float x : {-0.4f, 0.4f}) {
    ASSERT_TRUE(env.AddCylinder({{x, 0.3f, 0}, {x, 0.3f, 1.5f}, 0.03f}).ok());
  }
  ASSERT_TRUE(env.AddSphere({{0.4f, -0.2f, 0.6f}, 0.1f}).ok());
  auto team = TwoPandas(0.9f, env);
  auto fcl = MakeFclBackend(team);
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
  EXPECT_LT(differ, kStates * 5 / 100) << differ << " of " << kStates << " labels differ";
}

TEST(FclBackendTest, DiscsMeetWhereTheSpheresDo) {
  // Two discs of radius 0.25 head-on along x: spheres are exact in FCL, so
  // the first conflict is the sphere model's.
  const RobotModel disc = *MobileSphereModel(0.25f);
  auto team = *Team::Create({{disc, Mount()}, {disc, Mount()}}, Environment());
  auto paths = *DiscretiseCompositeMotion({{-2, 0}, {2, 0}}, {{2, 0}, {-2, 0}});
  const auto fcl = *MakeFclBackend(team)->FindFirstConflict(paths);
  const auto ss = *MakeSequentialSphereBackend(team)->FindFirstConflict(paths);
  ASSERT_TRUE(fcl.has_value() && ss.has_value());
  EXPECT_EQ(*fcl, *ss);
}

}  // namespace
}  // namespace vamrmp
