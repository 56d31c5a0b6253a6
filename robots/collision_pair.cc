// FK, environment and self-collision of two batches in one pass of
// 2 x kBatchWidth lanes (robots/internal/collision_pair.h): where one
// register holds both batches (AVX-512 at 8 configurations per batch), the
// FK (robots/kinematics_pair-inl.h) stores all 16 lanes into one
// BasicSphereBatch<16>, and the checks of robots/collision-inl.h run on it
// at 16 lanes, so every test, bound and loop step is done once for both
// batches. The same tests per lane as the 8-lane kernels, so the same
// masks (exact ones with early_exit = false).
//
// As in robots/kinematics_pair.cc, this unit's dispatch includes AVX3 (the
// default build leaves it out of every other kernel: tools/vamrmp.bzl);
// the static configs compile one target and are left alone.
#if !defined(HWY_COMPILE_ONLY_STATIC) && !defined(HWY_COMPILE_ONLY_EMU128)
#undef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3_DL)
#endif

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "robots/collision_pair.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "robots/internal/collision_pair.h"

#include <cstddef>
#include <cstdint>

#include "hwy/highway.h"
#include "robots/collision-inl.h"
#include "robots/kinematics_pair-inl.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

// (A template, so targets without one pass never compile the 16-lane path.)
template <bool kUsePair = kPairOnePass>
HWY_INLINE bool OnePass(const RobotLayout& L, const float* q0, const float* q1,
                        const EnvironmentView& env, bool early_exit,
                        BasicSphereBatch<kPairWidth>* both, uint32_t* mask) {
#if HWY_TARGET != HWY_SCALAR
  if constexpr (kUsePair) {
    HWY_ALIGN float q[kMaxRobotDof * kPairWidth];
    chain_fk_pair::InterleavePair(L.dof, q0, q1, q);
    chain_fk_pair::WideSink<chain_fk_pair::Real> sink{
        both->view().x, static_cast<uint32_t>(both->coordinate_stride())};
    chain_fk_pair::ChainRunFastest(*L.chain, q, sink);
    *mask = EnvironmentAndSelfKernel(L, *both, env, early_exit).Bits();
    return true;
  }
#endif
  return false;
}

bool OnePassImpl(const RobotLayout& L, const float* q0, const float* q1, const EnvironmentView& env,
                 bool early_exit, BasicSphereBatch<kPairWidth>* both, uint32_t* mask) {
  if (L.kind != RobotKind::kArm || L.chain == nullptr) return false;
  return OnePass(L, q0, q1, env, early_exit, both, mask);
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp::robots_internal {

HWY_EXPORT(OnePassImpl);

bool StateCollisionMaskOnePass(const RobotLayout& layout, const float* q0_soa, const float* q1_soa,
                               const EnvironmentView& env_B, bool early_exit,
                               BasicSphereBatch<2 * kBatchWidth>* both, uint32_t* mask) noexcept {
  return HWY_DYNAMIC_DISPATCH(OnePassImpl)(layout, q0_soa, q1_soa, env_B, early_exit, both, mask);
}

}  // namespace vamrmp::robots_internal
#endif  // HWY_ONCE
