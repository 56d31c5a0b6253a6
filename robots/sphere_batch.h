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
#include <vector>

#include "geometry/pose.h"
#include "geometry/sphere_set.h"
#include "robots/robot_model.h"
#include "simd/width.h"

namespace vamrmp {

// Writable pointers into a SphereBatch, for the kernels.
struct SphereBatchView {
  float* x;  // [s * kBatchWidth + lane], sphere centres
  float* y;
  float* z;
  float* gx;  // [g * kBatchWidth + lane], group bounding-sphere centres
  float* gy;
  float* gz;
  // Whole-robot bounding sphere per lane (centre and radius), filled by
  // SpheresToWorld for robot-vs-robot culling; unset after FK alone.
  float* bx;  // [lane]
  float* by;
  float* bz;
  float* br;
};

class SphereBatch {
 public:
  SphereBatch(std::size_t num_spheres, std::size_t num_groups);
  explicit SphereBatch(const RobotModel& model)
      : SphereBatch(model.num_spheres(), model.num_groups()) {}

  std::size_t num_spheres() const { return num_spheres_; }
  std::size_t num_groups() const { return num_groups_; }

  SphereBatchView view();
  // Storage: for x, then y, then z, the spheres' rows followed by the
  // groups' (so every point's y is one stride after its x: the FK stores
  // through one offset per point), then the lane bounds.
  std::size_t coordinate_stride() const { return (num_spheres_ + num_groups_) * kBatchWidth; }
  const float* x() const { return data_.data(); }
  const float* y() const { return x() + coordinate_stride(); }
  const float* z() const { return y() + coordinate_stride(); }
  const float* gx() const { return x() + num_spheres_ * kBatchWidth; }
  const float* gy() const { return y() + num_spheres_ * kBatchWidth; }
  const float* gz() const { return z() + num_spheres_ * kBatchWidth; }
  const float* bx() const { return z() + coordinate_stride(); }
  const float* by() const { return bx() + kBatchWidth; }
  const float* bz() const { return by() + kBatchWidth; }
  const float* br() const { return bz() + kBatchWidth; }

  Vector3 sphere(std::size_t s, std::size_t lane) const {
    const std::size_t i = s * kBatchWidth + lane;
    return {x()[i], y()[i], z()[i]};
  }
  Vector3 group(std::size_t g, std::size_t lane) const {
    const std::size_t i = g * kBatchWidth + lane;
    return {gx()[i], gy()[i], gz()[i]};
  }
  // Spheres [begin, end) in geometry's batched sphere-set form.
  SphereSetLanes Spheres(const RobotLayout& layout, std::size_t begin, std::size_t end) const {
    const std::size_t o = begin * kBatchWidth;
    return {x() + o, y() + o, z() + o, layout.sphere_radius + begin, end - begin};
  }

 private:
  std::size_t num_spheres_, num_groups_;
  std::vector<float> data_;
};

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_SPHERE_BATCH_H_
