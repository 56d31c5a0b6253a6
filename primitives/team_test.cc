// Team: the environment in each robot's base frame holds exactly the
// obstacles within the robot's reach (RobotModel::reach), as the reference
// InFrame + distance check finds them.
#include "primitives/team.h"

#include "gtest/gtest.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

TEST(TeamTest, BaseFramesDropTheObstaclesOutOfReach) {
  // Spheres of 5 cm on a line through the first Panda's shoulder, every
  // 10 cm from 0.5 m to 3 m away; the second Panda stands 2 m away.
  const RobotModel panda = PandaModel();
  const Mount a = Mount::Floor({0, 0, 0}), b = Mount::Floor({2, 0, 0}, kPi);
  Environment world;
  for (int k = 5; k <= 30; ++k) {
    ASSERT_TRUE(world.AddSphere({{0.1f * k, 0.3f, 0.333f}, 0.05f}).ok());
  }
  const auto team = Team::Create({{panda, a}, {panda, b}}, world);
  ASSERT_TRUE(team.ok()) << team.status();
  EXPECT_EQ((*team)->world().size(), world.size());
  for (std::size_t i = 0; i < 2; ++i) {
    const Mount& m = (*team)->mount(i);
    const Sphere& reach = panda.reach();
    const Environment& env_B = (*team)->environment_in_base(i);
    const Environment all_B = world.InFrame(m.X_WB().Inverse());
    std::size_t next = 0;
    for (const Sphere& s : all_B.spheres()) {
      const float gap = (s.center - reach.center).Norm() - s.radius - reach.radius;
      const bool kept = next < env_B.num_spheres() && env_B.spheres()[next].center == s.center;
      if (kept) ++next;
      // (1 mm either side of the reach is Near's margin)
      if (gap > 2e-3f) {
        EXPECT_FALSE(kept) << "robot " << i << ": obstacle " << gap << " m out";
      }
      if (gap <= 0) {
        EXPECT_TRUE(kept) << "robot " << i << ": obstacle " << -gap << " m in";
      }
    }
    EXPECT_EQ(next, env_B.num_spheres());
    // Both near and far obstacles exist for each robot.
    EXPECT_GT(env_B.num_spheres(), 3u) << "robot " << i;
    EXPECT_LT(env_B.num_spheres(), world.size() - 3) << "robot " << i;
  }
}

}  // namespace
}  // namespace vamrmp
