#include "simd/width.h"

#include <algorithm>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

TEST(WidthTest, PaperWidth) { EXPECT_EQ(kBatchWidth, 8u); }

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
  } else {
    EXPECT_EQ(names.size(), 1u) << config << " builds one target";
    if (config == "portable") {
      EXPECT_TRUE(names.front() == "EMU128" || names.front() == "SCALAR") << names.front();
    }
    if (config == "avx2") {
      EXPECT_EQ(names.front(), "AVX2");
    }
    if (config == "avx512") {
      EXPECT_EQ(names.front(), "AVX3");
    }
  }
}

}  // namespace
}  // namespace vamrmp
