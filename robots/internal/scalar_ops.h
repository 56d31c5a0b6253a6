// The float operations the scalar instantiations of the FK chain use
// (robots/internal/panda_fk_chain.inc): one namespace per rounding mode, to
// mirror a Highway target with (AVX2, AVX-512) or without (SSE4, portable)
// fused multiply-add. Include only from .cc files compiled with
// -ffp-contract=off, so GCC does not fuse the unfused forms itself.
//
//   namespace my_chain { using namespace vamrmp::scalar_fused; ... }
#ifndef VAMRMP_ROBOTS_INTERNAL_SCALAR_OPS_H_
#define VAMRMP_ROBOTS_INTERNAL_SCALAR_OPS_H_

#include <cmath>

namespace vamrmp {

namespace scalar_fused {
using Real = float;
inline float K(float v) { return v; }
inline float MulAdd(float a, float b, float c) { return std::fma(a, b, c); }
inline float NegMulAdd(float a, float b, float c) { return std::fma(-a, b, c); }
}  // namespace scalar_fused

namespace scalar_unfused {
using Real = float;
inline float K(float v) { return v; }
inline float MulAdd(float a, float b, float c) { return a * b + c; }
inline float NegMulAdd(float a, float b, float c) { return c - a * b; }
}  // namespace scalar_unfused

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_SCALAR_OPS_H_
