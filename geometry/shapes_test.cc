#include "geometry/shapes.h"

#include <limits>
#include <string>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The status is kInvalidArgument and its message contains every `part`.
void ExpectInvalid(const absl::Status& status, std::initializer_list<std::string> parts) {
  ASSERT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << status;
  for (const std::string& part : parts) {
    EXPECT_NE(status.message().find(part), std::string::npos)
        << "message '" << status.message() << "' lacks '" << part << "'";
  }
}

TEST(ShapesTest, ValidShapesPass) {
  EXPECT_TRUE(Validate(Sphere{{1, 2, 3}, 0.5f}).ok());
  EXPECT_TRUE(Validate(Sphere{{1, 2, 3}, 0.0f}).ok());  // a point
  EXPECT_TRUE(Validate(Capsule{{0, 0, 0}, {0, 0, 1}, 0.1f}).ok());
  EXPECT_TRUE(Validate(Capsule{{1, 1, 1}, {1, 1, 1}, 0.1f}).ok());  // degenerate: a sphere
  EXPECT_TRUE(Validate(Cylinder{{0, 0, 0}, {0, 0, 1.8f}, 0.025f}).ok());
  EXPECT_TRUE(Validate(Cuboid{Pose::FromRpy(0.1f, -0.7f, 2.0f, {1, 2, 3}), {0.1f, 0, 2}}).ok());
}

TEST(ShapesTest, BadRadiusNamesTheValue) {
  ExpectInvalid(Validate(Sphere{{0, 0, 0}, -0.25f}), {"Sphere", "radius", "-0.25"});
  ExpectInvalid(Validate(Sphere{{0, 0, 0}, kNaN}), {"Sphere", "radius", "nan"});
  ExpectInvalid(Validate(Capsule{{0, 0, 0}, {1, 0, 0}, kInf}), {"Capsule", "radius", "inf"});
  ExpectInvalid(Validate(Cylinder{{0, 0, 0}, {1, 0, 0}, -1.5f}), {"Cylinder", "radius", "-1.5"});
}

TEST(ShapesTest, NonFinitePointsNameTheField) {
  ExpectInvalid(Validate(Sphere{{0, kNaN, 0}, 1}), {"Sphere", "center", "nan"});
  ExpectInvalid(Validate(Capsule{{0, 0, 0}, {kInf, 0, 0}, 1}), {"Capsule", "p1", "inf"});
  ExpectInvalid(Validate(Cylinder{{0, 0, -kInf}, {0, 0, 1}, 1}), {"Cylinder", "p0", "-inf"});
}

TEST(ShapesTest, ZeroLengthCylinderIsRejected) {
  ExpectInvalid(Validate(Cylinder{{0.5f, 0.5f, 1}, {0.5f, 0.5f, 1}, 0.1f}),
                {"Cylinder", "axis", "0.5"});
  // A squared length that underflows to zero has no usable direction either.
  ExpectInvalid(Validate(Cylinder{{0, 0, 0}, {1e-30f, 0, 0}, 0.1f}), {"Cylinder", "axis"});
}

TEST(ShapesTest, BadCuboid) {
  ExpectInvalid(Validate(Cuboid{Pose(), {0.1f, -0.2f, 0.3f}}), {"half_extents", "-0.2"});
  ExpectInvalid(Validate(Cuboid{Pose(), {0.1f, kNaN, 0.3f}}), {"half_extents", "nan"});
  Rotation3 scaled;
  scaled.r[0][0] = 1.01f;
  ExpectInvalid(Validate(Cuboid{Pose(scaled, {}), {1, 1, 1}}), {"X_WC", "orthonormal"});
  Rotation3 mirror;
  mirror.r[2][2] = -1;  // orthonormal, but det = -1
  ExpectInvalid(Validate(Cuboid{Pose(mirror, {}), {1, 1, 1}}), {"X_WC", "det = -1"});
  ExpectInvalid(Validate(Cuboid{Pose::FromTranslation({0, kInf, 0}), {1, 1, 1}}),
                {"X_WC", "translation", "inf"});
}

TEST(ShapesTest, RigidPoseToleratesRounding) {
  // Composed float rotations drift by ~1e-7: still rigid.
  Pose X = Pose::Identity();
  for (int i = 0; i < 100; ++i) X = X * Pose::FromRpy(0.3f, -0.2f, 0.7f, {0.1f, 0, 0});
  EXPECT_TRUE(ValidateRigidPose(X).ok()) << ValidateRigidPose(X);
  Rotation3 R;
  R.r[0][1] = 1e-3f;
  ExpectInvalid(ValidateRigidPose(Pose(R, {}), "X_AB"), {"X_AB"});
}

TEST(Rotation3Test, HalfTurnXIsRotXOfPiWithExactEntries) {
  const Rotation3 exact = Rotation3::HalfTurnX(), trig = Rotation3::RotX(kPi);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(exact.r[i][j], trig.r[i][j], 1e-6) << "entry " << i << j;
      const float e = exact.r[i][j];
      EXPECT_TRUE(e == 0.0f || e == 1.0f || e == -1.0f) << e;
    }
  }
}

TEST(Rotation3Test, QuarterTurnsAreRotZWithExactEntries) {
  for (int k = -5; k <= 5; ++k) {
    const Rotation3 exact = Rotation3::QuarterTurnsZ(k);
    const Rotation3 trig = Rotation3::RotZ(k * kPi / 2);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(exact.r[i][j], trig.r[i][j], 1e-6) << k << " turns, entry " << i << j;
        const float e = exact.r[i][j];
        EXPECT_TRUE(e == 0.0f || e == 1.0f || e == -1.0f) << k << " turns: " << e;
      }
    }
  }
}

}  // namespace
}  // namespace vamrmp
