#include "primitives/composite_motion.h"

#include <cstring>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "primitives/path.h"

namespace vamrmp {
namespace {

// Against DiscretiseCompositeMotion, bit for bit (memcmp, so -0 and +0
// differ), on random teams of random dimensions and motion lengths,
// including zero-length robots.
TEST(CompositeMotionTest, MatchesDiscretiseCompositeMotionBitForBit) {
  std::mt19937 rng(7);
  int longest_not_first = 0;
  for (int c = 0; c < 500; ++c) {
    const int n = std::uniform_int_distribution<int>(1, 5)(rng);
    std::vector<int> dims;
    std::vector<std::vector<float>> a, b;
    std::vector<float> qa, qb;
    for (int i = 0; i < n; ++i) {
      dims.push_back(std::uniform_int_distribution<int>(1, 7)(rng));
      const float scale = std::uniform_real_distribution<float>(0.0f, 1.5f)(rng);
      std::vector<float> x(dims.back()), y(dims.back());
      for (int j = 0; j < dims.back(); ++j) {
        x[j] = std::uniform_real_distribution<float>(-3, 3)(rng);
        // Some coordinates stay put, some start at -0.
        y[j] = rng() % 4 == 0 ? x[j] : x[j] + scale * std::uniform_real_distribution<float>(-1, 1)(rng);
        if (rng() % 16 == 0) x[j] = -0.0f;
      }
      a.push_back(x);
      b.push_back(y);
      qa.insert(qa.end(), x.begin(), x.end());
      qb.insert(qb.end(), y.begin(), y.end());
    }
    const PathSet paths = *DiscretiseCompositeMotion(a, b);
    const int T = CompositeMotionTimesteps(dims, qa.data(), qb.data());
    ASSERT_EQ(MaxTimesteps(paths), static_cast<std::size_t>(T) + 1);
    longest_not_first += MotionTimesteps(a[0], b[0]) < T;
    std::size_t offset = 0;
    for (int i = 0; i < n; ++i) {
      std::vector<float> q(dims[i]);
      for (int t = 0; t <= T; ++t) {
        MotionStateAt(qa.data() + offset, qb.data() + offset, dims[i], t, T, q.data());
        ASSERT_EQ(std::memcmp(q.data(), paths[i].StateAt(t), dims[i] * sizeof(float)), 0)
            << "case " << c << " robot " << i << " t " << t;
      }
      offset += dims[i];
    }
  }
  EXPECT_GT(longest_not_first, 0) << "T must come from the longest robot, not the first";
}

// Against DiscretiseCompositeMotion edge by edge: each robot's path is the
// first waypoint, then every edge's states after its first, bit for bit.
TEST(CompositeMotionTest, PathsThroughWaypointsJoinTheEdgesGrids) {
  std::mt19937 rng(11);
  for (int c = 0; c < 200; ++c) {
    const int n = std::uniform_int_distribution<int>(1, 4)(rng);
    std::vector<int> dims;
    for (int i = 0; i < n; ++i) dims.push_back(std::uniform_int_distribution<int>(1, 8)(rng));
    const int num_waypoints = std::uniform_int_distribution<int>(1, 5)(rng);
    std::vector<std::vector<float>> waypoints;  // composite
    std::vector<std::vector<std::vector<float>>> per_robot(num_waypoints);
    for (int k = 0; k < num_waypoints; ++k) {
      std::vector<float> w;
      for (int i = 0; i < n; ++i) {
        std::vector<float> q(dims[i]);
        for (float& x : q) x = std::uniform_real_distribution<float>(-2, 2)(rng);
        if (k > 0 && rng() % 4 == 0) q = per_robot[k - 1][i];  // a robot that waits
        per_robot[k].push_back(q);
        w.insert(w.end(), q.begin(), q.end());
      }
      waypoints.push_back(w);
    }
    std::vector<std::vector<float>> expected(n);
    for (int i = 0; i < n; ++i) expected[i] = per_robot[0][i];
    for (int k = 1; k < num_waypoints; ++k) {
      const PathSet edge = *DiscretiseCompositeMotion(per_robot[k - 1], per_robot[k]);
      for (int i = 0; i < n; ++i) {
        expected[i].insert(expected[i].end(), edge[i].states().begin() + dims[i],
                           edge[i].states().end());
      }
    }
    const PathSet paths = PathsThroughWaypoints(dims, waypoints);
    ASSERT_EQ(paths.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(paths[i].dimension(), dims[i]);
      ASSERT_EQ(paths[i].states().size(), expected[i].size()) << "case " << c << " robot " << i;
      EXPECT_EQ(std::memcmp(paths[i].states().data(), expected[i].data(),
                            expected[i].size() * sizeof(float)),
                0)
          << "case " << c << " robot " << i;
    }
  }
}

TEST(CompositeMotionTest, ZeroLengthMotionHasOneTimestep) {
  const std::vector<float> q = {0.5f, -1.0f, 2.0f};
  EXPECT_EQ(CompositeMotionTimesteps({1, 2}, q.data(), q.data()), 1);
}

}  // namespace
}  // namespace vamrmp
