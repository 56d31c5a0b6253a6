// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "robots/collision.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "robots/collision.h"

#include "hwy/highway.h"
#include "robots/collision-inl.h"
#include "robots/internal/collision_pair.h"
#include "robots/kinematics-inl.h"
#include "robots/kinematics.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

uint32_t SelfImpl(const RobotLayout& L, const SphereBatch& s, bool early_exit) {
  return SelfCollisionKernel(L, s, early_exit).Bits();
}
uint32_t PaddedSelfImpl(const RobotLayout& L, const SphereBatch& s, const float* pair_pad,
                        bool early_exit) {
  return PaddedSelfCollisionKernel(L, s, pair_pad, early_exit).Bits();
}
uint32_t EnvironmentImpl(const RobotLayout& L, const SphereBatch& s, const EnvironmentView& env,
                         bool early_exit) {
  return EnvironmentCollisionKernel(L, s, env, early_exit).Bits();
}
uint32_t RobotRobotImpl(const RobotLayout& La, const SphereBatch& a, const RobotLayout& Lb,
                        const SphereBatch& b, bool early_exit) {
  return RobotRobotCollisionKernel(La, a, Lb, b, early_exit).Bits();
}
uint32_t StateImpl(const RobotLayout& L, const float* q, const EnvironmentView& env,
                   bool early_exit, SphereBatch* scratch) {
  RobotSpheresKernel(L, q, scratch->view());
  return EnvironmentAndSelfKernel(L, *scratch, env, early_exit).Bits();
}
uint32_t StatePairImpl(const RobotLayout& L, const float* q0, const float* q1,
                       const EnvironmentView& env, bool early_exit, SphereBatch* s0,
                       SphereBatch* s1) {
  ComputeSpheresPair(L, q0, q1, s0, s1);
  const uint32_t hit0 = EnvironmentAndSelfKernel(L, *s0, env, early_exit).Bits();
  if (early_exit && hit0 != 0) return hit0;
  return hit0 | EnvironmentAndSelfKernel(L, *s1, env, early_exit).Bits() << kBatchWidth;
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {

HWY_EXPORT(SelfImpl);
HWY_EXPORT(PaddedSelfImpl);
HWY_EXPORT(EnvironmentImpl);
HWY_EXPORT(RobotRobotImpl);
HWY_EXPORT(StateImpl);
HWY_EXPORT(StatePairImpl);

uint32_t SelfCollisionMask(const RobotModel& model, const SphereBatch& spheres,
                           bool early_exit) noexcept {
  if (model.layout().num_self_pairs == 0) return 0;
  return HWY_DYNAMIC_DISPATCH(SelfImpl)(model.layout(), spheres, early_exit);
}

uint32_t PaddedSelfCollisionMask(const RobotModel& model, const SphereBatch& spheres,
                                 const float* pair_pad, bool early_exit) noexcept {
  if (model.layout().num_self_pairs == 0) return 0;
  return HWY_DYNAMIC_DISPATCH(PaddedSelfImpl)(model.layout(), spheres, pair_pad, early_exit);
}

uint32_t EnvironmentCollisionMask(const RobotModel& model, const SphereBatch& spheres_B,
                                  const EnvironmentView& env_B, bool early_exit) noexcept {
  return HWY_DYNAMIC_DISPATCH(EnvironmentImpl)(model.layout(), spheres_B, env_B, early_exit);
}

uint32_t RobotRobotCollisionMask(const RobotModel& model_a, const SphereBatch& a_W,
                                 const RobotModel& model_b, const SphereBatch& b_W,
                                 bool early_exit) noexcept {
  return HWY_DYNAMIC_DISPATCH(RobotRobotImpl)(model_a.layout(), a_W, model_b.layout(), b_W,
                                              early_exit);
}

uint32_t StateCollisionMask(const RobotModel& model, const float* q_soa,
                            const EnvironmentView& env_B, bool early_exit,
                            SphereBatch* scratch) noexcept {
  return HWY_DYNAMIC_DISPATCH(StateImpl)(model.layout(), q_soa, env_B, early_exit, scratch);
}

uint32_t StateCollisionMaskPair(const RobotModel& model, const float* q0_soa, const float* q1_soa,
                                const EnvironmentView& env_B, bool early_exit,
                                StatePairScratch* scratch) noexcept {
  uint32_t mask;
  if (ComputeSpheresPairPays(model.layout()) &&
      robots_internal::StateCollisionMaskOnePass(model.layout(), q0_soa, q1_soa, env_B, early_exit,
                                                 &scratch->both, &mask)) {
    return mask;
  }
  return HWY_DYNAMIC_DISPATCH(StatePairImpl)(model.layout(), q0_soa, q1_soa, env_B, early_exit,
                                             &scratch->first, &scratch->second);
}

}  // namespace vamrmp
#endif  // HWY_ONCE
