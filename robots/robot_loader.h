// Robot models from the files users already have: a URDF (kinematic tree,
// joint limits, collision meshes), a spherized URDF (the same links with
// `<collision><sphere>` elements: VAMP's and foam's format) and an SRDF
// (`<disable_collisions>` pairs, planning groups).
//
//   vamrmp::RobotFiles f;
//   f.urdf = "panda.urdf"; f.spheres_urdf = "panda_spherized.urdf"; f.srdf = "panda.srdf";
//   f.group = "panda_arm";                     // or f.base_link / f.tip_link
//   absl::StatusOr<vamrmp::RobotModel> panda = vamrmp::LoadRobotModel(f);
//
// What the model holds:
//  * Links: the subtree of the URDF below the base link, in depth-first
//    order (the base link is link 0, frame B). Links above the base are
//    where the robot is mounted; they are not part of the model.
//  * Planning joints: the revolute, continuous and prismatic joints on the
//    path from the base link to the tip link (any axis), in that order,
//    with their URDF limits; a continuous joint gets [-pi, pi]. A mimic
//    joint follows its master (value = multiplier * master + offset).
//    Other movable joints below the base are held at 0 (or at their lower
//    limit if 0 is outside their limits). Fixed joints are folded into
//    constants.
//  * Spheres: every `<collision><sphere>` of the spheres file (non-sphere
//    collision elements there are ignored), in groups of near spheres on
//    one link (at most RobotFiles::max_group_spheres each), each with a
//    bounding sphere computed here (kGroupBoundPad).
//  * Self-collision pairs: the group pairs of every pair of links with
//    spheres that are not adjacent, not on one rigid body and not disabled
//    by the SRDF; never pruned by how often a sphere model's spheres
//    overlap. A rigid body is
//    a set of links joined by joints that do not move (they never move
//    relative to each other); two links are adjacent when one joint joins
//    their bodies, or when one is the other's nearest ancestor with spheres.
//  * Collision meshes of the URDF per link (LinkInfo::meshes), resolved to
//    paths: `package://X` and relative names are taken relative to the
//    URDF's directory.
//
// Every error names the file and the link, joint or value at fault.
#ifndef VAMRMP_ROBOTS_ROBOT_LOADER_H_
#define VAMRMP_ROBOTS_ROBOT_LOADER_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "robots/robot_model.h"

namespace vamrmp {

// Every group bound holds its spheres with this much to spare, so culling
// tests (which may round differently from the exact sphere tests) never
// call a touching pair apart: ~1000x the float rounding at 1 m.
inline constexpr float kGroupBoundPad = 1e-4f;

inline constexpr int kDefaultMaxGroupSpheres = 0;

struct RobotFiles {
  std::string urdf;          // kinematics, limits, collision meshes
  std::string spheres_urdf;  // collision spheres; empty: the spheres of `urdf`
  std::string srdf;          // optional
  // The planning joints: the chain base_link -> tip_link, or the SRDF
  // group `group` (a <chain>, or a list of <joint>s); not both. Neither:
  // the whole robot, from the URDF's root link to the leaf with the most
  // planning joints above it (the first in depth-first order on a tie).
  std::string base_link, tip_link;
  std::string group;
  std::string name;  // the model's name; empty: the URDF's robot name
  // Spheres per culling group: a link with more spheres is split into
  // groups of at most this many near spheres, each with its own bound (0:
  // one group per link). The default was chosen by measurement
  // (robots_benchmark, BM_PandaGroups; see README "Kernels").
  int max_group_spheres = kDefaultMaxGroupSpheres;
};

absl::StatusOr<RobotModel> LoadRobotModel(const RobotFiles& files);

// The links LoadRobotModel would make (RobotDescription::links: the subtree
// below the base, joints, collision meshes) without reading any sphere: for
// tools that build a sphere model from the meshes (robots/spherize_lib.h).
// `files.spheres_urdf` is not read. Errors as LoadRobotModel's.
absl::StatusOr<std::vector<LinkInfo>> LoadLinkTree(const RobotFiles& files);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_ROBOT_LOADER_H_
