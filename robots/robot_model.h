// What every robot model provides: dimension, joint bounds, collision spheres
// grouped with one bounding sphere per group, self-collision group pairs, and
// the input checks at the API boundary.
//
//   const vamrmp::RobotModel panda = vamrmp::PandaModel();       // robots/panda.h
//   absl::Status ok = panda.CheckConfiguration(q);               // dimension, NaN, bounds
//   vamrmp::RobotLayout layout = panda.layout();                 // plain view for kernels
//
// A RobotModel is made only by the model factories (PandaModel(),
// MobileSphereModel(), FlyingSphereModel()), because its kind selects the
// compiled FK kernel that must match the sphere table.
#ifndef VAMRMP_ROBOTS_ROBOT_MODEL_H_
#define VAMRMP_ROBOTS_ROBOT_MODEL_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/pose.h"

namespace vamrmp {

class RobotModel;
struct RobotDescription;
namespace robot_model_internal {
// Used by PandaModel(), MobileSphereModel(), FlyingSphereModel() only.
struct Factory {
  static RobotModel Make(RobotDescription desc);
};
}  // namespace robot_model_internal

enum class RobotKind { kPanda, kMobileSphere, kFlyingSphere };

// A collision sphere fixed in link frame F (`frame` is the model's own frame
// index; for the Panda, DH link frames 0..7 and 8 = hand orientation at o7).
struct LinkSphere {
  int frame = 0;
  Vector3 p_F;
  float radius = 0;
};

// Spheres [begin, end) of the description, all in one frame, and a sphere
// in that frame that contains all of them (with a margin, see
// panda_spheres.h), used to cull before testing the members.
struct SphereGroup {
  std::string name;
  int frame = 0;
  Vector3 center_F;
  float radius = 0;
  uint32_t begin = 0, end = 0;
};

// The runtime description of a model: for tests, planners, mesh builders.
struct RobotDescription {
  std::string name;
  RobotKind kind = RobotKind::kPanda;
  std::vector<std::string> joint_names;
  std::vector<float> lower, upper;  // joint (C-space) bounds, per joint
  std::vector<LinkSphere> spheres;
  std::vector<SphereGroup> groups;
  // Group index pairs (a < b) tested for self-collision. Groups on the same
  // rigid body or on adjacent bodies are never listed.
  std::vector<std::pair<uint32_t, uint32_t>> self_collision_pairs;

  std::size_t dof() const { return lower.size(); }
};

// What the SIMD kernels read about a model: plain pointers into the
// RobotModel (valid while it lives).
struct RobotLayout {
  std::size_t num_spheres = 0;
  std::size_t num_groups = 0;
  std::size_t num_self_pairs = 0;
  const float* sphere_radius = nullptr;   // [num_spheres]
  const float* group_radius = nullptr;    // [num_groups]
  const uint32_t* group_begin = nullptr;  // [num_groups + 1]; group g is [begin[g], begin[g+1])
  const uint32_t* self_pairs = nullptr;   // [2 * num_self_pairs]: a0, b0, a1, b1, ...
};

class RobotModel {
 public:
  RobotModel(const RobotModel& other);
  RobotModel& operator=(const RobotModel& other);
  RobotModel(RobotModel&&) = default;
  RobotModel& operator=(RobotModel&&) = default;

  const RobotDescription& description() const { return desc_; }
  const std::string& name() const { return desc_.name; }
  RobotKind kind() const { return desc_.kind; }
  std::size_t dof() const { return desc_.dof(); }
  std::size_t num_spheres() const { return desc_.spheres.size(); }
  std::size_t num_groups() const { return desc_.groups.size(); }
  const RobotLayout& layout() const { return layout_; }

  // OK iff q has dof() entries, all finite and within the joint bounds
  // (inclusive). The error names the joint and the value.
  absl::Status CheckConfiguration(absl::Span<const float> q) const;
  // The same for a batch in structure-of-arrays form, q[j * kBatchWidth +
  // lane] (joint j of all lanes is contiguous), size dof() * kBatchWidth.
  absl::Status CheckBatch(absl::Span<const float> q_soa) const;

  // Checks that a description is consistent (bounds ordered, groups
  // contiguous and covering, radii positive, pairs valid).
  static absl::Status Validate(const RobotDescription& desc);

 private:
  // Only the model factories make models: the kind selects a compiled FK
  // kernel that must match the description's sphere table.
  friend struct robot_model_internal::Factory;

  explicit RobotModel(RobotDescription desc);
  void BuildLayout();

  RobotDescription desc_;
  std::vector<float> sphere_radius_, group_radius_;
  std::vector<uint32_t> group_begin_, self_pairs_;
  RobotLayout layout_;
};

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_ROBOT_MODEL_H_
