#include "geometry/shapes.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"

namespace vamrmp {
namespace {

std::string Str(const Vector3& v) { return absl::StrCat("(", v.x, ", ", v.y, ", ", v.z, ")"); }

bool IsFinite(const Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

absl::Status CheckPoint(const char* shape, const char* field, const Vector3& p) {
  if (IsFinite(p)) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(shape, " ", field, " must be finite, got ", Str(p)));
}

// `!(r >= 0)` also rejects NaN.
absl::Status CheckRadius(const char* shape, float radius) {
  if (radius >= 0 && std::isfinite(radius)) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(shape, " radius must be finite and >= 0, got ", radius));
}

}  // namespace

absl::Status Validate(const Sphere& sphere) {
  if (absl::Status s = CheckPoint("Sphere", "center", sphere.center); !s.ok()) return s;
  return CheckRadius("Sphere", sphere.radius);
}

absl::Status Validate(const Capsule& capsule) {
  if (absl::Status s = CheckPoint("Capsule", "p0", capsule.p0); !s.ok()) return s;
  if (absl::Status s = CheckPoint("Capsule", "p1", capsule.p1); !s.ok()) return s;
  return CheckRadius("Capsule", capsule.radius);
}

absl::Status Validate(const Cylinder& cylinder) {
  if (absl::Status s = CheckPoint("Cylinder", "p0", cylinder.p0); !s.ok()) return s;
  if (absl::Status s = CheckPoint("Cylinder", "p1", cylinder.p1); !s.ok()) return s;
  if (absl::Status s = CheckRadius("Cylinder", cylinder.radius); !s.ok()) return s;
  // The squared length must not underflow either: the axis direction is
  // computed by dividing by the length.
  const float length2 = (cylinder.p1 - cylinder.p0).SquaredNorm();
  if (!(length2 > 0) || !std::isfinite(length2)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "Cylinder axis must have a finite, nonzero length (a flat cylinder has no axis "
        "direction), got p0 = ",
        Str(cylinder.p0), ", p1 = ", Str(cylinder.p1)));
  }
  return absl::OkStatus();
}

absl::Status Validate(const Cuboid& cuboid) {
  if (absl::Status s = ValidateRigidPose(cuboid.X_WC, "Cuboid X_WC"); !s.ok()) return s;
  const Vector3& h = cuboid.half_extents;
  if (!(h.x >= 0 && h.y >= 0 && h.z >= 0) || !IsFinite(h)) {
    return absl::InvalidArgumentError(
        absl::StrCat("Cuboid half_extents must be finite and >= 0, got ", Str(h)));
  }
  return absl::OkStatus();
}

absl::Status ValidateRigidPose(const Pose& pose, const char* what) {
  const Rotation3& R = pose.rotation();
  if (!IsFinite(pose.translation())) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, " translation must be finite, got ", Str(pose.translation())));
  }
  for (int i = 0; i < 3; ++i) {
    if (!IsFinite(Vector3{R.r[i][0], R.r[i][1], R.r[i][2]})) {
      return absl::InvalidArgumentError(absl::StrCat(what, " rotation row ", i,
                                                     " must be finite, got ",
                                                     Str({R.r[i][0], R.r[i][1], R.r[i][2]})));
    }
  }
  // Checked in double so the test itself adds no float rounding.
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double dot = 0;
      for (int k = 0; k < 3; ++k) dot += double{R.r[k][i]} * double{R.r[k][j]};
      worst = std::fmax(worst, std::fabs(dot - (i == j ? 1.0 : 0.0)));
    }
  }
  const Vector3 c0 = R.Column(0), c1 = R.Column(1), c2 = R.Column(2);
  const double det = double{c0.x} * (double{c1.y} * c2.z - double{c1.z} * c2.y) -
                     double{c0.y} * (double{c1.x} * c2.z - double{c1.z} * c2.x) +
                     double{c0.z} * (double{c1.x} * c2.y - double{c1.y} * c2.x);
  if (worst > kRotationTolerance || std::fabs(det - 1.0) > kRotationTolerance) {
    return absl::InvalidArgumentError(absl::StrCat(
        what, " rotation must be orthonormal with determinant +1 (within ", kRotationTolerance,
        "), got max |R^T R - I| = ", worst, " and det = ", det, "; rows ",
        Str({R.r[0][0], R.r[0][1], R.r[0][2]}), " ", Str({R.r[1][0], R.r[1][1], R.r[1][2]}), " ",
        Str({R.r[2][0], R.r[2][1], R.r[2][2]})));
  }
  return absl::OkStatus();
}

}  // namespace vamrmp
