// A user's own SIMD kernel on VA-MRMP's batches, dispatched like ours, and
// checked against VA-MRMP's scalar reference.

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "consumer_test.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "gtest/gtest.h"
#include "hwy/highway.h"
#include "simd/batch-inl.h"
#include "simd/scalar_batch.h"
#include "simd/width.h"

HWY_BEFORE_NAMESPACE();
namespace consumer {
namespace HWY_NAMESPACE {

using FB = vamrmp::HWY_NAMESPACE::FloatBatch<>;

// Squared distance of kBatchWidth points to the origin.
void SquaredNorms(const float* x, const float* y, float* out) {
  const FB bx = FB::Load(x), by = FB::Load(y);
  MulAdd(bx, bx, by * by).Store(out);
}

}  // namespace HWY_NAMESPACE
}  // namespace consumer
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace consumer {
HWY_EXPORT(SquaredNorms);

TEST(ConsumerTest, UsesVamrmpBatches) {
  constexpr std::size_t kW = vamrmp::kBatchWidth;
  float x[kW], y[kW], out[kW];
  for (std::size_t i = 0; i < kW; ++i) {
    x[i] = 0.5f * i;
    y[i] = 1.0f - 0.25f * i;
  }
  HWY_DYNAMIC_DISPATCH(SquaredNorms)(x, y, out);
  const auto sx = vamrmp::ScalarBatch<kW>::Load(x), sy = vamrmp::ScalarBatch<kW>::Load(y);
  const auto ref = vamrmp::MulAdd(sx, sx, sy * sy);
  for (std::size_t i = 0; i < kW; ++i) {
    // Small integers and quarters: every rounding order gives the exact value.
    EXPECT_EQ(out[i], ref.lane[i]) << "lane " << i;
  }
  EXPECT_FALSE(vamrmp::ActiveSimdTargetName().empty());
}
}  // namespace consumer
#endif
