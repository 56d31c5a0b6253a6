// The scalar side of simd_benchmark: one lane at a time, compiled with the
// auto-vectoriser off, so a ratio against simd_benchmark_kernels.h measures
// our SIMD and not GCC's.
#ifndef VAMRMP_SIMD_SIMD_BENCHMARK_SCALAR_H_
#define VAMRMP_SIMD_SIMD_BENCHMARK_SCALAR_H_

#include <cstddef>
#include <cstdint>

namespace vamrmp {
namespace bench {

// Same layout and result as AllPairsOverlapSimd (lanes = `lanes`).
uint32_t AllPairsOverlapScalar(const float* ax, const float* ay, const float* az,
                               const float* ar, std::size_t a_count, const float* bx,
                               const float* by, const float* bz, const float* br,
                               std::size_t b_count, std::size_t lanes);

void SinCosScalar(const float* x, float* s, float* c, std::size_t n);

// The same 8 multiply-add chains as FmaChains (simd/peak.h), on one lane.
float FmaChainsScalar(std::size_t iterations);

}  // namespace bench
}  // namespace vamrmp

#endif  // VAMRMP_SIMD_SIMD_BENCHMARK_SCALAR_H_
