// The SIMD side of simd_benchmark: kernels dispatched to the best target (or
// the one forced with hwy::SetSupportedTargetsForTest).
//
//   uint32_t hits = vamrmp::bench::AllPairsOverlapSimd(a, b);
#ifndef VAMRMP_SIMD_SIMD_BENCHMARK_KERNELS_H_
#define VAMRMP_SIMD_SIMD_BENCHMARK_KERNELS_H_

#include <cstddef>
#include <cstdint>

namespace vamrmp {
namespace bench {

// kBatchWidth configurations of one sphere set, structure of arrays:
// x[s * kBatchWidth + lane] is sphere s in configuration `lane`. The radius
// of a sphere is the same in every configuration.
struct SphereSetLanes {
  const float* x;
  const float* y;
  const float* z;
  const float* r;
  std::size_t count;
};

// Bit `lane` is set iff some sphere of `a` overlaps (or touches) some sphere
// of `b` in that configuration. Exhaustive: checks all pairs, no early exit.
uint32_t AllPairsOverlapSimd(const SphereSetLanes& a, const SphereSetLanes& b);

// s[i] = sin(x[i]), c[i] = cos(x[i]); n is a multiple of kBatchWidth.
void SinCosSimd(const float* x, float* s, float* c, std::size_t n);

// The same with SinCos, the bit-reproducible version the kinematics use.
void SinCosBitExactSimd(const float* x, float* s, float* c, std::size_t n);

}  // namespace bench
}  // namespace vamrmp

#endif  // VAMRMP_SIMD_SIMD_BENCHMARK_KERNELS_H_
