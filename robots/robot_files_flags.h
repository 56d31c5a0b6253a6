// The command-line flags that name a robot's description files, shared by
// the tools that load one (//robots:sphere_coverage, //robots:spherize):
// --urdf, --srdf, --group, --base_link, --tip_link.
//
//   absl::ParseCommandLine(argc, argv);
//   vamrmp::RobotFiles f = vamrmp::RobotFilesFromFlags();  // paths as `bazel run` was typed
//   if (f.urdf.empty()) ...;  // --urdf is the caller's to require
#ifndef VAMRMP_ROBOTS_ROBOT_FILES_FLAGS_H_
#define VAMRMP_ROBOTS_ROBOT_FILES_FLAGS_H_

#include "robots/robot_loader.h"

namespace vamrmp {

// The flags' values; file names relative to the directory `bazel run` was
// typed in (io/report_writer.h's UserPath). spheres_urdf is left
// empty for the caller.
RobotFiles RobotFilesFromFlags();

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_ROBOT_FILES_FLAGS_H_
