#include "robots/panda.h"

#include "absl/strings/str_cat.h"
#include "robots/robot_data.h"
#include "robots/robot_loader.h"

namespace vamrmp {
namespace {

absl::StatusOr<RobotModel> LoadDefaultPanda() { return LoadPanda(); }
absl::StatusOr<RobotModel> LoadOwn50Panda() { return LoadPanda(PandaSpheres::kOwn50); }
absl::StatusOr<RobotModel> LoadCoveringPanda() { return LoadPanda(PandaSpheres::kCovering); }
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
  switch (spheres) {
    case PandaSpheres::kVamp59:
      f.spheres_urdf = "panda/panda_spherized.urdf";
      f.name = "panda";
      break;
    case PandaSpheres::kOwn50:
      f.spheres_urdf = "panda/panda_50.urdf";
      f.name = "panda_50";
      break;
    case PandaSpheres::kCovering:
      f.spheres_urdf = "panda/panda_covering.urdf";
      f.name = "panda_covering";
      break;
  }
  f.group = "panda_arm";
  return LoadShippedRobot(f);
}

RobotModel PandaModel() { return DefaultPanda(); }

RobotModel PandaModelWithSpheres(PandaSpheres spheres) {
  switch (spheres) {
    case PandaSpheres::kOwn50:
      return LoadOnceOrDie(LoadOwn50Panda, "50-sphere Panda");
    case PandaSpheres::kCovering:
      return LoadOnceOrDie(LoadCoveringPanda, "covering Panda");
    case PandaSpheres::kVamp59:
      break;
  }
  return DefaultPanda();
}

absl::StatusOr<RobotModel> PandaModelOrError(PandaSpheres spheres) {
  switch (spheres) {
    case PandaSpheres::kOwn50:
      return LoadOnce(LoadOwn50Panda);
    case PandaSpheres::kCovering:
      return LoadOnce(LoadCoveringPanda);
    case PandaSpheres::kVamp59:
      break;
  }
  return LoadOnce(LoadDefaultPanda);
}

absl::StatusOr<PandaSpheres> ParsePandaSpheres(const std::string& name) {
  for (const PandaSpheres s : {PandaSpheres::kVamp59, PandaSpheres::kOwn50, PandaSpheres::kCovering}) {
    if (name == PandaSpheresName(s)) return s;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown Panda sphere model '", name, "' (known: vamp59, own50, covering)"));
}

const char* PandaSpheresName(PandaSpheres spheres) {
  switch (spheres) {
    case PandaSpheres::kOwn50:
      return "own50";
    case PandaSpheres::kCovering:
      return "covering";
    case PandaSpheres::kVamp59:
      break;
  }
  return "vamp59";
}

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
