// Composite straight-line motions by their endpoints: the grid of
// primitives/path.h (T = the longest robot's MotionTimesteps, every robot
// time-scaled to T), state by state, so a primitive can validate a motion
// without building its paths (ValidationBackend::MotionValidation(q_a, q_b)).
// A composite configuration is the robots' configurations concatenated in
// team order.
//
//   const int T = CompositeMotionTimesteps(team.dimensions(), q_a, q_b);
//   float q[7];
//   MotionStateAt(q_a + 7, q_b + 7, 7, /*t=*/17, T, q);   // robot 1 at timestep 17
#ifndef VAMRMP_PRIMITIVES_COMPOSITE_MOTION_H_
#define VAMRMP_PRIMITIVES_COMPOSITE_MOTION_H_

#include <cstddef>
#include <vector>

#include "absl/types/span.h"
#include "primitives/path.h"

namespace vamrmp {

// T of the composite motion q_a -> q_b (composite configurations of robots
// with `dimensions`): the largest MotionTimesteps of a robot, at least 1, as
// DiscretiseCompositeMotion computes it.
int CompositeMotionTimesteps(absl::Span<const int> dimensions, const float* q_a,
                             const float* q_b);

// The robots' paths through `waypoints` (composite configurations, at
// least one): robot i's part of each waypoint, joined by the composite
// straight motions between consecutive ones on their grid
// (CompositeMotionTimesteps): the states MotionValidation(q_a, q_b) checks
// for each edge, so a planner's solution is exactly its validated edges.
// Each path is sized once (grown edge by edge, the paths were copied at
// every growth: a planner's largest cost after the edges themselves).
PathSet PathsThroughWaypoints(absl::Span<const int> dimensions,
                              const std::vector<std::vector<float>>& waypoints);

// The state at timestep t (0 <= t <= timesteps) of one robot's motion a -> b
// over `timesteps`, bit for bit what DiscretiseCompositeMotion stores: a at
// t = 0, b at t = timesteps, a + (t / T)(b - a) in float between (the
// operations of RobotPath::AppendMotion, in the same order).
inline void MotionStateAt(const float* a, const float* b, int dimension, std::size_t t,
                          int timesteps, float* out) {
  if (t == 0 || t >= static_cast<std::size_t>(timesteps)) {
    const float* end = t == 0 ? a : b;
    for (int j = 0; j < dimension; ++j) out[j] = end[j];
    return;
  }
  const float s = static_cast<float>(t) / static_cast<float>(timesteps);
  for (int j = 0; j < dimension; ++j) out[j] = a[j] + s * (b[j] - a[j]);
}

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_COMPOSITE_MOTION_H_
