// What the vamrmp backend's kernels read about a team, and their scratch
// buffers, allocated once per backend so no call allocates.
#ifndef VAMRMP_PRIMITIVES_INTERNAL_MV_CONTEXT_H_
#define VAMRMP_PRIMITIVES_INTERNAL_MV_CONTEXT_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/environment_view.h"
#include "geometry/pose.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"

namespace vamrmp {
namespace primitives_internal {

struct RobotRuntime {
  RobotKind kind;
  int dof;
  Pose X_WB;
  const RobotLayout* layout;
  EnvironmentView env_B;  // the team's obstacles in this robot's base frame
  SphereBatch* local;     // FK output, base frame
  SphereBatch* world;     // the same spheres in the world frame
};

struct MvContext {
  explicit MvContext(const Team& team);

  std::vector<RobotRuntime> robots;
  std::vector<std::unique_ptr<SphereBatch>> storage;
  std::vector<float> q_soa;  // one robot's batch of configurations, SoA
  // Per robot, for the batch being checked.
  std::vector<char> local_ready, world_ready;
  // Per robot and group: its world-frame spheres are mapped for this batch
  // (valid while world_ready).
  std::vector<std::vector<uint8_t>> world_group_ready;
  // Per robot, for the call: its states come from path[i] (from timestep
  // t_offset[i]) or, when motion_a[i] is set, from the straight motion
  // motion_a[i] -> motion_b[i] over motion_timesteps (generated per batch).
  std::vector<const RobotPath*> path;
  std::vector<std::size_t> t_offset;
  std::vector<const float*> motion_a, motion_b;
  int motion_timesteps = 0;
};

}  // namespace primitives_internal
}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_INTERNAL_MV_CONTEXT_H_
