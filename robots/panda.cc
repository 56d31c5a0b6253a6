#include "robots/panda.h"

#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "absl/strings/str_cat.h"
#include "robots/internal/panda_spheres.h"
#include "robots/internal/scalar_ops.h"
#include "simd/scalar_batch.h"

namespace vamrmp {
// Unfused, with ScalarSinCos: the bits of the SIMD kernel on every target.
namespace panda_scalar {
using namespace ::vamrmp::scalar_unfused;  // NOLINT: the chain's Real, K, MulAdd
#include "robots/internal/panda_fk_chain.inc"

struct ArraySink {
  Vector3* spheres;
  Vector3* groups;
  void Sphere(std::size_t i, float x, float y, float z) {
    if (spheres != nullptr) spheres[i] = {x, y, z};
  }
  void Group(std::size_t i, float x, float y, float z) {
    if (groups != nullptr) groups[i] = {x, y, z};
  }
};

void Run(const float* q, Vector3* spheres, Vector3* groups, PandaFrame* frames) {
  float c[kPandaDof], s[kPandaDof];
  for (std::size_t j = 0; j < kPandaDof; ++j) ScalarSinCos(q[j], &s[j], &c[j]);
  ArraySink sink{spheres, groups};
  PandaChain(c, s, sink, frames);
}

// Pose of frame 8 (hand orientation at o7) shifted `z` along its z axis.
Pose Frame8Pose(const float* q, float z) {
  PandaFrame frames[panda_internal::kNumFrames];
  Run(q, nullptr, nullptr, frames);
  const PandaFrame& f = frames[panda_internal::kHandFrame];
  Rotation3 R;
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k) R.r[k][a] = f.ax[a][k];
  }
  const Vector3 p{std::fma(z, f.ax[2][0], f.o[0]), std::fma(z, f.ax[2][1], f.o[1]),
                  std::fma(z, f.ax[2][2], f.o[2])};
  return Pose(R, p);
}
}  // namespace panda_scalar

RobotModel PandaModel() {
  namespace pi = panda_internal;
  RobotDescription d;
  d.name = "panda";
  d.kind = RobotKind::kPanda;
  for (std::size_t j = 0; j < kPandaDof; ++j) {
    d.joint_names.push_back(absl::StrCat("panda_joint", j + 1));
  }
  d.lower.assign(kPandaLower.begin(), kPandaLower.end());
  d.upper.assign(kPandaUpper.begin(), kPandaUpper.end());
  for (const pi::LocalSphere& s : pi::kSpheres) {
    d.spheres.push_back({s.frame, {s.x, s.y, s.z}, s.r});
  }
  for (std::size_t g = 0; g < pi::kNumGroups; ++g) {
    const pi::LocalSphere& b = pi::kGroupBounds[g];
    d.groups.push_back({pi::kGroups[g].name,
                        b.frame,
                        {b.x, b.y, b.z},
                        b.r,
                        pi::kGroups[g].begin,
                        pi::kGroups[g].end});
  }
  for (const pi::GroupPair& p : pi::kSelfPairs) d.self_collision_pairs.push_back({p.a, p.b});
  return robot_model_internal::Factory::Make(std::move(d));
}

std::array<float, kPandaDof> PandaReadyConfiguration() {
  return {0.0f, -kPi / 4, 0.0f, -3 * kPi / 4, 0.0f, kPi / 2, kPi / 4};
}

void PandaSpheresScalar(const float* q, Vector3* spheres_B, Vector3* groups_B) {
  panda_scalar::Run(q, spheres_B, groups_B, nullptr);
}

namespace {
absl::Status CheckPanda(absl::Span<const float> q) {
  // A static model, so the check needs no RobotModel instance.
  static const RobotModel* const kModel = new RobotModel(PandaModel());
  return kModel->CheckConfiguration(q);
}
}  // namespace

absl::StatusOr<PandaSpheresResult> PandaSpheres(absl::Span<const float> q) {
  if (absl::Status s = CheckPanda(q); !s.ok()) return s;
  PandaSpheresResult r;
  PandaSpheresScalar(q.data(), r.spheres_B.data(), r.groups_B.data());
  return r;
}

Pose PandaHandPoseScalar(const float* q) {
  return panda_scalar::Frame8Pose(q, panda_internal::kFlangeZ);
}
Pose PandaTcpPoseScalar(const float* q) {
  return panda_scalar::Frame8Pose(q, panda_internal::kFlangeZ + panda_internal::kTcpZ);
}
absl::StatusOr<Pose> PandaTcpPose(absl::Span<const float> q) {
  if (absl::Status s = CheckPanda(q); !s.ok()) return s;
  return PandaTcpPoseScalar(q.data());
}

}  // namespace vamrmp
