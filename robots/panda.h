// The Franka Emika Panda (7 DOF) with our own 50-sphere model in 11 groups
// (robots/internal/panda_spheres.h documents how it was built), its scalar
// FK and end-effector pose. The batched SIMD FK is in robots/kinematics.h.
//
//   const vamrmp::RobotModel panda = vamrmp::PandaModel();
//   const auto q = vamrmp::PandaReadyConfiguration();
//   absl::StatusOr<vamrmp::Pose> X_BT = vamrmp::PandaTcpPose(q);  // TCP in the base frame
#ifndef VAMRMP_ROBOTS_PANDA_H_
#define VAMRMP_ROBOTS_PANDA_H_

#include <array>
#include <cstddef>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/pose.h"
#include "robots/internal/panda_spheres.h"
#include "robots/robot_model.h"

namespace vamrmp {

inline constexpr std::size_t kPandaDof = panda_internal::kDof;
inline constexpr std::size_t kPandaNumSpheres = panda_internal::kNumSpheres;
inline constexpr std::size_t kPandaNumGroups = panda_internal::kNumGroups;

// The manufacturer's joint limits (radians).
inline constexpr std::array<float, kPandaDof> kPandaLower = {-2.8973f, -1.7628f, -2.8973f, -3.0718f,
                                                             -2.8973f, -0.0175f, -2.8973f};
inline constexpr std::array<float, kPandaDof> kPandaUpper = {2.8973f, 1.7628f, 2.8973f, -0.0698f,
                                                             2.8973f, 3.7525f, 2.8973f};

RobotModel PandaModel();

// [0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4]: a common "home".
std::array<float, kPandaDof> PandaReadyConfiguration();

// Scalar FK in the base frame: centres of the spheres and group bounding
// spheres (radii in PandaModel()). ScalarSinCos and unfused multiply-adds:
// the same bits as the SIMD FK on every target (tested), so the "ss"
// baseline decides exactly as "vamrmp". No checks: q must hold 7 finite
// values; see PandaSpheres for the checked version.
void PandaSpheresScalar(const float* q, Vector3* spheres_B, Vector3* groups_B);

struct PandaSpheresResult {
  std::array<Vector3, kPandaNumSpheres> spheres_B;
  std::array<Vector3, kPandaNumGroups> groups_B;
};
// Checked: q must have 7 finite values within the joint limits.
absl::StatusOr<PandaSpheresResult> PandaSpheres(absl::Span<const float> q);

// Pose in the base frame of the hand frame (flange rotated -pi/4 about z,
// 0.107 m past joint 7) and of the tool centre point (0.1034 m past the hand
// frame, between the fingertips). Unchecked and checked versions.
Pose PandaHandPoseScalar(const float* q);
Pose PandaTcpPoseScalar(const float* q);
absl::StatusOr<Pose> PandaTcpPose(absl::Span<const float> q);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_PANDA_H_
