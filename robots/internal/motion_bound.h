// How far a model's spheres can move along a straight C-space motion, as
// coefficients per joint: the validation of a straight motion checks one
// state with its spheres grown by these bounds and so certifies its
// neighbours on the time grid without computing them
// (primitives/motion_validation.cc, README "Certified windows").
//
//   MotionBoundCoefficients c = ComputeMotionBounds(description);
//   // along q -> q + dq: every sphere of group g moves by at most
//   //   sum_j c.group[g * dof + j] * |dq_j|   (in the base frame), and the
//   // spheres of self pair p move relative to each other by at most
//   //   sum_j c.pair[p * dof + j] * |dq_j|.
//
// Why it holds: a sphere centre moves at speed at most sum_j |dv_j/dt| *
// (its distance to joint j's axis) for the revolute joints j between the
// base and its link (and |dv_j/dt| for a prismatic one), and that distance
// is at most the distance to the joint frame's origin, which lies on the
// axis, bounded for every configuration by the lengths of the joint
// origins between them (and the prismatic joints' largest travel). Two
// spheres of a self pair move relative to each other only through the
// joints below their links' lowest common ancestor, so a pair's bound
// leaves out the joints that carry both.
#ifndef VAMRMP_ROBOTS_INTERNAL_MOTION_BOUND_H_
#define VAMRMP_ROBOTS_INTERNAL_MOTION_BOUND_H_

#include <vector>

#include "robots/robot_model.h"

namespace vamrmp {
namespace robots_internal {

struct MotionBoundCoefficients {
  std::vector<float> group;  // [num_groups * dof]
  std::vector<float> pair;   // [num_self_pairs * dof], in self_collision_pairs order
};

// For every kind: an arm's from its kinematic tree, a point robot's (its
// centre is q) 1 per coordinate. Rounded up, never down.
MotionBoundCoefficients ComputeMotionBounds(const RobotDescription& desc);

}  // namespace robots_internal
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_MOTION_BOUND_H_
