// The static obstacles of a scene, stored structure-of-arrays for the SIMD
// kernels, and expressible in another frame (a robot's base) once, up front.
//
//   Environment env;
//   if (absl::Status s = env.AddCylinder(post); !s.ok()) return s;
//   const Environment env_B = env.InFrame(X_WB.Inverse());  // X_BW: world into base B
//   uint32_t hits = SphereLanesVsEnvironmentBits(x_B, y_B, z_B, r, env_B.view());
//
// Obstacles are validated when added; the arrays hold them already prepared
// for the kernels (see environment_view.h), computed with the same float
// operations as the scalar tests of overlap.h, so both agree bit for bit.
#ifndef VAMRMP_GEOMETRY_ENVIRONMENT_H_
#define VAMRMP_GEOMETRY_ENVIRONMENT_H_

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "geometry/environment_view.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace vamrmp {

class Environment {
 public:
  Environment() = default;
  // Copies and moves rebuild nothing: a view() of the copy points into the
  // copy. (A view of the original stays valid only for the original.)
  Environment(const Environment&) = default;
  Environment& operator=(const Environment&) = default;
  Environment(Environment&&) = default;
  Environment& operator=(Environment&&) = default;

  // kInvalidArgument (see Validate in shapes.h) leaves the environment
  // unchanged. Obstacles are expressed in this environment's frame.
  [[nodiscard]] absl::Status AddSphere(const Sphere& sphere);
  [[nodiscard]] absl::Status AddCapsule(const Capsule& capsule);
  [[nodiscard]] absl::Status AddCylinder(const Cylinder& cylinder);
  [[nodiscard]] absl::Status AddCuboid(const Cuboid& cuboid);

  // The same obstacles expressed in frame F, given X_FW (the pose of this
  // environment's frame W in F; for a robot base B that is X_BW =
  // X_WB.Inverse()). O(size()); compute it once per robot and keep it (or
  // use EnvironmentFrameCache). X_FW must be rigid
  // (ValidateRigidPose(X_FW).ok()); otherwise the process aborts with the
  // reason — use TryInFrame to get an error instead.
  Environment InFrame(const Pose& X_FW) const;
  absl::StatusOr<Environment> TryInFrame(const Pose& X_FW) const;

  // The obstacles that overlap `region` (a ball) grown by kNearMargin, by
  // the scalar tests of overlap.h, in their order; the others are dropped.
  // For a robot's reach (RobotModel::reach()) in its base frame, the
  // dropped ones can never touch it, so every collision answer stays the
  // same. An invalid region (Validate in shapes.h) aborts with the reason,
  // like InFrame.
  static constexpr float kNearMargin = 1e-3f;  // metres: far above float rounding
  Environment Near(const Sphere& region) const;

  bool empty() const { return size() == 0; }
  std::size_t size() const {
    return num_spheres() + num_capsules() + num_cylinders() + num_cuboids();
  }
  std::size_t num_spheres() const { return spheres_.size(); }
  std::size_t num_capsules() const { return capsules_.size(); }
  std::size_t num_cylinders() const { return cylinders_.size(); }
  std::size_t num_cuboids() const { return cuboids_.size(); }

  // The obstacles as added (or as transformed by InFrame), in order.
  const std::vector<Sphere>& spheres() const { return spheres_; }
  const std::vector<Capsule>& capsules() const { return capsules_; }
  const std::vector<Cylinder>& cylinders() const { return cylinders_; }
  const std::vector<Cuboid>& cuboids() const { return cuboids_; }

  // Pointers into this environment's arrays: valid until it is modified,
  // moved from or destroyed.
  EnvironmentView view() const;

 private:
  // Adds a shape that is known to be valid.
  void PushSphere(const Sphere& s);
  void PushCapsule(const Capsule& c);
  void PushCylinder(const Cylinder& c);
  void PushCuboid(const Cuboid& c);

  // Shapes as given, for accessors and InFrame (which re-prepares them in
  // the new frame rather than transforming prepared values).
  std::vector<Sphere> spheres_;
  std::vector<Capsule> capsules_;
  std::vector<Cylinder> cylinders_;
  std::vector<Cuboid> cuboids_;

  // Structure of arrays, one vector per field (see environment_view.h).
  // The boxes of one obstacle type (ObstacleBoxes).
  struct BoxArrays {
    std::vector<float> lo[3], hi[3];
    // The box of centre m and half extents e, grown by kObstacleBoxMargin.
    void Push(const float m[3], const float e[3]);
    ObstacleBoxes view() const;
  };
  struct SphereArrays {
    std::vector<float> cx, cy, cz, radius;
    BoxArrays box;
  } sphere_soa_;
  struct CapsuleArrays {
    std::vector<float> p0x, p0y, p0z, dx, dy, dz, inv_length2, radius;
    BoxArrays box;
  } capsule_soa_;
  struct CylinderArrays {
    std::vector<float> cx, cy, cz, ux, uy, uz, half_length, radius;
    BoxArrays box;
    std::vector<uint8_t> axis;
  } cylinder_soa_;
  struct CuboidArrays {
    std::vector<float> rot[9];
    std::vector<float> tx, ty, tz, hx, hy, hz;
    BoxArrays box;
    std::vector<uint8_t> upright;
  } cuboid_soa_;
};

// The environment in the frames of several robots, each computed on first
// use and kept: a robot's base never moves during planning, so InFrame runs
// once per base pose. Not thread-safe; the references it returns stay valid
// for the cache's lifetime.
//
//   EnvironmentFrameCache cache(world);
//   const Environment& env_B = cache.InFrame(X_WB.Inverse());
class EnvironmentFrameCache {
 public:
  explicit EnvironmentFrameCache(Environment world) : world_(std::move(world)) {}

  const Environment& world() const { return world_; }
  // Looked up by the exact bits of X_FW; aborts like Environment::InFrame.
  const Environment& InFrame(const Pose& X_FW);
  // Number of frames computed so far.
  std::size_t size() const { return frames_.size(); }

 private:
  Environment world_;
  // A deque keeps references to its elements valid as it grows.
  std::deque<std::pair<Pose, Environment>> frames_;
};

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_ENVIRONMENT_H_
