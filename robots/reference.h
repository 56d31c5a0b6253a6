// Scalar references of the robots/ SIMD kernels, one lane at a time: what the
// tests compare the kernels against bit for bit, and the scalar baselines of
// robots_benchmark (this library is built with the auto-vectoriser off).
//
//   vamrmp::reference::SpheresToWorld(panda, mount, spheres_B, /*fused=*/false, &spheres_W);
//   uint32_t hits = vamrmp::reference::SelfCollision(panda, spheres_B);
//
// `fused` selects whether MulAdd rounds once (std::fma; what AVX2 and
// AVX-512 do) or twice (a multiply, then an add; SSE4 and the portable
// targets). A test passes its target's HWY_NATIVE_FMA.
#ifndef VAMRMP_ROBOTS_REFERENCE_H_
#define VAMRMP_ROBOTS_REFERENCE_H_

#include <cstdint>

#include "geometry/environment_view.h"
#include "geometry/pose.h"
#include "robots/mount.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"

namespace vamrmp {
namespace reference {

// FK itself has its scalar twin in robots/scalar_kinematics.h.

// SpheresToWorld, lane by lane, including the whole-robot bounding sphere.
void SpheresToWorld(const RobotModel& model, const Mount& mount, const SphereBatch& in, bool fused,
                    SphereBatch* out);

// ---- Collision: lane masks as in robots/collision.h ------------------------
// Brute force: every sphere pair / every sphere against every obstacle, no
// bounds at all (the oracle that culling must reproduce).
uint32_t SelfCollisionBruteForce(const RobotModel& model, const SphereBatch& spheres);
uint32_t EnvironmentCollisionBruteForce(const RobotModel& model, const SphereBatch& spheres_B,
                                        const EnvironmentView& env_B);
uint32_t RobotRobotCollisionBruteForce(const RobotModel& model_a, const SphereBatch& a_W,
                                       const RobotModel& model_b, const SphereBatch& b_W);

// The same culling as the SIMD kernels, one lane at a time, stopping each
// lane at its first hit (exact masks): the benchmarks' scalar baseline.
uint32_t SelfCollision(const RobotModel& model, const SphereBatch& spheres);
uint32_t EnvironmentCollision(const RobotModel& model, const SphereBatch& spheres_B,
                              const EnvironmentView& env_B);
uint32_t RobotRobotCollision(const RobotModel& model_a, const SphereBatch& a_W,
                             const RobotModel& model_b, const SphereBatch& b_W);

}  // namespace reference
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_REFERENCE_H_
