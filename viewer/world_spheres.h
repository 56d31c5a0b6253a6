// A robot's collision spheres in the world frame along many configurations,
// through the batched SIMD forward kinematics (robots/kinematics.h), for
// drawing and for callers outside the collision kernels (the Python fk).
//
//   std::vector<float> p_W = WorldSphereCenters(panda, mount, path.states());
//   const float* p_WS = p_W.data() + (t * panda.num_spheres() + s) * 3;  // x, y, z
#ifndef VAMRMP_VIEWER_WORLD_SPHERES_H_
#define VAMRMP_VIEWER_WORLD_SPHERES_H_

#include <vector>

#include "absl/types/span.h"
#include "robots/mount.h"
#include "robots/robot_model.h"

namespace vamrmp {

// The centres of model's spheres, configuration-major: for configuration k
// (states[k * dof ...], checked by the caller) and sphere s, x y z at
// (k * num_spheres + s) * 3. states.size() must be a multiple of the dof.
std::vector<float> WorldSphereCenters(const RobotModel& model, const Mount& mount,
                                      absl::Span<const float> states);

}  // namespace vamrmp

#endif  // VAMRMP_VIEWER_WORLD_SPHERES_H_
