#include "robots/sphere_batch.h"

namespace vamrmp {

SphereBatch::SphereBatch(std::size_t num_spheres, std::size_t num_groups)
    : num_spheres_(num_spheres),
      num_groups_(num_groups),
      data_((3 * num_spheres + 3 * num_groups + 4) * kBatchWidth, 0.0f) {}

SphereBatchView SphereBatch::view() {
  float* p = data_.data();
  const std::size_t s = num_spheres_ * kBatchWidth, g = num_groups_ * kBatchWidth;
  return {p,
          p + s,
          p + 2 * s,
          p + 3 * s,
          p + 3 * s + g,
          p + 3 * s + 2 * g,
          p + 3 * s + 3 * g,
          p + 3 * s + 3 * g + kBatchWidth,
          p + 3 * s + 3 * g + 2 * kBatchWidth,
          p + 3 * s + 3 * g + 3 * kBatchWidth};
}

}  // namespace vamrmp
