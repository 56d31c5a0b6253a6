// The Universal Robots UR5 with a Robotiq 85 gripper and an FT300 sensor
// (MotionBenchMaker's, from VAMP's resources), loaded from
// third_party/robots/ur5: ur5.urdf, ur5_spherized.urdf, ur5.srdf; planning
// group "manipulator" (base_link -> ee_link, 6 joints). The model's base
// frame is base_link (the URDF's offset_link above it, a table top, is
// left out: where the robot stands is its Mount).
//
//   absl::StatusOr<vamrmp::RobotModel> ur5 = vamrmp::LoadUr5();
//   const vamrmp::RobotModel ur5 = vamrmp::Ur5Model();  // loaded once; aborts if broken
#ifndef VAMRMP_ROBOTS_UR5_H_
#define VAMRMP_ROBOTS_UR5_H_

#include "absl/status/statusor.h"
#include "robots/robot_model.h"

namespace vamrmp {

absl::StatusOr<RobotModel> LoadUr5();
RobotModel Ur5Model();

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_UR5_H_
