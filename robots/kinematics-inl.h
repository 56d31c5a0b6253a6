// Per-target FK kernels: the generic FK of any model (RobotSpheresKernel:
// an arm's ChainProgram, or a single-sphere robot), and the base-to-world
// transform with the whole-robot bounding sphere per lane.
//
// Include inside a Highway per-target section (see simd/batch-inl.h); the
// dispatched entry points are in robots/kinematics.h. Kernels of other
// packages call one target's kernel directly:
//
//   hn::RobotSpheresKernel(model.layout(), q_soa, spheres.view());
//
// Every lane's numbers are exact functions of q, the same on every target
// (SinCos and unfused multiply-adds): RobotSpheresScalar
// (robots/scalar_kinematics.h) reproduces them bit for bit.

#if defined(VAMRMP_ROBOTS_KINEMATICS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VAMRMP_ROBOTS_KINEMATICS_INL_H_
#undef VAMRMP_ROBOTS_KINEMATICS_INL_H_
#else
#define VAMRMP_ROBOTS_KINEMATICS_INL_H_
#endif

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "geometry/pose.h"
#include "hwy/highway.h"
#include "robots/internal/generated_kernels.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"
#include "simd/batch-inl.h"
#include "simd/width.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {

namespace chain_fk {
inline constexpr std::size_t kChainLanes = kBatchWidth;
#include "robots/internal/chain_fk_batch.inc"

// Stores at the offsets the program precomputed for a SphereBatch.
struct BatchSink {
  float* base;         // SphereBatchView::x: the start of the batch's storage
  std::size_t stride;  // x to y (and y to z): SphereBatch::coordinate_stride
  HWY_INLINE void Store(const ChainPoint& p, const Real& x, const Real& y, const Real& z) {
    float* at = base + p.offset;
    x.Store(at);
    y.Store(at + stride);
    z.Store(at + 2 * stride);
  }
  HWY_INLINE void StoreConstant(const ChainPoint& p) { Store(p, K(p.x), K(p.y), K(p.z)); }
};
}  // namespace chain_fk

// An arm's FK program over kBatchWidth configurations q[j * W + lane].
HWY_INLINE void ChainSpheresKernel(const robots_internal::ChainProgram& prog,
                                   const float* HWY_RESTRICT q, const SphereBatchView& out) {
  chain_fk::BatchSink sink{out.x, static_cast<std::size_t>(out.y - out.x)};
#if HWY_TARGET == HWY_SCALAR
  // One lane per vector makes a generated kernel 8 times the code, for the
  // CPUs without SSE4 that this target serves: the walk is enough there.
  chain_fk::ChainRun(prog, q, sink);
#else
  chain_fk::ChainRunFastest(prog, q, sink);
#endif
}

// Mobile (dims = 2, z = 0) and flying (dims = 3) spheres: the centre is q.
HWY_INLINE void PointSpheresKernel(const float* HWY_RESTRICT q, std::size_t dims,
                                   const SphereBatchView& out) {
  using FB = FloatBatch<kBatchWidth>;
  const FB x = FB::Load(q), y = FB::Load(q + kBatchWidth);
  const FB z = dims == 3 ? FB::Load(q + 2 * kBatchWidth) : FB::Zero();
  x.Store(out.x);
  y.Store(out.y);
  z.Store(out.z);
  x.Store(out.gx);
  y.Store(out.gy);
  z.Store(out.gz);
}

// The spheres and group centres of any model, in its base frame.
HWY_INLINE void RobotSpheresKernel(const RobotLayout& L, const float* HWY_RESTRICT q,
                                   const SphereBatchView& out) {
  switch (L.kind) {
    case RobotKind::kArm:
      ChainSpheresKernel(*L.chain, q, out);
      return;
    case RobotKind::kMobileSphere:
      PointSpheresKernel(q, 2, out);
      return;
    case RobotKind::kFlyingSphere:
      PointSpheresKernel(q, 3, out);
      return;
  }
}

// p_W = R p_B + t as r0 x + (r1 y + (r2 z + t)), unfused, in the order of
// Mount::ToWorld.
HWY_INLINE void TransformPoints(const Pose& X_WB, const float* x, const float* y, const float* z,
                                std::size_t n, float* ox, float* oy,
                                float* oz) {  // no restrict: in place is allowed
  using FB = FloatBatch<kBatchWidth>;
  const Rotation3& R = X_WB.rotation();
  const Vector3& t = X_WB.translation();
  FB r[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = FB::Broadcast(R.r[i][j]);
  }
  const FB tx = FB::Broadcast(t.x), ty = FB::Broadcast(t.y), tz = FB::Broadcast(t.z);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t o = i * kBatchWidth;
    const FB px = FB::Load(x + o), py = FB::Load(y + o), pz = FB::Load(z + o);
    (r[0][0] * px + (r[0][1] * py + (r[0][2] * pz + tx))).Store(ox + o);
    (r[1][0] * px + (r[1][1] * py + (r[1][2] * pz + ty))).Store(oy + o);
    (r[2][0] * px + (r[2][1] * py + (r[2][2] * pz + tz))).Store(oz + o);
  }
}

// Whole-robot bounding sphere per lane, from the group bounds: centre = the
// middle of their bounding box, radius = the farthest group surface plus a
// margin for the rounding of the square root (the group bounds already hold
// their spheres with 1 mm to spare, so containment survives rounding).
inline constexpr float kLaneBoundPad = 1e-4f;

