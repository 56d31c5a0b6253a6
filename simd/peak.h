// An estimate of this core's peak float throughput on the active SIMD
// target: independent fused multiply-add chains, long enough to hide the
// FMA latency. Used by the experiments to say how close the kernels come
// to the hardware, and by simd_benchmark.
//
//   const double flops = vamrmp::MeasurePeakFlops(0.05);  // ~50 ms
#ifndef VAMRMP_SIMD_PEAK_H_
#define VAMRMP_SIMD_PEAK_H_

#include <cstddef>

namespace vamrmp {

// Runs `rounds` rounds of kFmaChains independent FMA chains on kBatchWidth
// lanes (dispatched); returns a lane value so the work cannot be optimised
// away. Each round is kFmaChains * kBatchWidth FMAs, 2 flops each. Eight
// chains cover the FMA latency of current cores (4-5 cycles at up to two
// per cycle) and, with the two constants, fit AVX2's 16 registers.
inline constexpr std::size_t kFmaChains = 8;
float FmaChains(std::size_t rounds);

// Stores `value` to out[0, n * kBatchWidth) as n full-width stores, one
// after another (dispatched, unaligned like the kernels' stores): the
// store throughput under a kernel that writes that much, as the FK writes
// every point (robots_benchmark's BM_FkStoreFloor_Simd).
void StoreBatches(float* out, std::size_t n, float value);

// Float operations per second (an FMA counts 2) over about `seconds`.
double MeasurePeakFlops(double seconds);

}  // namespace vamrmp

#endif  // VAMRMP_SIMD_PEAK_H_
