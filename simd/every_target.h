// Runs a test once per SIMD target this CPU supports, for kernels whose
// answers must be the same bits on every target:
//
//   const int ran = ForEachSupportedTarget([&](int64_t target) {
//     ASSERT_EQ(Kernel(x), Reference(x)) << hwy::TargetName(target);
//   });
//
// During each call Highway's dynamic dispatch sees that target and every
// lesser one (lower bits are better targets), so a kernel whose build or
// dispatch table lacks the target runs on the next one it has. The normal
// dispatch is restored afterwards. A fatal assertion in fn ends that
// target's call; the test still fails.
#ifndef VAMRMP_SIMD_EVERY_TARGET_H_
#define VAMRMP_SIMD_EVERY_TARGET_H_

#include <cstdint>

#include "hwy/targets.h"

namespace vamrmp {

// Calls fn(target) for each of AVX3, AVX2, SSE4, EMU128 and SCALAR this CPU
// supports; returns how many.
template <class Fn>
int ForEachSupportedTarget(Fn&& fn) {
  int ran = 0;
  for (const int64_t target : {HWY_AVX3, HWY_AVX2, HWY_SSE4, HWY_EMU128, HWY_SCALAR}) {
    if ((hwy::SupportedTargets() & target) == 0) continue;
    hwy::SetSupportedTargetsForTest(target | ~(target - 1));
    ++ran;
    fn(target);
  }
  hwy::SetSupportedTargetsForTest(0);
  return ran;
}

}  // namespace vamrmp

#endif  // VAMRMP_SIMD_EVERY_TARGET_H_
