#include "simd/width.h"

#include <algorithm>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

// The paper's W = 8, except in the 16-lane AVX-512 build.
TEST(WidthTest, PaperWidth) {
  EXPECT_EQ(kBatchWidth, SimdBuildConfig() == "avx512_w16" ? 16u : 8u);
}

TEST(WidthTest, ActiveTargetIsTheBestAvailable) {
  const std::vector<std::string> names = AvailableSimdTargetNames();
  ASSERT_FALSE(names.empty()) << "no compiled target runs on this CPU";
  EXPECT_EQ(ActiveSimdTargetName(), names.front());
  // Whatever the config, a portable fallback exists or the one static target
  // is supported (the CPU check would have stopped the binary otherwise).
  const std::string config = SimdBuildConfig();
  if (config == "dynamic") {
    // EMU128, or SCALAR where Highway disables EMU128 (GCC < 12.3).
    const bool has_fallback =
        std::find(names.begin(), names.end(), "EMU128") != names.end() ||
        std::find(names.begin(), names.end(), "SCALAR") != names.end();
    EXPECT_TRUE(has_fallback) << "the default build must carry the portable fallback";
    // AVX-512 is left out of the default dispatch (tools/vamrmp.bzl).
    EXPECT_EQ(std::find(names.begin(), names.end(), "AVX3"), names.end());
  } else {
    EXPECT_EQ(names.size(), 1u) << config << " builds one target";
    if (config == "portable") {
      EXPECT_TRUE(names.front() == "EMU128" || names.front() == "SCALAR") << names.front();
    }
    if (config == "avx2") {
      EXPECT_EQ(names.front(), "AVX2");
    }
    if (config == "avx512" || config == "avx512_w16") {
      EXPECT_EQ(names.front(), "AVX3");
    }
  }
}

}  // namespace
}  // namespace vamrmp
