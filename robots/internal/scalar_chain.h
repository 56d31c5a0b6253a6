// The FK program's operations (chain_fk.inc) on one float per lane: the
// scalar twin's (robots/scalar_kinematics.cc), and what tests compare a
// kernel with. Compile with -ffp-contract=off, as the SIMD kernels are.
//
//   vamrmp::scalar_chain::ChainRun(program, q, sink);  // a Sink as in chain_fk.inc
#ifndef VAMRMP_ROBOTS_INTERNAL_SCALAR_CHAIN_H_
#define VAMRMP_ROBOTS_INTERNAL_SCALAR_CHAIN_H_

#include <cstddef>
#include <cstdint>

#include "robots/internal/generated_kernels.h"
#include "simd/scalar_batch.h"

namespace vamrmp {
namespace scalar_chain {
using Real = float;
inline float K(float v) { return v; }
inline float LoadDof(const float* q, int dof) { return q[dof]; }
inline void SinCosR(float x, float* s, float* c) { ScalarSinCos(x, s, c); }
#define CHAIN_INLINE inline __attribute__((always_inline))
// Fully unrolled, as before the SIMD kernels' default of 4: the scalar twin
// is the baseline of the perf guard's ratios (tools/perf_floors.txt).
#define CHAIN_STRAIGHT_UNROLL _Pragma("GCC unroll 64")
#include "robots/internal/chain_fk.inc"
#undef CHAIN_INLINE
}  // namespace scalar_chain
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_SCALAR_CHAIN_H_
