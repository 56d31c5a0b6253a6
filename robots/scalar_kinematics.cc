#include "robots/scalar_kinematics.h"

#include <cstddef>

#include "robots/internal/scalar_chain.h"
#include "simd/scalar_batch.h"
#include "simd/width.h"

namespace vamrmp {
namespace scalar_chain {

struct ArraySink {
  uint32_t num_spheres;
  Vector3* spheres;
  Vector3* groups;
  void Store(const ChainPoint& p, float x, float y, float z) {
    if (p.dest < num_spheres) {
      if (spheres != nullptr) spheres[p.dest] = {x, y, z};
    } else if (groups != nullptr) {
      groups[p.dest - num_spheres] = {x, y, z};
    }
  }
  void StoreConstant(const ChainPoint& p) { Store(p, p.x, p.y, p.z); }
};

// One lane of a SphereBatch: the kernel's offsets plus the lane.
struct LaneSink {
  float* base;
  std::size_t lane;
  std::size_t stride;  // x to y (and y to z): SphereBatch::coordinate_stride
  void Store(const ChainPoint& p, float x, float y, float z) {
    base[p.offset + lane] = x;
    base[p.offset + stride + lane] = y;
    base[p.offset + 2 * stride + lane] = z;
  }
  void StoreConstant(const ChainPoint& p) { Store(p, p.x, p.y, p.z); }
};
}  // namespace scalar_chain

void RobotSpheresScalar(const RobotModel& model, const float* q, Vector3* spheres_B,
                        Vector3* groups_B) noexcept {
  const RobotLayout& L = model.layout();
  if (L.kind == RobotKind::kArm) {
    scalar_chain::ArraySink sink{static_cast<uint32_t>(L.num_spheres), spheres_B, groups_B};
    scalar_chain::ChainRun(*L.chain, q, sink);
    return;
  }
  const Vector3 c{q[0], q[1], L.kind == RobotKind::kFlyingSphere ? q[2] : 0.0f};
  if (spheres_B != nullptr) spheres_B[0] = c;
  if (groups_B != nullptr) groups_B[0] = c;
}

void RobotSpheresBatchScalar(const RobotModel& model, const float* q_soa,
                             SphereBatch* out) noexcept {
  const RobotLayout& L = model.layout();
  const SphereBatchView v = out->view();
  float q[kMaxRobotDof];
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    for (std::size_t j = 0; j < L.dof; ++j) q[j] = q_soa[j * kBatchWidth + lane];
    if (L.kind == RobotKind::kArm) {
      scalar_chain::LaneSink sink{v.x, lane, static_cast<std::size_t>(v.y - v.x)};
      scalar_chain::ChainRun(*L.chain, q, sink);
    } else {
      v.x[lane] = v.gx[lane] = q[0];
      v.y[lane] = v.gy[lane] = q[1];
      v.z[lane] = v.gz[lane] = L.kind == RobotKind::kFlyingSphere ? q[2] : 0.0f;
    }
  }
}

}  // namespace vamrmp
