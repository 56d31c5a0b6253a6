#include "robots/sphere_batch.h"

namespace vamrmp {

SphereBatch::SphereBatch(std::size_t num_spheres, std::size_t num_groups)
    : num_spheres_(num_spheres),
      num_groups_(num_groups),
      data_((3 * num_spheres + 3 * num_groups + 4) * kBatchWidth, 0.0f) {}

SphereBatchView SphereBatch::view() {
  float* p = data_.data();
  const std::size_t s = num_spheres_ * kBatchWidth, c = coordinate_stride();
  return {p,
          p + c,
          p + 2 * c,
          p + s,
          p + c + s,
          p + 2 * c + s,
          p + 3 * c,
          p + 3 * c + kBatchWidth,
          p + 3 * c + 2 * kBatchWidth,
          p + 3 * c + 3 * kBatchWidth};
}

}  // namespace vamrmp
