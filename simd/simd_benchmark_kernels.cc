// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/simd_benchmark_kernels.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "hwy/highway.h"
#include "simd/batch-inl.h"
#include "simd/simd_benchmark_kernels.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using FB = FloatBatch<kBatchWidth>;
using MB = MaskBatch<kBatchWidth>;

uint32_t AllPairsOverlapImpl(const bench::SphereSetLanes& a,
                             const bench::SphereSetLanes& b) {
  MB hit = MB::None();
  for (std::size_t i = 0; i < a.count; ++i) {
    const FB ax = FB::Load(a.x + i * kBatchWidth);
    const FB ay = FB::Load(a.y + i * kBatchWidth);
    const FB az = FB::Load(a.z + i * kBatchWidth);
    for (std::size_t j = 0; j < b.count; ++j) {
      const FB dx = ax - FB::Load(b.x + j * kBatchWidth);
      const FB dy = ay - FB::Load(b.y + j * kBatchWidth);
      const FB dz = az - FB::Load(b.z + j * kBatchWidth);
      const float rr = a.r[i] + b.r[j];
      hit |= MulAdd(dx, dx, MulAdd(dy, dy, dz * dz)) <= FB::Broadcast(rr * rr);
    }
  }
  return hit.Bits();
}

void SinCosImpl(const float* x, float* s, float* c, std::size_t n) {
  for (std::size_t i = 0; i < n; i += kBatchWidth) {
    const FB v = FB::Load(x + i);
    Sin(v).Store(s + i);
    Cos(v).Store(c + i);
  }
}

void SinCosBitExactImpl(const float* x, float* s, float* c, std::size_t n) {
  for (std::size_t i = 0; i < n; i += kBatchWidth) {
    FB vs, vc;
    SinCos(FB::Load(x + i), &vs, &vc);
    vs.Store(s + i);
    vc.Store(c + i);
  }
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {
namespace bench {

HWY_EXPORT(AllPairsOverlapImpl);
HWY_EXPORT(SinCosImpl);
HWY_EXPORT(SinCosBitExactImpl);

uint32_t AllPairsOverlapSimd(const SphereSetLanes& a, const SphereSetLanes& b) {
  return HWY_DYNAMIC_DISPATCH(AllPairsOverlapImpl)(a, b);
}
void SinCosSimd(const float* x, float* s, float* c, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(SinCosImpl)(x, s, c, n);
}
void SinCosBitExactSimd(const float* x, float* s, float* c, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(SinCosBitExactImpl)(x, s, c, n);
}

}  // namespace bench
}  // namespace vamrmp
#endif
