// Per-target FK of two batches in one pass, 2 x kBatchWidth lanes in one
// register (AVX-512 at 8 configurations per batch): the generated kernel or
// the walk of chain_fk.inc on FloatBatch<2 W>, with the same float
// operations per lane as ComputeSpheres, so the same bits. Two sinks: the
// halves into two batches (ComputeSpheresPair, robots/kinematics_pair.cc)
// or all lanes into one BasicSphereBatch<2 W> (the one-pass checks of
// robots/collision_pair.cc).
//
// Include inside a Highway per-target section, in a translation unit whose
// dispatch includes AVX3 (kinematics_pair.cc says how); only where
// kPairOnePass holds does a caller instantiate these templates.

#if defined(VAMRMP_ROBOTS_KINEMATICS_PAIR_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VAMRMP_ROBOTS_KINEMATICS_PAIR_INL_H_
#undef VAMRMP_ROBOTS_KINEMATICS_PAIR_INL_H_
#else
#define VAMRMP_ROBOTS_KINEMATICS_PAIR_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include "hwy/highway.h"
#include "robots/internal/chain_program.h"
#include "robots/kinematics-inl.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"
#include "simd/batch-inl.h"
#include "simd/width.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {

inline constexpr std::size_t kPairWidth = 2 * kBatchWidth;
// True where one register holds both batches.
inline constexpr bool kPairOnePass = hn::MaxLanes(hn::ScalableTag<float>()) >= kPairWidth;

#if HWY_TARGET != HWY_SCALAR  // (no half vectors there; never one pass)
namespace chain_fk_pair {
// q: the two batches side by side, q[j * 2W + lane] (lanes W.. the second).
inline constexpr std::size_t kChainLanes = kPairWidth;
#define CHAIN_STRAIGHT_UNROLL _Pragma("GCC unroll 64")  // (fully: see chain_fk.inc)
#include "robots/internal/chain_fk_batch.inc"

// Lanes 0..W-1 into the first batch, W..2W-1 into the second, at the
// offsets the program precomputed for a SphereBatch.
// (Templates, so they are compiled only where kPairOnePass uses them.)
template <class R>
struct PairSink {
  float* base0;
  float* base1;
  uint32_t stride;  // x to y (and y to z): SphereBatch::coordinate_stride
  HWY_INLINE void Halves(const R& v, uint32_t offset) {
    using D = typename R::D;
    const hn::Half<D> dh;
    hn::StoreU(hn::LowerHalf(dh, v.vec(0)), dh, base0 + offset);
    hn::StoreU(hn::UpperHalf(dh, v.vec(0)), dh, base1 + offset);
  }
  HWY_INLINE void Store(const ChainPoint& p, const R& x, const R& y, const R& z) {
    Halves(x, p.offset);
    Halves(y, p.offset + stride);
    Halves(z, p.offset + 2 * stride);
  }
  HWY_INLINE void StoreConstant(const ChainPoint& p) {
    Store(p, R::Broadcast(p.x), R::Broadcast(p.y), R::Broadcast(p.z));
  }
};

// All lanes into one BasicSphereBatch<2 W>: the program's offsets are a
// SphereBatch's (point * W), so twice them.
template <class R>
struct WideSink {
  float* base;
  uint32_t stride;  // x to y (and y to z): BasicSphereBatch<2 W>::coordinate_stride
  HWY_INLINE void Store(const ChainPoint& p, const R& x, const R& y, const R& z) {
    float* at = base + 2 * p.offset;
    x.Store(at);
    y.Store(at + stride);
    z.Store(at + 2 * stride);
  }
  HWY_INLINE void StoreConstant(const ChainPoint& p) {
    Store(p, R::Broadcast(p.x), R::Broadcast(p.y), R::Broadcast(p.z));
  }
};

// Batches q0 and q1 (q[j * W + lane] each) side by side in q.
HWY_INLINE void InterleavePair(std::size_t dof, const float* q0, const float* q1, float* q) {
  for (std::size_t j = 0; j < dof; ++j) {
    for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
      q[j * kPairWidth + lane] = q0[j * kBatchWidth + lane];
      q[j * kPairWidth + kBatchWidth + lane] = q1[j * kBatchWidth + lane];
    }
  }
}
}  // namespace chain_fk_pair
#endif

}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
