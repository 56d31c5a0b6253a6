#include "viewer/world_spheres.h"

#include <cmath>
#include <random>
#include <vector>

#include "geometry/pose.h"
#include "gtest/gtest.h"
#include "robots/panda.h"
#include "robots/scalar_kinematics.h"

namespace vamrmp {
namespace {

// Against the scalar FK in the base frame, mapped to the world by the
// mount's pose: 21 configurations (two full batches and a partial one).
TEST(WorldSphereCentersTest, MatchesTheScalarFkThroughTheMount) {
  const RobotModel panda = PandaModel();
  const Mount mount = Mount::Ceiling({0.3f, -0.2f, 1.8f}, 0.7f);
  std::mt19937 rng(5);
  std::vector<float> states;
  const std::size_t n = 21, dof = panda.dof(), S = panda.num_spheres();
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < dof; ++j) {
      const float lo = panda.description().lower[j], hi = panda.description().upper[j];
      states.push_back(std::uniform_real_distribution<float>(lo, hi)(rng));
    }
  }
  const std::vector<float> p_W = WorldSphereCenters(panda, mount, states);
  ASSERT_EQ(p_W.size(), n * S * 3);
  std::vector<Vector3> p_B(S);
  for (std::size_t k = 0; k < n; ++k) {
    RobotSpheresScalar(panda, states.data() + k * dof, p_B.data(), nullptr);
    for (std::size_t s = 0; s < S; ++s) {
      const Vector3 expected = mount.X_WB() * p_B[s];
      const float* got = p_W.data() + (k * S + s) * 3;
      EXPECT_NEAR(got[0], expected.x, 1e-5f) << "configuration " << k << " sphere " << s;
      EXPECT_NEAR(got[1], expected.y, 1e-5f);
      EXPECT_NEAR(got[2], expected.z, 1e-5f);
    }
  }
  EXPECT_TRUE(WorldSphereCenters(panda, mount, {}).empty());
}

}  // namespace
}  // namespace vamrmp
