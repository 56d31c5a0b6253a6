// Scalar references of the robots/ SIMD kernels, one lane at a time: what the
// tests compare the kernels against bit for bit, and the scalar baselines of
// robots_benchmark (this library is built with the auto-vectoriser off).
//
//   vamrmp::reference::PandaSpheresBatch(q_soa, /*fused=*/false, &spheres);
//   uint32_t hits = vamrmp::reference::SelfCollision(panda, spheres);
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

// Panda FK of one configuration from given cosines and sines of its joints
// (e.g. the values a SIMD target's Sin/Cos produced), base frame.
void PandaSpheresFromSinCos(const float* c, const float* s, bool fused, Vector3* spheres_B,
                            Vector3* groups_B);

// Panda FK of kBatchWidth configurations q_soa[j * kBatchWidth + lane] with
// std::sin / std::cos, lane by lane.
void PandaSpheresBatch(const float* q_soa, bool fused, SphereBatch* out);
// The same from cos/sin in structure-of-arrays form (c_soa[j * W + lane]).
void PandaSpheresBatchFromSinCos(const float* c_soa, const float* s_soa, bool fused,
                                 SphereBatch* out);

// Single-sphere robots (mobile: z = 0).
void PointSpheresBatch(const RobotModel& model, const float* q_soa, SphereBatch* out);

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
