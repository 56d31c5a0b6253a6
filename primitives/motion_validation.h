// The "vamrmp" backend: MotionValidation (Alg. 1) and FindFirstConflict
// (Alg. 2) of the paper on SIMD batches of kBatchWidth timesteps, with every
// variant the planners need. Dispatched at run time to the best SIMD target.
//
//   std::unique_ptr<ValidationBackend> mv = MakeVamrmpBackend(team);
//   MvOptions options;                       // combined, rake, early termination
//   absl::StatusOr<bool> ok = mv->MotionValidation(paths, options, &effort);
//   absl::StatusOr<bool> edge = mv->MotionValidation(q_a, q_b, options);  // from endpoints
//
// What it does per batch (rake: timesteps b, b + B, ..., spread over the whole
// motion; linear: consecutive): every robot's batched FK in its base frame,
// robot-obstacle and self checks there against the environment the Team
// pre-expressed in that frame, then the spheres mapped to the world frame
// once per robot and batch and reused by all of that robot's pairs. From
// endpoints, each batch's configurations are interpolated in SIMD before its
// FK, so a motion that fails early never has its later states computed. The
// answers are those of a brute-force check of every relation at every
// timestep, bit for bit, and identical to the "ss" backend's (tested).
//
// Certified windows: early-terminating combined rake MV (what planners ask,
// of paths and from endpoints), the prioritized MV and one robot's motion
// (RobotMotionValid) check a window of timesteps (7 for one robot, 9 for a
// team) by one check of its middle with the spheres grown by how far they
// can move within it, where that check is clear, and timestep by timestep
// only near an obstacle, the robot itself or another robot. The same
// answers; fewer states checked (the effort says how many). FFC and the
// other variants check every timestep, as Alg. 1 and 2 do.
#ifndef VAMRMP_PRIMITIVES_MOTION_VALIDATION_H_
#define VAMRMP_PRIMITIVES_MOTION_VALIDATION_H_

#include <memory>

#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

std::unique_ptr<ValidationBackend> MakeVamrmpBackend(std::shared_ptr<const Team> team);

// Certified windows on (the default) or off (every timestep checked, as a
// path), for every vamrmp backend of the process: for A/B benchmarks and
// tests; the answers are the same either way. Set it before the calls it
// governs.
void SetCertifiedWindows(bool on);
bool CertifiedWindows();

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_MOTION_VALIDATION_H_
