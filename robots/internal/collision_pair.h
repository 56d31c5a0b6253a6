// The one-pass check of two batches behind StateCollisionMaskPair
// (robots/collision.h), in robots/collision_pair.cc.
#ifndef VAMRMP_ROBOTS_INTERNAL_COLLISION_PAIR_H_
#define VAMRMP_ROBOTS_INTERNAL_COLLISION_PAIR_H_

#include <cstdint>

#include "geometry/environment_view.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"
#include "simd/width.h"

namespace vamrmp::robots_internal {

// FK, environment and self-collision of batches q0 and q1 in one pass of
// 2 x kBatchWidth lanes, the CPU's best target permitting (AVX-512 at 8
// configurations per batch; an arm): the mask (q1's lanes in bits
// kBatchWidth..) into *mask, the spheres into *both, and true. False, and
// nothing done, where the target or the robot cannot.
bool StateCollisionMaskOnePass(const RobotLayout& layout, const float* q0_soa, const float* q1_soa,
                               const EnvironmentView& env_B, bool early_exit,
                               BasicSphereBatch<2 * kBatchWidth>* both, uint32_t* mask) noexcept;

}  // namespace vamrmp::robots_internal

#endif  // VAMRMP_ROBOTS_INTERNAL_COLLISION_PAIR_H_
