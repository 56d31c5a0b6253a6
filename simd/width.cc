#include "simd/width.h"

#include <cstdint>

#include "hwy/highway.h"
#include "hwy/targets.h"

namespace vamrmp {
namespace {

// The best bit is the lowest one (Highway's convention).
int64_t BestTarget(int64_t targets) { return targets & -targets; }

}  // namespace

std::string ActiveSimdTargetName() {
  // HWY_TARGETS is what this translation unit was compiled for, which is
  // what every kernel was compiled for: //simd:batch propagates the policy.
  const int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  if (usable == 0) return "none";
  return hwy::TargetName(BestTarget(usable));
}

std::vector<std::string> AvailableSimdTargetNames() {
  std::vector<std::string> names;
  int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  while (usable != 0) {
    const int64_t best = BestTarget(usable);
    names.push_back(hwy::TargetName(best));
    usable &= ~best;
  }
  return names;
}

std::string SimdBuildConfig() {
#if defined(VAMRMP_SIMD_CONFIG)
  return VAMRMP_SIMD_CONFIG;
#else
  return "dynamic";
#endif
}

}  // namespace vamrmp
