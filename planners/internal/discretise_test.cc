#include "planners/internal/discretise.h"

#include <random>

#include "gtest/gtest.h"

namespace vamrmp {
namespace planners_internal {
namespace {

// Bit-identical to RobotPath::AppendMotion: planners validate these states
// and the solution checker re-derives nothing, so they must be the grid's.
TEST(DiscretiseTest, MatchesAppendMotionExactly) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::vector<float> buffer;
  for (int trial = 0; trial < 200; ++trial) {
    const int dim = 1 + trial % 7;
    std::vector<float> a(dim), b(dim);
    for (int j = 0; j < dim; ++j) {
      a[j] = u(rng);
      b[j] = u(rng);
    }
    const int timesteps = MotionTimesteps(a, b) + trial % 3;
    RobotPath reference(dim);
    reference.Append(a.data());
    reference.AppendMotion(b.data(), timesteps);
    const RobotPath mine = MotionPath(a.data(), b.data(), dim, timesteps, &buffer);
    ASSERT_EQ(mine.size(), reference.size());
    const absl::Span<const float> x = mine.states(), y = reference.states();
    for (std::size_t k = 0; k < x.size(); ++k) ASSERT_EQ(x[k], y[k]) << trial << " " << k;
  }
}

}  // namespace
}  // namespace planners_internal
}  // namespace vamrmp
