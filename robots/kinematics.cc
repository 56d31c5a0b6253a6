// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "robots/kinematics.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "robots/kinematics.h"

#include "hwy/highway.h"
#include "robots/kinematics-inl.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

void RobotSpheresImpl(const RobotLayout& layout, const float* q, SphereBatchView out) {
  RobotSpheresKernel(layout, q, out);
}
void ToWorldImpl(const Pose& X_WB, const RobotLayout& layout, const SphereBatch& in,
                 SphereBatchView out) {
  ToWorldKernel(X_WB, layout, in, out);
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "absl/strings/str_cat.h"

namespace vamrmp {

HWY_EXPORT(RobotSpheresImpl);
HWY_EXPORT(ToWorldImpl);

void ComputeSpheres(const RobotModel& model, const float* q_soa, SphereBatch* out) noexcept {
  ComputeSpheres(model.layout(), q_soa, out);
}

void ComputeSpheres(const RobotLayout& layout, const float* q_soa, SphereBatch* out) noexcept {
  HWY_DYNAMIC_DISPATCH(RobotSpheresImpl)(layout, q_soa, out->view());
}

void SpheresToWorld(const RobotModel& model, const Mount& mount, const SphereBatch& spheres_B,
                    SphereBatch* spheres_W) noexcept {
  HWY_DYNAMIC_DISPATCH(ToWorldImpl)(mount.X_WB(), model.layout(), spheres_B, spheres_W->view());
}

namespace {
absl::Status CheckSized(const RobotModel& model, const SphereBatch& b, const char* what) {
  if (b.num_spheres() != model.num_spheres() || b.num_groups() != model.num_groups()) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, " holds ", b.num_spheres(), " spheres and ", b.num_groups(), " groups; ",
                     model.name(), " has ", model.num_spheres(), " and ", model.num_groups()));
  }
  return absl::OkStatus();
}
}  // namespace

absl::Status ComputeSpheresChecked(const RobotModel& model, absl::Span<const float> q_soa,
                                   SphereBatch* out) {
  if (out == nullptr) return absl::InvalidArgumentError("ComputeSpheres: null output");
  if (absl::Status s = model.CheckBatch(q_soa); !s.ok()) return s;
  if (absl::Status s = CheckSized(model, *out, "output batch"); !s.ok()) return s;
  ComputeSpheres(model, q_soa.data(), out);
  return absl::OkStatus();
}

absl::Status SpheresToWorldChecked(const RobotModel& model, const Mount& mount,
                                   const SphereBatch& spheres_B, SphereBatch* spheres_W) {
  if (spheres_W == nullptr) return absl::InvalidArgumentError("SpheresToWorld: null output");
  if (absl::Status s = CheckSized(model, spheres_B, "input batch"); !s.ok()) return s;
  if (absl::Status s = CheckSized(model, *spheres_W, "output batch"); !s.ok()) return s;
  SpheresToWorld(model, mount, spheres_B, spheres_W);
  return absl::OkStatus();
}

}  // namespace vamrmp
#endif  // HWY_ONCE
