// Dispatched entry points to the batched collision kernels of
// collision-inl.h, for tests and code without vector types: each runs the
// best Highway target of this CPU (or the one a test forces with
// hwy::SetSupportedTargetsForTest). Bit b of a result is lane b.
//
//   float x[kBatchWidth], y[kBatchWidth], z[kBatchWidth];  // 8 sphere centres
//   uint32_t hits = SphereLanesVsEnvironmentBits(x, y, z, 0.05f, env.view());
//
// Results equal collision_scalar.h bit for bit on every target. SIMD code
// calls the kernels in collision-inl.h directly instead; each call here pays
// an indirect call.
//
// Preconditions (not checked: these are hot paths): x, y, z point to
// kBatchWidth floats, the view comes from a live Environment, radius is
// finite and >= 0. Touching counts as overlapping; a NaN lane overlaps.
#ifndef VAMRMP_GEOMETRY_COLLISION_H_
#define VAMRMP_GEOMETRY_COLLISION_H_

#include <cstdint>

#include "geometry/environment_view.h"
#include "geometry/sphere_set.h"

namespace vamrmp {

// Bit i set iff the sphere (x[i], y[i], z[i], radius) overlaps or touches
// any obstacle of `env`. Exact.
uint32_t SphereLanesVsEnvironmentBits(const float* x, const float* y, const float* z, float radius,
                                      const EnvironmentView& env);
// Early exit: zero iff the exact result is zero, otherwise a non-empty
// subset of its bits.
uint32_t SphereLanesVsEnvironmentEarlyExitBits(const float* x, const float* y, const float* z,
                                               float radius, const EnvironmentView& env);

// Against the obstacles of one type only. Exact.
uint32_t SphereLanesVsSpheresBits(const float* x, const float* y, const float* z, float radius,
                                  const EnvironmentView& env);
uint32_t SphereLanesVsCapsulesBits(const float* x, const float* y, const float* z, float radius,
                                   const EnvironmentView& env);
uint32_t SphereLanesVsCylindersBits(const float* x, const float* y, const float* z, float radius,
                                    const EnvironmentView& env);
uint32_t SphereLanesVsCuboidsBits(const float* x, const float* y, const float* z, float radius,
                                  const EnvironmentView& env);

// Bit i set iff some sphere of `set` overlaps some obstacle in
// configuration i; early exit as for SphereLanesVsEnvironmentEarlyExitBits.
uint32_t SphereSetVsEnvironmentBits(const SphereSetLanes& set, const EnvironmentView& env,
                                    bool early_exit);

// Bit i set iff some sphere of `a` overlaps or touches some sphere of `b` in
// configuration i. Exact (what FindFirstConflict needs).
uint32_t SphereSetsOverlapBits(const SphereSetLanes& a, const SphereSetLanes& b);
// Early exit: zero iff SphereSetsOverlapBits is zero, otherwise a non-empty
// subset of its bits.
uint32_t SphereSetsOverlapEarlyExitBits(const SphereSetLanes& a, const SphereSetLanes& b);

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_COLLISION_H_
