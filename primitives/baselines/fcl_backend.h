// The "fcl" baseline: FCL 0.7 on triangle meshes, one timestep at a time,
// stopping at the first collision, behind the same interface as "vamrmp".
//
//   std::unique_ptr<ValidationBackend> fcl = MakeFclBackend(team);
//
// Geometry: every arm link with spheres becomes one mesh, a geodesic
// polyhedron per sphere (sphere_hull_mesh.h, resolution 1: 80 triangles a
// sphere, at most ~4 mm outside it), as an OBBRSS BVH placed by the link's
// pose from the model's double-precision link frames (RobotModel::LinkPoses); obstacles are FCL cylinders, spheres, capsules and
// boxes in a DynamicAABBTree broad phase; mobile and flying robots are FCL
// spheres. Robot pairs are culled by the robots' AABBs, then link pairs by
// the links' AABBs, before FCL's narrow phase: a fair broad phase, so the
// baseline is not slowed by checks FCL users would not make.
//
// The mesh labels differ from the sphere model's (polyhedra are not spheres,
// and FCL meshes are surfaces: a shape wholly inside one is not reported);
// the validation experiment counts how often.
// MvOptions::order and ::packing do not apply.
#ifndef VAMRMP_PRIMITIVES_BASELINES_FCL_BACKEND_H_
#define VAMRMP_PRIMITIVES_BASELINES_FCL_BACKEND_H_

#include <memory>

#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

// Mesh resolution 0-4 (see sphere_hull_mesh.h); out-of-range values abort.
inline constexpr int kFclDefaultMeshResolution = 1;

std::unique_ptr<ValidationBackend> MakeFclBackend(std::shared_ptr<const Team> team,
                                                  int mesh_resolution = kFclDefaultMeshResolution);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_FCL_BACKEND_H_
