#include "primitives/composite_motion.h"

#include <algorithm>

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

}  // namespace vamrmp
