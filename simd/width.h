// The batch width shared by every SIMD kernel, and what the build targets.
//
// A batch holds kBatchWidth configurations (the paper's W = 8) in
// structure-of-arrays form. This header has no vector types, so any target
// may include it:
//
//   float x[vamrmp::kBatchWidth];            // one coordinate of 8 lanes
//   std::printf("%s\n", vamrmp::ActiveSimdTargetName().c_str());
#ifndef VAMRMP_SIMD_WIDTH_H_
#define VAMRMP_SIMD_WIDTH_H_

#include <cstddef>
#include <string>
#include <vector>

namespace vamrmp {

// The paper fixes W = 8 and does not tune it. Batches of 8 floats fill one
// AVX2 register, two 128-bit registers, or half an AVX-512 register.
// `--config=avx512_w16` builds everything with W = 16 (one AVX-512
// register); the build sets VAMRMP_BATCH_WIDTH for every target at once.
#ifdef VAMRMP_BATCH_WIDTH
inline constexpr std::size_t kBatchWidth = VAMRMP_BATCH_WIDTH;
#else
inline constexpr std::size_t kBatchWidth = 8;
#endif
static_assert(kBatchWidth == 8 || kBatchWidth == 16, "batches of 8 or 16 configurations");

// Name of the Highway target the dispatched kernels run on in this process
// (e.g. "AVX2", "AVX3" for AVX-512, "SSE4", "EMU128").
std::string ActiveSimdTargetName();

// Names of all targets compiled into the kernels that this CPU can run,
// best first.
std::vector<std::string> AvailableSimdTargetNames();

// What `--config` this binary was built with: "dynamic" (the default:
// kernels for several targets, chosen at run time), "avx2", "avx512",
// "avx512_w16" or "portable".
std::string SimdBuildConfig();

}  // namespace vamrmp

#endif  // VAMRMP_SIMD_WIDTH_H_
