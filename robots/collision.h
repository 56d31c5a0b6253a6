// Robot collision checks on kBatchWidth configurations at once (SIMD,
// dispatched to the best target of this CPU). Each returns a lane mask: bit
// `lane` set iff that configuration (or timestep) collides. Touching counts.
//
//   vamrmp::ComputeSpheres(panda, q_soa, &spheres_B);
//   uint32_t hit = vamrmp::SelfCollisionMask(panda, spheres_B, /*early_exit=*/false) |
//                  vamrmp::EnvironmentCollisionMask(panda, spheres_B, env_B.view(), false);
//   int first = hit ? __builtin_ctz(hit) : -1;   // FindFirstConflict's lane
//
// early_exit = false gives the exact mask. early_exit = true may stop at the
// first colliding group pair: the mask is then empty iff the exact one is,
// and otherwise a non-empty subset of it (enough for "is any lane invalid?").
//
// Hierarchical culling (whole-robot bound per lane, group bounds, spheres)
// never changes a mask; see robots/collision-inl.h. Hot path: nothing is
// checked; inputs come from ComputeSpheres / SpheresToWorld of valid
// configurations and an environment already expressed in the robot's base
// frame (Environment::InFrame(mount.X_WB().Inverse())).
#ifndef VAMRMP_ROBOTS_COLLISION_H_
#define VAMRMP_ROBOTS_COLLISION_H_

#include <cstdint>

#include "geometry/environment_view.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"

namespace vamrmp {

// The model's self-collision group pairs; spheres in any one frame.
uint32_t SelfCollisionMask(const RobotModel& model, const SphereBatch& spheres,
                           bool early_exit) noexcept;

// Lanes where the spheres of some self pair p are closer than pair_pad[p]
// ([num_self_pairs], each >= 0; touching at that distance counts): a
// superset of SelfCollisionMask's, equal to it with pads of 0. For the
// certified windows of the motion checks (primitives/motion_validation.h).
uint32_t PaddedSelfCollisionMask(const RobotModel& model, const SphereBatch& spheres,
                                 const float* pair_pad, bool early_exit) noexcept;

// Spheres in the base frame vs obstacles in the base frame.
uint32_t EnvironmentCollisionMask(const RobotModel& model, const SphereBatch& spheres_B,
                                  const EnvironmentView& env_B, bool early_exit) noexcept;

// Two robots' spheres in the world frame, with their lane bounds (both from
// SpheresToWorld). Lane i of `a` is tested against lane i of `b`.
uint32_t RobotRobotCollisionMask(const RobotModel& model_a, const SphereBatch& a_W,
                                 const RobotModel& model_b, const SphereBatch& b_W,
                                 bool early_exit) noexcept;

// FK, self-collision and environment in one dispatched call (what a
// single-robot state-validity check needs): q_soa[j * kBatchWidth + lane],
// env in the base frame; `scratch` (sized for the model) receives the
// base-frame spheres. The environment is tested first (obstacles are hit
// far more often than the robot itself).
uint32_t StateCollisionMask(const RobotModel& model, const float* q_soa,
                            const EnvironmentView& env_B, bool early_exit,
                            SphereBatch* scratch) noexcept;

// Working storage of StateCollisionMaskPair, sized for a model: two
// batches for the check one batch at a time, one of 2 x kBatchWidth lanes
// for the check in one pass. Its contents after a call are unspecified.
struct StatePairScratch {
  explicit StatePairScratch(const RobotModel& model) : first(model), second(model), both(model) {}
  SphereBatch first, second;
  BasicSphereBatch<2 * kBatchWidth> both;
};

// StateCollisionMask of two batches (2 x kBatchWidth configurations; the
// second batch's lanes in bits kBatchWidth..). Where one register holds
// both batches (AVX-512 at 8 configurations per batch) and that pays
// (ComputeSpheresPairPays, robots/kinematics.h), an arm's FK and checks run
// once over all 16 lanes (robots/collision_pair.cc); elsewhere batch by
// batch. The same exact mask either way; with early_exit, as every
// kernel's: empty iff both batches are free, else a non-empty subset.
uint32_t StateCollisionMaskPair(const RobotModel& model, const float* q0_soa, const float* q1_soa,
                                const EnvironmentView& env_B, bool early_exit,
                                StatePairScratch* scratch) noexcept;

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_COLLISION_H_
