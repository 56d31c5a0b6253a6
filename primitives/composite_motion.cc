#include "primitives/composite_motion.h"

#include <algorithm>
#include <utility>

#include "primitives/path.h"

namespace vamrmp {

int CompositeMotionTimesteps(absl::Span<const int> dimensions, const float* q_a,
                             const float* q_b) {
  int timesteps = 1;
  std::size_t offset = 0;
  for (const int d : dimensions) {
    const std::size_t n = static_cast<std::size_t>(d);
    timesteps = std::max(timesteps, MotionTimesteps({q_a + offset, n}, {q_b + offset, n}));
    offset += n;
  }
  return timesteps;
}

PathSet PathsThroughWaypoints(absl::Span<const int> dimensions,
                              const std::vector<std::vector<float>>& waypoints) {
  std::vector<int> timesteps(waypoints.size(), 0);
  std::size_t total = 1;
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    timesteps[k] =
        CompositeMotionTimesteps(dimensions, waypoints[k - 1].data(), waypoints[k].data());
    total += static_cast<std::size_t>(timesteps[k]);
  }
  PathSet paths;
  std::size_t offset = 0;
  for (const int d : dimensions) {
    RobotPath p(d);
    p.Reserve(total);
    p.Append(waypoints[0].data() + offset);
    for (std::size_t k = 1; k < waypoints.size(); ++k) {
      p.AppendMotion(waypoints[k].data() + offset, timesteps[k]);
    }
    paths.push_back(std::move(p));
    offset += static_cast<std::size_t>(d);
  }
  return paths;
}

}  // namespace vamrmp
