// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "geometry/collision.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "geometry/collision.h"

#include "geometry/collision-inl.h"
#include "hwy/highway.h"
#include "simd/batch-inl.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using FB = FloatBatch<kBatchWidth>;

uint32_t SphereLanesVsEnvironmentImpl(const float* x, const float* y, const float* z, float radius,
                                      const EnvironmentView& env) {
  return SphereVsEnvironment(FB::Load(x), FB::Load(y), FB::Load(z), radius, env).Bits();
}
uint32_t SphereLanesVsEnvironmentEarlyExitImpl(const float* x, const float* y, const float* z,
                                               float radius, const EnvironmentView& env) {
  return SphereVsEnvironmentEarlyExit(FB::Load(x), FB::Load(y), FB::Load(z), radius, env).Bits();
}
uint32_t SphereLanesVsSpheresImpl(const float* x, const float* y, const float* z, float radius,
                                  const EnvironmentView& env) {
  return SphereVsSpheres(FB::Load(x), FB::Load(y), FB::Load(z), radius, env).Bits();
}
uint32_t SphereLanesVsCapsulesImpl(const float* x, const float* y, const float* z, float radius,
                                   const EnvironmentView& env) {
  return SphereVsCapsules(FB::Load(x), FB::Load(y), FB::Load(z), radius, env).Bits();
}
uint32_t SphereLanesVsCylindersImpl(const float* x, const float* y, const float* z, float radius,
                                    const EnvironmentView& env) {
  return SphereVsCylinders(FB::Load(x), FB::Load(y), FB::Load(z), radius, env).Bits();
}
uint32_t SphereLanesVsCuboidsImpl(const float* x, const float* y, const float* z, float radius,
                                  const EnvironmentView& env) {
  return SphereVsCuboids(FB::Load(x), FB::Load(y), FB::Load(z), radius, env).Bits();
}
uint32_t SphereSetVsEnvironmentImpl(const SphereSetLanes& set, const EnvironmentView& env,
                                    bool early_exit) {
  return SphereSetVsEnvironment(set, env, early_exit).Bits();
}
uint32_t SphereSetsOverlapImpl(const SphereSetLanes& a, const SphereSetLanes& b) {
  return SphereSetsOverlap(a, b, /*early_exit=*/false).Bits();
}
uint32_t SphereSetsOverlapEarlyExitImpl(const SphereSetLanes& a, const SphereSetLanes& b) {
  return SphereSetsOverlap(a, b, /*early_exit=*/true).Bits();
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {

HWY_EXPORT(SphereLanesVsEnvironmentImpl);
HWY_EXPORT(SphereLanesVsEnvironmentEarlyExitImpl);
HWY_EXPORT(SphereLanesVsSpheresImpl);
HWY_EXPORT(SphereLanesVsCapsulesImpl);
HWY_EXPORT(SphereLanesVsCylindersImpl);
HWY_EXPORT(SphereLanesVsCuboidsImpl);
HWY_EXPORT(SphereSetVsEnvironmentImpl);
HWY_EXPORT(SphereSetsOverlapImpl);
HWY_EXPORT(SphereSetsOverlapEarlyExitImpl);

uint32_t SphereLanesVsEnvironmentBits(const float* x, const float* y, const float* z, float radius,
                                      const EnvironmentView& env) {
  return HWY_DYNAMIC_DISPATCH(SphereLanesVsEnvironmentImpl)(x, y, z, radius, env);
}
uint32_t SphereLanesVsEnvironmentEarlyExitBits(const float* x, const float* y, const float* z,
                                               float radius, const EnvironmentView& env) {
  return HWY_DYNAMIC_DISPATCH(SphereLanesVsEnvironmentEarlyExitImpl)(x, y, z, radius, env);
}
uint32_t SphereLanesVsSpheresBits(const float* x, const float* y, const float* z, float radius,
                                  const EnvironmentView& env) {
  return HWY_DYNAMIC_DISPATCH(SphereLanesVsSpheresImpl)(x, y, z, radius, env);
}
uint32_t SphereLanesVsCapsulesBits(const float* x, const float* y, const float* z, float radius,
                                   const EnvironmentView& env) {
  return HWY_DYNAMIC_DISPATCH(SphereLanesVsCapsulesImpl)(x, y, z, radius, env);
}
uint32_t SphereLanesVsCylindersBits(const float* x, const float* y, const float* z, float radius,
                                    const EnvironmentView& env) {
  return HWY_DYNAMIC_DISPATCH(SphereLanesVsCylindersImpl)(x, y, z, radius, env);
}
uint32_t SphereLanesVsCuboidsBits(const float* x, const float* y, const float* z, float radius,
                                  const EnvironmentView& env) {
  return HWY_DYNAMIC_DISPATCH(SphereLanesVsCuboidsImpl)(x, y, z, radius, env);
}
uint32_t SphereSetVsEnvironmentBits(const SphereSetLanes& set, const EnvironmentView& env,
                                    bool early_exit) {
  return HWY_DYNAMIC_DISPATCH(SphereSetVsEnvironmentImpl)(set, env, early_exit);
}
uint32_t SphereSetsOverlapBits(const SphereSetLanes& a, const SphereSetLanes& b) {
  return HWY_DYNAMIC_DISPATCH(SphereSetsOverlapImpl)(a, b);
}
uint32_t SphereSetsOverlapEarlyExitBits(const SphereSetLanes& a, const SphereSetLanes& b) {
  return HWY_DYNAMIC_DISPATCH(SphereSetsOverlapEarlyExitImpl)(a, b);
}

}  // namespace vamrmp
#endif
