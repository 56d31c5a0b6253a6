// The Franka Emika Panda (7 DOF), loaded from the descriptions shipped in
// third_party/robots/panda: panda.urdf (kinematics, limits, Franka's
// collision meshes), panda.srdf (disabled pairs; planning group panda_arm,
// panda_link0 -> panda_link8) and a sphere model: by default VAMP's 59
// spheres (panda_spherized.urdf, the model the paper used), the 50 spheres
// VA-MRMP used before (panda_50.urdf), or the covering model built from
// Franka's meshes by //robots:spherize (panda_covering.urdf: no mesh surface
// point more than 1 mm outside its spheres), for paths that hold as meshes.
//
//   const vamrmp::RobotModel panda = vamrmp::PandaModel();   // the default
//   absl::StatusOr<vamrmp::RobotModel> own = vamrmp::LoadPanda(vamrmp::PandaSpheres::kOwn50);
//   absl::StatusOr<vamrmp::Pose> X_BT = vamrmp::PandaTcpPose(q);  // TCP in the base frame
#ifndef VAMRMP_ROBOTS_PANDA_H_
#define VAMRMP_ROBOTS_PANDA_H_

#include <array>
#include <cstddef>
#include <string>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/pose.h"
#include "robots/robot_loader.h"
#include "robots/robot_model.h"

namespace vamrmp {

inline constexpr std::size_t kPandaDof = 7;

enum class PandaSpheres { kVamp59, kOwn50, kCovering };

// max_group_spheres: see RobotFiles (robots/robot_loader.h).
absl::StatusOr<RobotModel> LoadPanda(PandaSpheres spheres = PandaSpheres::kVamp59,
                                     int max_group_spheres = kDefaultMaxGroupSpheres);

// LoadPanda() with the default spheres, loaded once. A missing or broken
// data file is a broken installation: it stops the program with the
// loader's message (which names the file).
RobotModel PandaModel();
// The same for any sphere model (loaded once per model).
RobotModel PandaModelWithSpheres(PandaSpheres spheres);
// The same once-loaded model, or the loader's error (naming the file) for a
// caller that must not stop the program (the Python module).
absl::StatusOr<RobotModel> PandaModelOrError(PandaSpheres spheres = PandaSpheres::kVamp59);

// The sphere models by name, for flags: "vamp59", "own50", "covering"
// (kInvalidArgument naming the value and the names otherwise).
absl::StatusOr<PandaSpheres> ParsePandaSpheres(const std::string& name);
const char* PandaSpheresName(PandaSpheres spheres);

// [0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4]: a common "home" (the SRDF's "ready").
std::array<float, kPandaDof> PandaReadyConfiguration();

// Pose in the base frame of the tool centre point (URDF link
// panda_grasptarget, 0.105 m past the hand frame, between the fingertips).
// Unchecked (q: 7 finite values) and checked versions.
Pose PandaTcpPoseScalar(const float* q);
absl::StatusOr<Pose> PandaTcpPose(absl::Span<const float> q);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_PANDA_H_
