#include "robots/point_robots.h"

#include <cmath>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"

namespace vamrmp {
namespace {

absl::StatusOr<RobotModel> Make(const char* name, RobotKind kind, float radius, const float* lower,
                                const float* upper, std::size_t dof) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    return absl::InvalidArgumentError(absl::StrCat(name, ": radius ", radius, " must be > 0"));
  }
  RobotDescription d;
  d.name = name;
  d.kind = kind;
  static const char* const kAxes[] = {"x", "y", "z"};
  for (std::size_t j = 0; j < dof; ++j) {
    d.joint_names.push_back(kAxes[j]);
    d.lower.push_back(lower[j]);
    d.upper.push_back(upper[j]);
  }
  d.spheres.push_back({0, {0, 0, 0}, radius});
  // The group bound is the sphere grown by a margin: the cull tests round
  // differently from geometry's exact sphere test (they may fuse), so a bare
  // copy of the sphere could call an exactly touching pair apart. 0.1 mm is
  // ~1000x the rounding error at the scenes' 10 m scale.
  constexpr float kBoundPad = 1e-4f;
  d.groups.push_back({"body", 0, {0, 0, 0}, radius + kBoundPad, 0, 1});
  return robot_model_internal::Factory::Make(std::move(d));
}

}  // namespace

absl::StatusOr<RobotModel> MobileSphereModel(float radius, std::array<float, 2> lower,
                                             std::array<float, 2> upper) {
  return Make("mobile_sphere", RobotKind::kMobileSphere, radius, lower.data(), upper.data(), 2);
}

absl::StatusOr<RobotModel> FlyingSphereModel(float radius, std::array<float, 3> lower,
                                             std::array<float, 3> upper) {
  return Make("flying_sphere", RobotKind::kFlyingSphere, radius, lower.data(), upper.data(), 3);
}

}  // namespace vamrmp
