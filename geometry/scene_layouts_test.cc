#include "geometry/scene_layouts.h"

#include <cmath>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

float HorizontalDistance(const Vector3& p) { return std::hypot(p.x, p.y); }

TEST(CageTest, ObstaclesAreFourPostsAndEightRailsOutsideTheInterior) {
  const Environment env = CageObstacles();
  EXPECT_EQ(env.num_cylinders(), 12u);
  int posts = 0, rails = 0;
  for (const Cylinder& c : env.cylinders()) {
    const bool vertical = c.p0.x == c.p1.x && c.p0.y == c.p1.y;
    if (vertical) {
      ++posts;
      EXPECT_EQ(c.radius, kCagePostRadius);
      EXPECT_EQ(c.p0.z, 0.0f);
      EXPECT_EQ(c.p1.z, kCagePostHeight);
      // The post's surface touches the interior's corner edge, no more.
      EXPECT_NEAR(std::fabs(c.p0.x) - c.radius, kCageHalfWidth, 1e-6);
    } else {
      ++rails;
      EXPECT_EQ(c.radius, kCageRailRadius);
      EXPECT_TRUE(c.p0.z == kCageBottom || c.p0.z == kCageTop);
      EXPECT_EQ(c.p0.z, c.p1.z);
    }
  }
  EXPECT_EQ(posts, 4);
  EXPECT_EQ(rails, 8);
}

TEST(CageTest, CylindersAndObstaclesAreTheSameShapes) {
  const std::vector<Cylinder> cylinders = CageCylinders();
  const Environment env = CageObstacles();
  ASSERT_EQ(cylinders.size(), env.num_cylinders());
  for (std::size_t k = 0; k < cylinders.size(); ++k) {
    EXPECT_EQ(cylinders[k].p0.x, env.cylinders()[k].p0.x);
    EXPECT_EQ(cylinders[k].p1.z, env.cylinders()[k].p1.z);
    EXPECT_EQ(cylinders[k].radius, env.cylinders()[k].radius);
  }
}

TEST(CageTest, SideMountsAreTheTeamMounts) {
  // The 8-robot team is every side on the floor, then on the ceiling.
  const std::vector<Pose> eight = *CageMounts(8);
  for (int k = 0; k < 8; ++k) {
    const Pose X = CageSideMount(k % 4, 0.0f, k >= 4);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_EQ(X.rotation().r[i][j], eight[k].rotation().r[i][j]);
    }
    EXPECT_EQ(X.translation().x, eight[k].translation().x);
    EXPECT_EQ(X.translation().z, eight[k].translation().z);
  }
  EXPECT_EQ(CageSideMount(5, 0.0f, false).translation().y,
            CageSideMount(1, 0.0f, false).translation().y);
  EXPECT_EQ(CageSideMount(-1, 0.0f, false).translation().y,
            CageSideMount(3, 0.0f, false).translation().y);
}

TEST(CageTest, MountsFaceTheCentreFromTheSideMidlines) {
  for (const int n : {4, 8, 16}) {
    auto mounts = CageMounts(n);
    ASSERT_TRUE(mounts.ok());
    ASSERT_EQ(mounts->size(), static_cast<std::size_t>(n));
    int floor = 0, ceiling = 0;
    for (const Pose& X_WB : *mounts) {
      const Vector3 p = X_WB.translation();
      const Vector3 x_axis = X_WB.rotation().Column(0), z_axis = X_WB.rotation().Column(2);
      // 0.6 m from the centre along the inward normal (the base's x axis).
      const Vector3 normal{-x_axis.x, -x_axis.y, 0};
      EXPECT_NEAR(p.x * normal.x + p.y * normal.y, kCageMountDistance, 1e-5);
      EXPECT_NEAR(std::fabs(x_axis.z), 0.0f, 1e-6) << "bases are level";
      if (p.z == 0.0f) {
        ++floor;
        EXPECT_NEAR(z_axis.z, 1.0f, 1e-6);
      } else {
        ++ceiling;
        EXPECT_EQ(p.z, kCageCeilingHeight);
        EXPECT_NEAR(z_axis.z, -1.0f, 1e-6) << "ceiling mounts hang down";
      }
      if (n < 16) {
        EXPECT_NEAR(HorizontalDistance(p), kCageMountDistance, 1e-5);
      }
    }
    EXPECT_EQ(floor, n / 2);
    EXPECT_EQ(ceiling, n / 2);
  }
  // 4 robots: floor at +x and -x, ceiling at +y and -y.
  auto four = *CageMounts(4);
  EXPECT_NEAR(four[0].translation().x, 0.6f, 1e-6);
  EXPECT_NEAR(four[1].translation().x, -0.6f, 1e-6);
  EXPECT_NEAR(four[2].translation().y, 0.6f, 1e-6);
  EXPECT_NEAR(four[3].translation().y, -0.6f, 1e-6);
  EXPECT_FALSE(CageMounts(5).ok());
}

