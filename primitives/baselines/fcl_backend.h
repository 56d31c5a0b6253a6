// The "fcl" baseline: FCL 0.7 on triangle meshes, one timestep at a time,
// stopping at the first collision, behind the same interface as "vamrmp".
//
//   absl::StatusOr<std::unique_ptr<ValidationBackend>> fcl = MakeFclBackend(team);
//   if (!fcl.ok()) return fcl.status();  // e.g. a mesh file that fails to load
//   bool valid = *(*fcl)->MotionValidation(paths);
//
// Geometry (fcl_robot.h): an arm's links are the collision meshes of its
// URDF (the Panda: Franka's meshes, as the paper's FCL baseline), as OBBRSS
// BVHs placed by the model's double-precision link FK; mobile and flying
// robots are FCL spheres; obstacles are FCL cylinders, spheres, capsules
// and boxes in a DynamicAABBTree broad phase. Robot pairs are culled by the
// robots' AABBs, then by the parts' AABBs, before FCL's narrow phase: a fair
// broad phase, so the baseline is not slowed by checks FCL users would not
// make. Each model's meshes are loaded and built once per backend.
//
// The mesh labels differ from the sphere model's (the spheres only
// approximate the meshes, and FCL meshes are surfaces: a shape wholly
// inside one is not reported); //experiments:fcl_label_agreement counts how
// often. MvOptions::order and ::packing do not apply.
#ifndef VAMRMP_PRIMITIVES_BASELINES_FCL_BACKEND_H_
#define VAMRMP_PRIMITIVES_BASELINES_FCL_BACKEND_H_

#include <memory>

#include "absl/status/statusor.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

// Errors: no team; a model's mesh that fails to load (the message names the
// model, the link and the file).
absl::StatusOr<std::unique_ptr<ValidationBackend>> MakeFclBackend(std::shared_ptr<const Team> team);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_FCL_BACKEND_H_
