#include "robots/panda.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "robots/robot_data.h"
#include "robots/robot_loader.h"

namespace vamrmp {
namespace {


const RobotModel& DefaultPanda() {
  static const RobotModel* const m = [] {
    absl::StatusOr<RobotModel> p = LoadPanda();
    if (!p.ok()) {
      std::fprintf(stderr, "vamrmp: cannot load the default Panda: %s\n",
                   std::string(p.status().message()).c_str());
      std::abort();
    }
    return new RobotModel(*std::move(p));
  }();
  return *m;
}

int TcpLink() {
  static const int link = DefaultPanda().description().FindLink("panda_grasptarget");
  return link;
}
}  // namespace

absl::StatusOr<RobotModel> LoadPanda(PandaSpheres spheres) {
  RobotFiles f;
  for (auto [field, name] : {std::pair<std::string*, const char*>{&f.urdf, "panda/panda.urdf"},
                             {&f.srdf, "panda/panda.srdf"},
                             {&f.spheres_urdf, spheres == PandaSpheres::kVamp59
                                                   ? "panda/panda_spherized.urdf"
                                                   : "panda/panda_50.urdf"}}) {
    absl::StatusOr<std::string> path = RobotDataPath(name);
    if (!path.ok()) return path.status();
    *field = *path;
  }
  f.group = "panda_arm";
  f.name = spheres == PandaSpheres::kVamp59 ? "panda" : "panda_50";
  return LoadRobotModel(f);
}

RobotModel PandaModel() { return DefaultPanda(); }

std::array<float, kPandaDof> PandaReadyConfiguration() {
  return {0.0f, -kPi / 4, 0.0f, -3 * kPi / 4, 0.0f, kPi / 2, kPi / 4};
}

Pose PandaTcpPoseScalar(const float* q) {
  return DefaultPanda().LinkPoses(absl::MakeConstSpan(q, kPandaDof))[TcpLink()].ToFloat();
}

absl::StatusOr<Pose> PandaTcpPose(absl::Span<const float> q) {
  absl::StatusOr<LinkPose> X = DefaultPanda().LinkPoseChecked(q, "panda_grasptarget");
  if (!X.ok()) return X.status();
  return X->ToFloat();
}

}  // namespace vamrmp
