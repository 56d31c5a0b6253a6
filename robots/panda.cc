#include "robots/panda.h"

#include "robots/robot_data.h"
#include "robots/robot_loader.h"

namespace vamrmp {
namespace {

absl::StatusOr<RobotModel> LoadDefaultPanda() { return LoadPanda(); }
const RobotModel& DefaultPanda() { return LoadOnceOrDie(LoadDefaultPanda, "default Panda"); }

int TcpLink() {
  static const int link = DefaultPanda().description().FindLink("panda_grasptarget");
  return link;
}
}  // namespace

absl::StatusOr<RobotModel> LoadPanda(PandaSpheres spheres, int max_group_spheres) {
  RobotFiles f;
  f.max_group_spheres = max_group_spheres;
  f.urdf = "panda/panda.urdf";
  f.srdf = "panda/panda.srdf";
  f.spheres_urdf =
      spheres == PandaSpheres::kVamp59 ? "panda/panda_spherized.urdf" : "panda/panda_50.urdf";
  f.group = "panda_arm";
  f.name = spheres == PandaSpheres::kVamp59 ? "panda" : "panda_50";
  return LoadShippedRobot(f);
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
