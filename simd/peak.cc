// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/peak.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "simd/peak.h"

#include <chrono>
#include <utility>

#include "hwy/highway.h"
#include "simd/batch-inl.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using FB = FloatBatch<kBatchWidth>;

// One round: every chain one FMA further, written out so the chains are
// registers (a loop over an array of them kept the array on the stack, a
// load and a store per FMA: GCC 12 measured about 2.5x below the FMA
// throughput of a Zen 1 core).
template <std::size_t... K>
HWY_INLINE void Round(FB* acc, const FB& m, const FB& add, std::index_sequence<K...>) {
  ((acc[K] = MulAdd(acc[K], m, add)), ...);
}

float FmaChainsImpl(std::size_t rounds) {
  const FB m = FB::Broadcast(0.999999f);
  const FB add = FB::Broadcast(1e-7f);
  FB acc[kFmaChains];
  for (std::size_t k = 0; k < kFmaChains; ++k) acc[k] = FB::Broadcast(1.0f + 0.01f * k);
  for (std::size_t it = 0; it < rounds; ++it) {
    Round(acc, m, add, std::make_index_sequence<kFmaChains>());
  }
  FB sum = acc[0];
  for (std::size_t k = 1; k < kFmaChains; ++k) sum += acc[k];
  return ReduceMax(sum);
}

void StoreBatchesImpl(float* out, std::size_t n, float value) {
  const FB v = FB::Broadcast(value);
  for (std::size_t i = 0; i < n; ++i) v.Store(out + i * kBatchWidth);
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {

HWY_EXPORT(FmaChainsImpl);
HWY_EXPORT(StoreBatchesImpl);

float FmaChains(std::size_t rounds) { return HWY_DYNAMIC_DISPATCH(FmaChainsImpl)(rounds); }

void StoreBatches(float* out, std::size_t n, float value) {
  HWY_DYNAMIC_DISPATCH(StoreBatchesImpl)(out, n, value);
}

double MeasurePeakFlops(double seconds) {
  using Clock = std::chrono::steady_clock;
  std::size_t rounds = 1 << 12;
  volatile float sink = 0;
  for (;;) {
    const Clock::time_point start = Clock::now();
    sink = sink + FmaChains(rounds);
    const double s = std::chrono::duration<double>(Clock::now() - start).count();
    if (s >= seconds || rounds >= (std::size_t{1} << 34)) {
      return 2.0 * kFmaChains * kBatchWidth * static_cast<double>(rounds) / s;
    }
    rounds *= 2;
  }
}

}  // namespace vamrmp
#endif
