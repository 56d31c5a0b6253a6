// MoveIt PlanningScene files (YAML) as our Environment: the world's
// collision objects made of box, cylinder and sphere primitives with poses,
// as MotionBenchMaker ships its problems.
//
//   absl::StatusOr<Environment> env = LoadPlanningScene("box_panda/scene0001.yaml");
//   // env->cuboids(), env->cylinders(): the obstacles in the scene's frame
//
// Supported: world.collision_objects[*] with `primitives` (type box:
// [x, y, z] sizes; cylinder: [height, radius], axis along the primitive's z;
// sphere: [radius]; and our extension capsule: [length, radius], axis along
// z, which MoveIt lacks) and one `primitive_poses` entry per primitive (position
// [x, y, z], orientation quaternion [x, y, z, w], or the same as maps), an
// optional object `pose` that the primitive poses are relative to, and an
// optional header.frame_id that must name the scene's world frame. Anything
// else that would change the obstacles (meshes, planes, cones, REMOVE
// operations, attached objects) is refused with an error naming the object,
// never skipped. The robot state and allowed collision matrix are not read:
// the robot's own description decides self-collision.
#ifndef VAMRMP_PROBLEMS_PLANNING_SCENE_H_
#define VAMRMP_PROBLEMS_PLANNING_SCENE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "geometry/environment.h"

namespace vamrmp {

struct PlanningSceneOptions {
  // Frames the obstacles may be given in; all are taken to be the world
  // frame (MotionBenchMaker places panda_link0 at the world origin). An
  // empty frame_id always means the world frame.
  std::vector<std::string> world_frames = {"world", "panda_link0"};
};

absl::StatusOr<Environment> LoadPlanningScene(const std::string& path,
                                              const PlanningSceneOptions& options = {});
// The same for YAML text; `name` stands for the file in messages.
absl::StatusOr<Environment> ParsePlanningScene(const std::string& text, const std::string& name,
                                               const PlanningSceneOptions& options = {});

// A unit quaternion (x, y, z, w) as a rotation. The norm must be within
// kQuaternionNormTolerance of 1 (it is then normalised: files carry about 16
// digits); otherwise kInvalidArgument naming `what`.
inline constexpr double kQuaternionNormTolerance = 1e-3;
absl::StatusOr<Rotation3> RotationFromQuaternion(double x, double y, double z, double w,
                                                 const std::string& what);

}  // namespace vamrmp

#endif  // VAMRMP_PROBLEMS_PLANNING_SCENE_H_
