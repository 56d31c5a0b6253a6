#include "planners/random.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

// The first draws of xoshiro256** seeded through SplitMix64, from an
// independent Python implementation of the two published algorithms.
TEST(RngTest, DrawsTheReferenceStream) {
  Xoshiro256 a(1), b(12345);
  EXPECT_EQ(a(), 0xb3f2af6d0fc710c5ull);
  EXPECT_EQ(a(), 0x853b559647364ceaull);
  EXPECT_EQ(a(), 0x92f89756082a4514ull);
  EXPECT_EQ(b(), 0xbe6a36374160d49bull);
  EXPECT_EQ(b(), 0x214aaa0637a688c6ull);
  EXPECT_EQ(b(), 0xf69d16de9954d388ull);
}

TEST(RngTest, UniformDrawsStayInTheirRangesAndCoverThem) {
  Rng rng(7);
  double sum = 0;
  float lo = 1, hi = 0;
  int64_t seen_min = 10, seen_max = -10;
  for (int i = 0; i < 100000; ++i) {
    const float u = rng.Uniform01();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    const int64_t k = rng.UniformInt(-3, 4);
    ASSERT_GE(k, -3);
    ASSERT_LE(k, 4);
    seen_min = std::min(seen_min, k);
    seen_max = std::max(seen_max, k);
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
  EXPECT_LT(lo, 0.001f);
  EXPECT_GT(hi, 0.999f);
  EXPECT_EQ(seen_min, -3);
  EXPECT_EQ(seen_max, 4);
}

TEST(RngTest, SameSeedSameStreamAndShuffle) {
  Rng a(42), b(42), c(43);
  EXPECT_EQ(a.Uniform01(), b.Uniform01());
  EXPECT_NE(b.Uniform01(), c.Uniform01());
  a.Uniform01();  // a and b have drawn twice
  std::vector<int> x(20), y(20);
  std::iota(x.begin(), x.end(), 0);
  y = x;
  std::shuffle(x.begin(), x.end(), a.engine());
  std::shuffle(y.begin(), y.end(), b.engine());
  EXPECT_EQ(x, y);
}

}  // namespace
}  // namespace vamrmp
