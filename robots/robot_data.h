// Where the robot descriptions shipped with VA-MRMP (third_party/robots/)
// are at run time: in the Bazel runfiles of the running binary (also when
// it is a test, a `bazel run` target, or a target of another workspace
// depending on @vamrmp), or under $VAMRMP_ROBOTS_DIR when that is set (for
// a binary copied out of Bazel's tree).
//
//   absl::StatusOr<std::string> urdf = vamrmp::RobotDataPath("panda/panda.urdf");
//   absl::StatusOr<vamrmp::RobotModel> m = vamrmp::LoadShippedRobot(files);  // paths as above
//
// A target that loads these files depends on "//third_party/robots:panda"
// (or ":ur5") as `data`; //robots:panda and //robots:ur5 do.
#ifndef VAMRMP_ROBOTS_ROBOT_DATA_H_
#define VAMRMP_ROBOTS_ROBOT_DATA_H_

#include <string>

#include "absl/status/statusor.h"
#include "robots/robot_loader.h"
#include "robots/robot_model.h"

namespace vamrmp {

// The path of third_party/robots/<relative>; NotFound (naming every place
// looked in) when the file is not there.
absl::StatusOr<std::string> RobotDataPath(const std::string& relative);

// LoadRobotModel with every file name of `files` taken relative to
// third_party/robots (through RobotDataPath).
absl::StatusOr<RobotModel> LoadShippedRobot(RobotFiles files);

// A shipped robot, loaded once by `load` (the outcome, error included, is
// kept for the life of the process).
const absl::StatusOr<RobotModel>& LoadOnce(absl::StatusOr<RobotModel> (*load)());

// LoadOnce for programs: a missing or broken data file is a broken
// installation, so it stops the program with the loader's message (which
// names the file).
const RobotModel& LoadOnceOrDie(absl::StatusOr<RobotModel> (*load)(), const char* what);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_ROBOT_DATA_H_
