#include "robots/ur5.h"

#include "robots/robot_data.h"
#include "robots/robot_loader.h"

namespace vamrmp {

absl::StatusOr<RobotModel> LoadUr5() {
  RobotFiles f;
  f.urdf = "ur5/ur5.urdf";
  f.srdf = "ur5/ur5.srdf";
  f.spheres_urdf = "ur5/ur5_spherized.urdf";
  f.group = "manipulator";
  f.name = "ur5";
  return LoadShippedRobot(f);
}

RobotModel Ur5Model() { return LoadOnceOrDie(LoadUr5, "UR5"); }

}  // namespace vamrmp