// Per lane, the box around the bounds of groups [begin, end) (begin < end)
// from their centres gx, gy, gz ([g * W + lane]), into lo[3], hi[3].
// Accumulated in named values: a first-iteration test inside the loop, or
// min/max into the output arrays, kept the box in memory (a store-to-load
// chain per group).
// (W lanes: kBatchWidth, or two batches checked in one pass.)
template <std::size_t W>
HWY_INLINE void GroupsBox(const RobotLayout& L, const float* gx, const float* gy, const float* gz,
                          std::size_t begin, std::size_t end, FloatBatch<W>* lo,
                          FloatBatch<W>* hi) {
  using FB = FloatBatch<W>;
  const FB r0 = FB::Broadcast(L.group_radius[begin]);
  const std::size_t o0 = begin * W;
  const FB x0 = FB::Load(gx + o0), y0 = FB::Load(gy + o0), z0 = FB::Load(gz + o0);
  FB lo_x = x0 - r0, lo_y = y0 - r0, lo_z = z0 - r0;
  FB hi_x = x0 + r0, hi_y = y0 + r0, hi_z = z0 + r0;
  for (std::size_t i = begin + 1; i < end; ++i) {
    const FB r = FB::Broadcast(L.group_radius[i]);
    const std::size_t o = i * W;
    const FB x = FB::Load(gx + o), y = FB::Load(gy + o), z = FB::Load(gz + o);
    lo_x = Min(lo_x, x - r);
    lo_y = Min(lo_y, y - r);
    lo_z = Min(lo_z, z - r);
    hi_x = Max(hi_x, x + r);
    hi_y = Max(hi_y, y + r);
    hi_z = Max(hi_z, z + r);
  }
  lo[0] = lo_x, lo[1] = lo_y, lo[2] = lo_z;
  hi[0] = hi_x, hi[1] = hi_y, hi[2] = hi_z;
}

// The lane bound from group centres gx, gy, gz ([g * W + lane]).
HWY_INLINE void LaneBound(const RobotLayout& L, const float* gx, const float* gy, const float* gz,
                          FloatBatch<kBatchWidth>* c, FloatBatch<kBatchWidth>* radius) {
  using FB = FloatBatch<kBatchWidth>;
  FB lo[3], hi[3];
  GroupsBox(L, gx, gy, gz, 0, L.num_groups, lo, hi);  // every model has a group
  const FB half = FB::Broadcast(0.5f);
  for (int k = 0; k < 3; ++k) c[k] = half * (lo[k] + hi[k]);
  FB rad = FB::Zero();
  for (std::size_t i = 0; i < L.num_groups; ++i) {
    const FB dx = FB::Load(gx + i * kBatchWidth) - c[0];
    const FB dy = FB::Load(gy + i * kBatchWidth) - c[1];
    const FB dz = FB::Load(gz + i * kBatchWidth) - c[2];
    const FB e = Sqrt((dx * dx + dy * dy) + dz * dz) + FB::Broadcast(L.group_radius[i]);
    rad = Max(rad, e);
  }
  *radius = rad + FB::Broadcast(kLaneBoundPad);
}

HWY_INLINE void LaneBoundKernel(const RobotLayout& L, const SphereBatchView& s) {
  FloatBatch<kBatchWidth> c[3], r;
  LaneBound(L, s.gx, s.gy, s.gz, c, &r);
  c[0].Store(s.bx);
  c[1].Store(s.by);
  c[2].Store(s.bz);
  r.Store(s.br);
}

// The world-frame spheres of a base-frame batch, mapped group by group
// when a test first needs them: Compute() maps the group centres and sets
// the lane bounds (what the robot-pair kernel culls on), Need(g) maps group
// g's spheres. The same operations per point as ToWorldKernel, so the same
// bits; groups no test reaches are never mapped. `ready` holds a flag per
// group (the caller's storage, valid for one batch).
//
//   LazyWorldSpheres w(X_WB, layout, spheres_B, &spheres_W, ready);
//   w.Compute();
//   RobotRobotCollisionKernel(layout, w, layout_b, w_b, early_exit);
class LazyWorldSpheres {
 public:
  HWY_INLINE LazyWorldSpheres(const Pose& X_WB, const RobotLayout& L, const SphereBatch& in,
                              SphereBatch* out, uint8_t* ready)
      : X_WB_(&X_WB), L_(&L), in_(&in), out_(out), v_(out->view()), ready_(ready) {}

  HWY_INLINE void Compute() {
    const SphereBatchView& v = v_;
    TransformPoints(*X_WB_, in_->gx(), in_->gy(), in_->gz(), L_->num_groups, v.gx, v.gy, v.gz);
    LaneBoundKernel(*L_, v);
    for (std::size_t g = 0; g < L_->num_groups; ++g) ready_[g] = 0;
  }

  HWY_INLINE void Need(std::size_t g) {
    if (ready_[g] != 0) return;
    ready_[g] = 1;
    const std::size_t o = L_->group_begin[g] * kBatchWidth;
    const std::size_t n = L_->group_begin[g + 1] - L_->group_begin[g];
    TransformPoints(*X_WB_, in_->x() + o, in_->y() + o, in_->z() + o, n, v_.x + o, v_.y + o,
                    v_.z + o);
  }

  const SphereBatch& batch() const { return *out_; }

 private:
  const Pose* X_WB_;
  const RobotLayout* L_;
  const SphereBatch* in_;
  SphereBatch* out_;
  SphereBatchView v_;
  uint8_t* ready_;
};

HWY_INLINE void ToWorldKernel(const Pose& X_WB, const RobotLayout& L, const SphereBatch& in,
                              const SphereBatchView& out) {
  TransformPoints(X_WB, in.x(), in.y(), in.z(), L.num_spheres, out.x, out.y, out.z);
  TransformPoints(X_WB, in.gx(), in.gy(), in.gz(), L.num_groups, out.gx, out.gy, out.gz);
  LaneBoundKernel(L, out);
}

}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
