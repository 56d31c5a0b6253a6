#include "robots/robot_files_flags.h"

#include <string>

#include "absl/flags/flag.h"
#include "io/report_writer.h"

ABSL_FLAG(std::string, urdf, "", "URDF with the collision meshes (and the kinematics)");
ABSL_FLAG(std::string, srdf, "", "SRDF (optional: disabled pairs and groups)");
ABSL_FLAG(std::string, group, "",
          "SRDF planning group (or --base_link and --tip_link; none: the whole robot)");
ABSL_FLAG(std::string, base_link, "", "base link of the chain");
ABSL_FLAG(std::string, tip_link, "", "tip link of the chain");

namespace vamrmp {

RobotFiles RobotFilesFromFlags() {
  RobotFiles f;
  f.urdf = UserPath(absl::GetFlag(FLAGS_urdf));
  f.srdf = UserPath(absl::GetFlag(FLAGS_srdf));
  f.group = absl::GetFlag(FLAGS_group);
  f.base_link = absl::GetFlag(FLAGS_base_link);
  f.tip_link = absl::GetFlag(FLAGS_tip_link);
  return f;
}

}  // namespace vamrmp
