// The scalar twin of the batched FK (robots/kinematics.h): the spheres and
// group centres of any model (arm, mobile disc, flying sphere) for one
// configuration, in the base frame, with the same bits as a lane of
// ComputeSpheres on every SIMD target (tested). The "ss" baseline and the
// brute-force oracles use it, so they decide exactly as the kernels do.
//
//   std::vector<vamrmp::Vector3> s(model.num_spheres()), g(model.num_groups());
//   vamrmp::RobotSpheresScalar(model, q.data(), s.data(), g.data());
//   vamrmp::RobotSpheresBatchScalar(model, q_soa, &batch);   // lane by lane
//
// Unchecked: q must be a valid configuration (RobotModel::CheckConfiguration).
#ifndef VAMRMP_ROBOTS_SCALAR_KINEMATICS_H_
#define VAMRMP_ROBOTS_SCALAR_KINEMATICS_H_

#include "geometry/pose.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"

namespace vamrmp {

// spheres_B[num_spheres()], groups_B[num_groups()]; either may be null.
void RobotSpheresScalar(const RobotModel& model, const float* q, Vector3* spheres_B,
                        Vector3* groups_B) noexcept;

// kBatchWidth configurations q_soa[j * kBatchWidth + lane], one at a time
// (the benchmarks' scalar baseline); the lane bound is left unset.
void RobotSpheresBatchScalar(const RobotModel& model, const float* q_soa,
                             SphereBatch* out) noexcept;

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_SCALAR_KINEMATICS_H_
