// Sphere centres of one robot in kBatchWidth configurations, structure of
// arrays, in one frame (the robot's base frame after FK, the world frame after
// SpheresToWorld). Allocated once per robot and reused: no per-state heap.
//
//   vamrmp::SphereBatch spheres(panda);           // sized for the model
//   vamrmp::ComputeSpheres(panda, q_soa, &spheres);  // robots/kinematics.h
//   float x = spheres.x()[s * vamrmp::kBatchWidth + lane];
#ifndef VAMRMP_ROBOTS_SPHERE_BATCH_H_
#define VAMRMP_ROBOTS_SPHERE_BATCH_H_

#include <cstddef>
#include <new>
#include <vector>

#include "geometry/pose.h"
#include "geometry/sphere_set.h"
#include "robots/robot_model.h"
#include "simd/width.h"

namespace vamrmp {

// Writable pointers into a SphereBatch, for the kernels.
struct SphereBatchView {
  float* x;  // [s * W + lane], sphere centres (W = kBatchWidth but in
             // BasicSphereBatch<2 * kBatchWidth>)
  float* y;
  float* z;
  float* gx;  // [g * W + lane], group bounding-sphere centres
  float* gy;
  float* gz;
  // Whole-robot bounding sphere per lane (centre and radius), filled by
  // SpheresToWorld for robot-vs-robot culling; unset after FK alone.
  float* bx;  // [lane]
  float* by;
  float* bz;
  float* br;
};

namespace sphere_batch_internal {
// Storage on 64-byte boundaries: every row of W floats then starts at a
// multiple of 32 (W = 8) or 64 bytes (W = 16), so no vector load or store
// of a row splits across two cache lines (a malloc'ed vector is only
// 16-byte aligned).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}  // NOLINT: as std::allocator
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlignment); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const CacheLineAllocator<U>&) const {
    return false;
  }
};
}  // namespace sphere_batch_internal

// W = kBatchWidth everywhere but in the one-pass check of two batches
// (robots/collision_pair.cc), whose batch holds 2 x kBatchWidth lanes.
template <std::size_t W>
class BasicSphereBatch {
 public:
  static constexpr std::size_t kWidth = W;

  BasicSphereBatch(std::size_t num_spheres, std::size_t num_groups)
      : num_spheres_(num_spheres),
        num_groups_(num_groups),
        data_((3 * num_spheres + 3 * num_groups + 4) * W, 0.0f) {}
  explicit BasicSphereBatch(const RobotModel& model)
      : BasicSphereBatch(model.num_spheres(), model.num_groups()) {}

  std::size_t num_spheres() const { return num_spheres_; }
  std::size_t num_groups() const { return num_groups_; }

  SphereBatchView view() {
    float* p = data_.data();
    const std::size_t s = num_spheres_ * W, c = coordinate_stride();
    return {p,
            p + c,
            p + 2 * c,
            p + s,
            p + c + s,
            p + 2 * c + s,
            p + 3 * c,
            p + 3 * c + W,
            p + 3 * c + 2 * W,
            p + 3 * c + 3 * W};
  }
  // Storage: for x, then y, then z, the spheres' rows followed by the
  // groups' (so every point's y is one stride after its x: the FK stores
  // through one offset per point), then the lane bounds.
  std::size_t coordinate_stride() const { return (num_spheres_ + num_groups_) * W; }
  const float* x() const { return data_.data(); }
  const float* y() const { return x() + coordinate_stride(); }
  const float* z() const { return y() + coordinate_stride(); }
  const float* gx() const { return x() + num_spheres_ * W; }
  const float* gy() const { return y() + num_spheres_ * W; }
  const float* gz() const { return z() + num_spheres_ * W; }
  const float* bx() const { return z() + coordinate_stride(); }
  const float* by() const { return bx() + W; }
  const float* bz() const { return by() + W; }
  const float* br() const { return bz() + W; }

  Vector3 sphere(std::size_t s, std::size_t lane) const {
    const std::size_t i = s * W + lane;
    return {x()[i], y()[i], z()[i]};
  }
  Vector3 group(std::size_t g, std::size_t lane) const {
    const std::size_t i = g * W + lane;
    return {gx()[i], gy()[i], gz()[i]};
  }
  // Spheres [begin, end) in geometry's batched sphere-set form (W lanes).
  SphereSetLanes Spheres(const RobotLayout& layout, std::size_t begin, std::size_t end) const {
    const std::size_t o = begin * W;
    return {x() + o, y() + o, z() + o, layout.sphere_radius + begin, end - begin};
  }

 private:
  std::size_t num_spheres_, num_groups_;
  std::vector<float, sphere_batch_internal::CacheLineAllocator<float>> data_;
};

using SphereBatch = BasicSphereBatch<kBatchWidth>;

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_SPHERE_BATCH_H_
