#include "robots/ur5.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "robots/robot_data.h"
#include "robots/robot_loader.h"

namespace vamrmp {

absl::StatusOr<RobotModel> LoadUr5() {
  RobotFiles f;
  for (auto [field, name] : {std::pair<std::string*, const char*>{&f.urdf, "ur5/ur5.urdf"},
                             {&f.srdf, "ur5/ur5.srdf"},
                             {&f.spheres_urdf, "ur5/ur5_spherized.urdf"}}) {
    absl::StatusOr<std::string> path = RobotDataPath(name);
    if (!path.ok()) return path.status();
    *field = *path;
  }
  f.group = "manipulator";
  f.name = "ur5";
  return LoadRobotModel(f);
}

RobotModel Ur5Model() {
  static const RobotModel* const m = [] {
    absl::StatusOr<RobotModel> r = LoadUr5();
    if (!r.ok()) {
      std::fprintf(stderr, "vamrmp: cannot load the UR5: %s\n",
                   std::string(r.status().message()).c_str());
      std::abort();
    }
    return new RobotModel(*std::move(r));
  }();
  return *m;
}

}  // namespace vamrmp