// The bases' rotations have exact entries 0 and +-1, so in every base frame
// each post and rail lies exactly along a coordinate axis (the kernels'
// aligned arithmetic, geometry/environment_view.h). With RotZ(k * pi / 2)
// they would be ~4e-8 off and every rail a general cylinder.
TEST(CageTest, EveryCylinderIsAxisAlignedInEveryBaseFrame) {
  for (const int n : {4, 8, 16}) {
    const std::vector<Pose> mounts = *CageMounts(n);
    for (const Pose& X_WB : mounts) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          const float e = std::fabs(X_WB.rotation().r[i][j]);
          EXPECT_TRUE(e == 0.0f || e == 1.0f) << "entry " << i << ", " << j << " is " << e;
        }
      }
      const Environment env_B = CageObstacles().InFrame(X_WB.Inverse());
      const EnvironmentView view = env_B.view();
      int along[3] = {0, 0, 0};
      for (std::size_t k = 0; k < view.cylinders.count; ++k) {
        ASSERT_LT(view.cylinders.axis[k], 3) << "cylinder " << k << " of a team of " << n;
        ++along[view.cylinders.axis[k]];
      }
      // 4 posts along the base's z (up or, hanging, down), 4 rails along each
      // horizontal axis.
      EXPECT_EQ(along[0], 4);
      EXPECT_EQ(along[1], 4);
      EXPECT_EQ(along[2], 4);
    }
  }
}

TEST(CrossTest, RowsSwapHeadOnWithoutTouchingAtTheStart) {
  for (const int n : {4, 8, 16, 32}) {
    auto robots = CrossStartsAndGoals(n);
    ASSERT_TRUE(robots.ok()) << n;
    ASSERT_EQ(robots->size(), static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < robots->size(); ++i) {
      const auto& r = (*robots)[i];
      EXPECT_EQ(r.goal_x, r.start_x) << "head-on";
      EXPECT_EQ(r.goal_y, -r.start_y);
      EXPECT_EQ(std::fabs(r.start_y), kCrossRowY);
      EXPECT_LE(std::fabs(r.start_x) + kCrossRobotRadius, kCrossBound);
      for (std::size_t j = 0; j < i; ++j) {
        const auto& o = (*robots)[j];
        EXPECT_GT(std::hypot(r.start_x - o.start_x, r.start_y - o.start_y), 2 * kCrossRobotRadius);
      }
    }
  }
  EXPECT_FALSE(CrossStartsAndGoals(3).ok());
  EXPECT_FALSE(CrossStartsAndGoals(34).ok());
}

TEST(HeteroTest, PandaRowsFaceTheCorridor) {
  auto mounts = HeteroPandaMounts(8);
  ASSERT_TRUE(mounts.ok());
  for (const Pose& X_WB : *mounts) {
    const Vector3 p = X_WB.translation(), x_axis = X_WB.rotation().Column(0);
    EXPECT_EQ(std::fabs(p.y), kHeteroRowY);
    EXPECT_LE(std::fabs(p.x), kHeteroRowHalfSpan + 1e-6);
    EXPECT_NEAR(x_axis.y, p.y > 0 ? -1.0f : 1.0f, 1e-6) << "faces the corridor";
  }
  EXPECT_FALSE(HeteroPandaMounts(3).ok());
}

TEST(HeteroTest, SpheresSwapEndsInsideTheirBounds) {
  auto spheres = HeteroSphereStartsAndGoals(16);
  ASSERT_TRUE(spheres.ok());
  const AxisAlignedBox bounds = HeteroSphereBounds();
  for (std::size_t i = 0; i < spheres->size(); ++i) {
    const auto& s = (*spheres)[i];
    EXPECT_TRUE(bounds.Contains(s.start));
    EXPECT_TRUE(bounds.Contains(s.goal));
    EXPECT_EQ(s.goal.x, -s.start.x);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT(((*spheres)[j].start - s.start).Norm(), 2 * kHeteroSphereRadius);
    }
  }
  EXPECT_FALSE(HeteroSphereStartsAndGoals(6).ok());
}

}  // namespace
}  // namespace vamrmp
