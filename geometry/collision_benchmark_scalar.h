// The scalar side of collision_benchmark: one lane and one obstacle at a
// time, compiled with the auto-vectoriser off, so the benchmark's ratio
// measures the SIMD kernels against plain scalar code.
//
//   SphereBatchesVsEnvironmentScalar(x, y, z, batches, 0.05f, env.view(), bits);
#ifndef VAMRMP_GEOMETRY_COLLISION_BENCHMARK_SCALAR_H_
#define VAMRMP_GEOMETRY_COLLISION_BENCHMARK_SCALAR_H_

#include <cstddef>
#include <cstdint>

#include "geometry/environment_view.h"

namespace vamrmp {
namespace bench {

// For each of `batches` batches b of kBatchWidth spheres (centres at
// x[b * kBatchWidth + lane], ...; radius `radius`): bits[b] as
// SphereLanesVsEnvironmentBits. Each lane stops at its first hit.
void SphereBatchesVsEnvironmentScalar(const float* x, const float* y, const float* z,
                                      std::size_t batches, float radius, const EnvironmentView& env,
                                      uint32_t* bits);

}  // namespace bench
}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_COLLISION_BENCHMARK_SCALAR_H_
