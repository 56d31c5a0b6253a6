// Mounts: floor robots stand, ceiling robots hang (base z down), arbitrary
// poses are checked.
#include "robots/mount.h"

#include <cmath>

#include "gtest/gtest.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

TEST(MountTest, CeilingMountHangsDown) {
  const auto q = PandaReadyConfiguration();
  const Pose X_BT = PandaTcpPoseScalar(q.data());
  ASSERT_GT(X_BT.translation().z, 0.3f);  // above the base when standing
  for (const float yaw : {0.0f, kPi / 2, -kPi / 2, kPi}) {
    const Mount ceiling = Mount::Ceiling({0.0f, 0.6f, 1.8f}, yaw);
    const Vector3 p_WT = ceiling.ToWorld(X_BT.translation());
    EXPECT_LT(p_WT.z, 1.8f - 0.3f) << "yaw " << yaw;
    // Base z points down, base x keeps the yaw.
    EXPECT_EQ(ceiling.X_WB().rotation().r[2][2], -1.0f);
    EXPECT_NEAR(ceiling.X_WB().rotation().r[0][0], std::cos(yaw), 1e-6f);
    EXPECT_NEAR(ceiling.X_WB().rotation().r[1][0], std::sin(yaw), 1e-6f);
    const Mount floor = Mount::Floor({0.0f, 0.6f, 0.0f}, yaw);
    EXPECT_GT(floor.ToWorld(X_BT.translation()).z, 0.3f);
  }
}

TEST(MountTest, ToWorldMatchesPose) {
  const Pose X_WB = Pose::FromRpy(0.3f, -0.2f, 1.1f, {0.5f, -0.25f, 1.0f});
  const auto m = Mount::FromPose(X_WB);
  ASSERT_TRUE(m.ok()) << m.status();
  const Vector3 p{0.1f, 0.2f, -0.3f};
  const Vector3 a = m->ToWorld(p), b = X_WB * p;
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.y, b.y, 1e-6f);
  EXPECT_NEAR(a.z, b.z, 1e-6f);
  EXPECT_EQ(Mount().ToWorld(p), p);
}

TEST(MountTest, BadPosesAreRejectedWithReasons) {
  Rotation3 scaled;
  scaled.r[0][0] = 2.0f;
  auto m = Mount::FromPose(Pose(scaled, {0, 0, 0}));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("not orthonormal"), std::string::npos) << m.status();

  Rotation3 mirror;
  mirror.r[2][2] = -1.0f;
  m = Mount::FromPose(Pose(mirror, {0, 0, 0}));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("determinant"), std::string::npos) << m.status();

  m = Mount::FromPose(Pose(Rotation3(), {0, std::nanf(""), 0}));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("translation"), std::string::npos) << m.status();
}

}  // namespace
}  // namespace vamrmp
