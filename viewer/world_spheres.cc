#include "viewer/world_spheres.h"

#include <algorithm>
#include <cstddef>

#include "robots/kinematics.h"
#include "robots/sphere_batch.h"
#include "simd/width.h"

namespace vamrmp {

std::vector<float> WorldSphereCenters(const RobotModel& model, const Mount& mount,
                                      absl::Span<const float> states) {
  const std::size_t dof = model.dof(), S = model.num_spheres();
  const std::size_t n = states.size() / dof;
  std::vector<float> centers(n * S * 3);
  SphereBatch spheres_B(model), spheres_W(model);
  std::vector<float> q_soa(dof * kBatchWidth);
  for (std::size_t k0 = 0; k0 < n; k0 += kBatchWidth) {
    for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
      const std::size_t k = std::min(k0 + lane, n - 1);  // pad with the last one
      for (std::size_t j = 0; j < dof; ++j) q_soa[j * kBatchWidth + lane] = states[k * dof + j];
    }
    ComputeSpheres(model, q_soa.data(), &spheres_B);
    SpheresToWorld(model, mount, spheres_B, &spheres_W);
    for (std::size_t lane = 0; lane < kBatchWidth && k0 + lane < n; ++lane) {
      float* out = centers.data() + (k0 + lane) * S * 3;
      for (std::size_t s = 0; s < S; ++s) {
        const Vector3 p = spheres_W.sphere(s, lane);
        out[3 * s] = p.x;
        out[3 * s + 1] = p.y;
        out[3 * s + 2] = p.z;
      }
    }
  }
  return centers;
}

}  // namespace vamrmp
