// Straight motions on the 1/128 grid, written straight into a float buffer.
// RobotPath::AppendMotion grows its vector one float at a time (a capacity
// check per push_back): profiling Composite RRT-C on the 16-disc cross put
// 74% of the run there. This writes the same values (the same float
// operations in the same order: s = t / T, a + s (b - a), the last state b
// exactly) into a presized buffer, and RobotPath::FromStates takes it over.
//
//   std::vector<float> states(a, a + dim);
//   AppendMotionStates(a, b, dim, timesteps, &states);
//   RobotPath path = *RobotPath::FromStates(dim, std::move(states));
#ifndef VAMRMP_PLANNERS_INTERNAL_DISCRETISE_H_
#define VAMRMP_PLANNERS_INTERNAL_DISCRETISE_H_

#include <cstddef>
#include <utility>
#include <vector>

#include "primitives/path.h"

namespace vamrmp {
namespace planners_internal {

// The interpolation parameters s_t = t / T for t = 1..T-1 (s[t - 1]), as
// AppendMotion computes them. A composite edge shares T between its robots,
// so the divisions are done once per edge instead of once per robot.
inline void InterpolationTable(int timesteps, std::vector<float>* s) {
  s->resize(timesteps > 1 ? timesteps - 1 : 0);
  const float steps = static_cast<float>(timesteps);
  for (int t = 1; t < timesteps; ++t) (*s)[t - 1] = static_cast<float>(t) / steps;
}

// Appends the states at t = 1..timesteps of a -> b (timesteps >= 1), with
// `s` = InterpolationTable(timesteps).
inline void AppendMotionStates(const float* a, const float* b, int dim, int timesteps,
                               const std::vector<float>& s, std::vector<float>* out) {
  const std::size_t old = out->size();
  out->resize(old + static_cast<std::size_t>(timesteps) * dim);
  float* p = out->data() + old;
  for (int t = 1; t < timesteps; ++t, p += dim) {
    const float st = s[t - 1];
    for (int j = 0; j < dim; ++j) p[j] = a[j] + st * (b[j] - a[j]);
  }
  for (int j = 0; j < dim; ++j) p[j] = b[j];
}

inline void AppendMotionStates(const float* a, const float* b, int dim, int timesteps,
                               std::vector<float>* out) {
  std::vector<float> s;
  InterpolationTable(timesteps, &s);
  AppendMotionStates(a, b, dim, timesteps, s, out);
}

// The motion a -> b over `timesteps` as a path of timesteps + 1 states.
// `buffer` is scratch (its contents are moved into the path).
inline RobotPath MotionPath(const float* a, const float* b, int dim, int timesteps,
                            const std::vector<float>& s, std::vector<float>* buffer) {
  buffer->clear();
  buffer->reserve(static_cast<std::size_t>(timesteps + 1) * dim);
  buffer->insert(buffer->end(), a, a + dim);
  AppendMotionStates(a, b, dim, timesteps, s, buffer);
  // The states are finite (interpolated between finite planner states), so
  // FromStates cannot fail; its check is one pass over them.
  return *RobotPath::FromStates(dim, std::move(*buffer));
}

inline RobotPath MotionPath(const float* a, const float* b, int dim, int timesteps,
                            std::vector<float>* buffer) {
  std::vector<float> s;
  InterpolationTable(timesteps, &s);
  return MotionPath(a, b, dim, timesteps, s, buffer);
}

}  // namespace planners_internal
}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_INTERNAL_DISCRETISE_H_
