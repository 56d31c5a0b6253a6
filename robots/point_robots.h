// Single-sphere robots: a mobile disc robot in the plane (q = (x, y), sphere
// centre (x, y, 0)) and a flying sphere (q = (x, y, z)). The radius and the
// C-space bounds are parameters; one sphere, one group (bounded by the sphere
// plus 0.1 mm), no self-collision.
//
//   absl::StatusOr<vamrmp::RobotModel> disc = vamrmp::MobileSphereModel(0.25f);
//   absl::StatusOr<vamrmp::RobotModel> ball =
//       vamrmp::FlyingSphereModel(0.06f, {-2, -0.35f, 0.2f}, {2, 0.35f, 1.0f});
#ifndef VAMRMP_ROBOTS_POINT_ROBOTS_H_
#define VAMRMP_ROBOTS_POINT_ROBOTS_H_

#include <array>

#include "absl/status/statusor.h"
#include "robots/robot_model.h"

namespace vamrmp {

// Defaults: the Mobile Cross bounds [-5, 5]^2 (geometry/scene_layouts.h).
absl::StatusOr<RobotModel> MobileSphereModel(float radius,
                                             std::array<float, 2> lower = {-5.0f, -5.0f},
                                             std::array<float, 2> upper = {5.0f, 5.0f});

// Defaults: the Heterogeneous scenario's flying-sphere box.
absl::StatusOr<RobotModel> FlyingSphereModel(float radius,
                                             std::array<float, 3> lower = {-2.0f, -0.35f, 0.2f},
                                             std::array<float, 3> upper = {2.0f, 0.35f, 1.0f});

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_POINT_ROBOTS_H_
