// What the vamrmp backend's kernels read about a team, and their scratch
// buffers, allocated once per backend so no call allocates (but the first
// that asks for a one-pass batch: OnePassBatch).
#ifndef VAMRMP_PRIMITIVES_INTERNAL_MV_CONTEXT_H_
#define VAMRMP_PRIMITIVES_INTERNAL_MV_CONTEXT_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "geometry/environment_view.h"
#include "geometry/pose.h"
#include "primitives/packing.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"
#include "simd/width.h"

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
  SphereBatch* next;      // the next batch's FK, when computed with this one's
  // Whether this robot's FK pairs consecutive batches: where the pair costs
  // less than two (ComputeSpheresPairPays, asked once, when the backend is
  // made).
  bool pair_fk;
};

struct MvContext {
  explicit MvContext(const Team& team);

  std::vector<RobotRuntime> robots;
  std::vector<std::unique_ptr<SphereBatch>> storage;
  std::vector<float> q_soa, q_soa_next;  // one robot's batch of configurations, SoA
  // Per robot, for the batch being checked.
  std::vector<char> local_ready, world_ready;
  // Calls are numbered (BatchWork); robot i's `next` spheres belong to the
  // timesteps next_timesteps[i] of call next_call[i] (0: none), and are
  // used by the first later batch of that call with those timesteps.
  uint64_t call_serial = 0;
  std::vector<uint64_t> next_call;
  std::vector<BatchTimesteps> next_timesteps;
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
  // Certified windows (motion_validation.cc), per window size (kFine:
  // windows whose other timesteps are checked exactly; kCoarse: windows of
  // three fine ones, which one robot's long straight motions check first)
  // and robot: its layout with every sphere and group bound grown by how
  // far it can move within such a window, and each self pair's relative
  // reach.
  enum WindowLevel { kFine = 0, kCoarse = 1 };
  struct WindowGrowth {
    std::vector<RobotLayout> grown;
    std::vector<std::vector<float>> sphere_radius, group_radius, pair_pad;
  };
  WindowGrowth growth[2];
  // Per robot, the growth coefficients of its groups and then its self
  // pairs (RobotLayout::group_motion, pair_motion), transposed for Grow:
  // joint j's are motion_t[i][j * width + item], the items padded to whole
  // batches with zeros (width = motion_t[i].size() / dof); and Grow's
  // output, per item.
  std::vector<std::vector<float>> motion_t;
  std::vector<float> item_growth;
  // The relations a call checks, in the order it checks them: {i, i} is
  // robot i against the environment and itself, {i, j} (i < j) a robot
  // pair; the robots they involve; how far apart a window's timesteps are
  // per robot and joint.
  std::vector<std::pair<std::size_t, std::size_t>> window_relations;
  std::vector<std::size_t> window_robots;
  // Per relation: the lanes its grown check left open (window_open: of the
  // raked windows' batch; fine_open: of a batch of fine windows), the fine
  // windows' lanes that check it (fine_lanes: their coarse window left it
  // open), and whether the pending batch checks it (window_need).
  std::vector<uint32_t> window_open, fine_open, fine_lanes;
  std::vector<uint8_t> window_need;
  // What window_relations holds: a team call's are kept for the next team
  // call (most calls are), others are listed per call.
  enum WindowRelationsOf { kWindowOther, kWindowTeam, kWindowTeamPairs };
  WindowRelationsOf window_relations_of = kWindowOther;
  std::vector<std::vector<float>> window_reach;  // per robot and joint
  // Per robot, where its FK pairs batches (RobotRuntime::pair_fk) and the
  // CPU checks two batches in one pass (robots/internal/collision_pair.h):
  // room for their spheres at 2 x kBatchWidth lanes (OnePassBatch), for
  // checks that need nothing else of them (the hierarchical order's
  // environment-and-self loop); and whether the current batch's environment
  // and self check was done with the previous batch's in that pass.
  //
  // Made at the first call that asks, not with the rest: allocated in the
  // constructor (15 KB per Panda, wherever in it), it made Composite RRT-C
  // on the 4-Panda cage 10-15% slower (planner_benchmark, 5 alternating
  // runs), though that planner never reads it; the same code without the
  // allocation was as fast as before. These members come last for the
  // same reason: inserted among the others, or as a pointer in
  // RobotRuntime, they too made it 5-10% slower. (Layout, presumably, of
  // the heap and of the code that reads the other members; not pinned
  // down.)
  BasicSphereBatch<2 * kBatchWidth>* OnePassBatch(std::size_t i);
  std::vector<uint8_t> one_pass;
  std::vector<std::unique_ptr<BasicSphereBatch<2 * kBatchWidth>>> one_pass_batch;
  std::vector<char> checked_ahead;
};

}  // namespace primitives_internal
}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_INTERNAL_MV_CONTEXT_H_
