#include "robots/mount.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace vamrmp {

Mount Mount::Floor(const Vector3& p_WB, float yaw) {
  return Mount(Pose(Rotation3::RotZ(yaw), p_WB));
}

Mount Mount::Ceiling(const Vector3& p_WB, float yaw) {
  return Mount(Pose(Rotation3::RotZ(yaw) * Rotation3::HalfTurnX(), p_WB));
}

absl::StatusOr<Mount> Mount::FromPose(const Pose& X_WB) {
  const Rotation3& R = X_WB.rotation();
  const Vector3& p = X_WB.translation();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (!std::isfinite(R.r[i][j])) {
        return absl::InvalidArgumentError(
            absl::StrCat("mount rotation entry (", i, ", ", j, ") is ", R.r[i][j]));
      }
    }
  }
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    return absl::InvalidArgumentError(
        absl::StrCat("mount translation (", p.x, ", ", p.y, ", ", p.z, ") is not finite"));
  }
  constexpr float kTol = 1e-4f;  // float rotations built from RPY are ~1e-7 off
  const Rotation3 RtR = R.Transpose() * R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const float e = RtR.r[i][j] - (i == j ? 1.0f : 0.0f);
      if (std::fabs(e) > kTol) {
        return absl::InvalidArgumentError(absl::StrCat(
            "mount rotation is not orthonormal: (R^T R)(", i, ", ", j, ") = ", RtR.r[i][j]));
      }
    }
  }
  const float det = R.Column(0).Cross(R.Column(1)).Dot(R.Column(2));
  if (std::fabs(det - 1.0f) > kTol) {
    return absl::InvalidArgumentError(
        absl::StrCat("mount rotation has determinant ", det, " (a reflection?)"));
  }
  return Mount(X_WB);
}

}  // namespace vamrmp
