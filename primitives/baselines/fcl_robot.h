// One robot as FCL collision objects, for the "fcl" baseline: an arm's links
// are the collision meshes its URDF names (Franka's meshes for the Panda),
// a mobile or flying robot is an FCL sphere; placed at a configuration by the
// model's double-precision link FK (RobotModel::LinkPoses).
//
//   absl::StatusOr<FclRobot> robot = FclRobot::Create(model, mount.X_WB());
//   if (!robot.ok()) return robot.status();  // a mesh that fails to load
//   robot->Place(q);  if (robot->SelfCollides() || robot->Collides(obstacles)) { ... }
//
// Geometry: each <collision><mesh> of each link becomes one part, an OBBRSS
// BVH of the loaded mesh (geometry/mesh_loader.h: the file as written, times
// the URDF's scale), at its <origin> in the link frame; a file named twice
// (the Panda's two fingers) is loaded once. A model without
// collision meshes (the point robots, or an arm given only as spheres)
// collides its sphere model instead: one FCL sphere per sphere.
//
// Self-collision: the parts of links (a, b) are tested when the sphere
// model tests a group pair on links a and b (RobotDescription::
// self_collision_pairs: not adjacent, not disabled by the SRDF). A link that
// has meshes but no collision spheres is therefore never tested against its
// own robot (no such link in the Panda or the UR5).
//
// Broad phase: the robot's AABB, then each part's AABB, before FCL's narrow
// phase (Collides), so the baseline makes no check an FCL user would skip.
// FCL-facing: never built with ISA flags (geometry/fcl_geometry.h).
#ifndef VAMRMP_PRIMITIVES_BASELINES_FCL_ROBOT_H_
#define VAMRMP_PRIMITIVES_BASELINES_FCL_ROBOT_H_

#include <memory>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "fcl/math/bv/AABB.h"
#include "fcl/narrowphase/collision_object.h"
#include "geometry/fcl_geometry.h"
#include "geometry/pose.h"
#include "robots/robot_model.h"

namespace vamrmp {

class FclRobot {
 public:
  // One rigid piece of a link: placed at X_LG in link `link`'s frame.
  struct Part {
    int link = 0;
    LinkPose X_LG;
  };

  // Loads the model's collision meshes (or takes its spheres) for a robot
  // whose base is at X_WB. Errors: a mesh that fails to load
  // (kNotFound / kInvalidArgument, naming the model, the link and the file)
  // or that FCL rejects.
  static absl::StatusOr<FclRobot> Create(const RobotModel& model, const Pose& X_WB);

  // The same robot (model, parts, self pairs) with its base at X_WB, sharing
  // this one's loaded geometry: no file is read again. For backends of
  // sub-teams (ValidationBackend::ForTeam).
  FclRobot WithMount(const Pose& X_WB) const;

  // Moves every part to configuration q (a valid configuration of the
  // model: unchecked) and refreshes the AABBs.
  void Place(absl::Span<const float> q);

  bool SelfCollides() const;
  bool Collides(const FclObstacleSet& obstacles) const;
  bool Collides(const FclRobot& other) const;

  const RobotModel& model() const { return model_; }
  // Whether the parts are the URDF's meshes (else the sphere model).
  bool uses_meshes() const { return uses_meshes_; }
  const std::vector<Part>& parts() const { return parts_; }
  // The placed parts, in parts() order (world frame, at the last Place).
  const std::vector<std::unique_ptr<fcl::CollisionObjectd>>& objects() const { return objects_; }
  // Part index pairs (a < b) tested for self-collision.
  const std::vector<std::pair<int, int>>& self_pairs() const { return self_pairs_; }

 private:
  FclRobot(const RobotModel& model, const Pose& X_WB);

  RobotModel model_;
  LinkPose X_WB_;
  bool uses_meshes_ = false;
  std::vector<Part> parts_;
  // The loaded geometry of each part (shared by WithMount copies) and its
  // placed object.
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  std::vector<std::pair<int, int>> self_pairs_;
  fcl::AABBd bound_;  // of all parts at the current configuration
};

// The same transform as an FCL (Eigen) transform.
fcl::Transform3d ToFclTransform(const LinkPose& X_AB);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_FCL_ROBOT_H_
