// Where a robot's base stands in the world: X_WB, the pose of base frame B in
// world frame W. Floor (base z up), ceiling (hanging: base z down) or any
// rigid pose.
//
//   const vamrmp::Mount m = vamrmp::Mount::Ceiling({0, 0.6f, 1.8f}, -vamrmp::kPi / 2);
//   const vamrmp::Vector3 p_WS = m.ToWorld(p_BS);
//   vamrmp::SpheresToWorld(panda, m, spheres_B, &spheres_W);  // batched, robots/kinematics.h
#ifndef VAMRMP_ROBOTS_MOUNT_H_
#define VAMRMP_ROBOTS_MOUNT_H_

#include <cmath>
#include <cstddef>

#include "absl/status/statusor.h"
#include "geometry/pose.h"

namespace vamrmp {

class Mount {
 public:
  // The identity: base frame = world frame.
  Mount() = default;

  // Base origin at p_WB, base z = world z, base x rotated by `yaw` about z.
  static Mount Floor(const Vector3& p_WB, float yaw = 0.0f);
  // Hanging from a ceiling: base z = world -z, base x = (cos yaw, sin yaw, 0)
  // (so "facing" works as for Floor), base y = base z x base x.
  static Mount Ceiling(const Vector3& p_WB, float yaw = 0.0f);
  // Any rigid pose; the rotation must be orthonormal with determinant +1
  // (to 1e-4) and every entry finite.
  static absl::StatusOr<Mount> FromPose(const Pose& X_WB);

  const Pose& X_WB() const { return X_WB_; }

  // p_W = R_WB p_B + p_WB as r0 x + (r1 y + (r2 z + t)), unfused: the
  // bits of the batched SpheresToWorld on every target (build with
  // -ffp-contract=off, as our copts do).
  Vector3 ToWorld(const Vector3& p_B) const {
    const Rotation3& R = X_WB_.rotation();
    const Vector3& t = X_WB_.translation();
    return {R.r[0][0] * p_B.x + (R.r[0][1] * p_B.y + (R.r[0][2] * p_B.z + t.x)),
            R.r[1][0] * p_B.x + (R.r[1][1] * p_B.y + (R.r[1][2] * p_B.z + t.y)),
            R.r[2][0] * p_B.x + (R.r[2][1] * p_B.y + (R.r[2][2] * p_B.z + t.z))};
  }
  void ToWorld(const Vector3* p_B, std::size_t n, Vector3* p_W) const {
    for (std::size_t i = 0; i < n; ++i) p_W[i] = ToWorld(p_B[i]);
  }

 private:
  explicit Mount(const Pose& X_WB) : X_WB_(X_WB) {}
  Pose X_WB_;
};

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_MOUNT_H_
