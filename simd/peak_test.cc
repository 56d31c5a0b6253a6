// simd/peak's kernels against plain loops, on every target this CPU has:
// StoreBatches writes exactly its range, and FmaChains computes the chains
// it says (to within the rounding of an unfused multiply-add, which the
// targets without FMA use).
#include "simd/peak.h"

#include <vector>

#include "gtest/gtest.h"
#include "hwy/targets.h"
#include "simd/every_target.h"
#include "simd/width.h"

namespace vamrmp {
namespace {

TEST(PeakTest, StoreBatchesWritesItsRangeOnly) {
  const int ran = ForEachSupportedTarget([](int64_t target) {
    for (const std::size_t n : {0u, 1u, 3u, 210u}) {
      std::vector<float> out((n + 2) * kBatchWidth + 1, -1.0f);
      StoreBatches(out.data() + 1, n, 2.5f);  // unaligned, as the FK's stores may be
      for (std::size_t i = 0; i < out.size(); ++i) {
        const bool inside = i >= 1 && i < 1 + n * kBatchWidth;
        ASSERT_EQ(out[i], inside ? 2.5f : -1.0f)
            << hwy::TargetName(target) << ", n = " << n << ", float " << i;
      }
    }
  });
  EXPECT_GE(ran, 1);
}

TEST(PeakTest, FmaChainsComputesTheChains) {
  // Chain k starts at 1 + 0.01 k and runs acc = acc * 0.999999f + 1e-7f;
  // the kernel returns the largest lane of the chains' sum (in double here).
  for (const std::size_t rounds : {1u, 100u, 4096u}) {
    double sum = 0;
    for (std::size_t k = 0; k < kFmaChains; ++k) {
      double acc = 1.0 + 0.01 * k;
      for (std::size_t it = 0; it < rounds; ++it) acc = acc * double{0.999999f} + double{1e-7f};
      sum += acc;
    }
    ForEachSupportedTarget([&](int64_t target) {
      // At most one float rounding per operation (two without FMA).
      EXPECT_NEAR(FmaChains(rounds), sum, sum * (2.0 * rounds + kFmaChains) * 0x1p-24)
          << hwy::TargetName(target) << ", " << rounds << " rounds";
    });
  }
}

}  // namespace
}  // namespace vamrmp
