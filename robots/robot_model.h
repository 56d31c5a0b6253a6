// What every robot model provides: dimension, joint bounds, collision spheres
// grouped with one bounding sphere per group, self-collision group pairs, the
// kinematic tree it came from, and the input checks at the API boundary.
//
//   absl::StatusOr<vamrmp::RobotModel> panda = vamrmp::LoadPanda();  // robots/panda.h
//   absl::Status ok = panda->CheckConfiguration(q);                  // dimension, NaN, bounds
//   vamrmp::RobotLayout layout = panda->layout();                    // plain view for kernels
//
// A RobotModel is made only by the model factories (LoadRobotModel() of
// robots/robot_loader.h, MobileSphereModel(), FlyingSphereModel()), because
// the FK program it carries must match its sphere table.
#ifndef VAMRMP_ROBOTS_ROBOT_MODEL_H_
#define VAMRMP_ROBOTS_ROBOT_MODEL_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace vamrmp {

class RobotModel;
struct RobotDescription;
namespace robots_internal {
struct ChainProgram;               // robots/internal/chain_program.h
enum class ChainKernel : uint8_t;  // robots/internal/chain_program.h
struct SelfPairLists;              // robots/internal/self_pair_spheres.h
}  // namespace robots_internal
namespace robot_model_internal {
// Used by the model factories only (robot_loader.cc, point_robots.cc).
struct Factory {
  static absl::StatusOr<RobotModel> Make(RobotDescription desc);
};
}  // namespace robot_model_internal

// kArm: a kinematic tree loaded from a URDF (any number of joints);
// kMobileSphere: one sphere at (x, y, 0); kFlyingSphere: one sphere at
// (x, y, z). Only robots/ looks at the kind: everything else calls
// ComputeSpheres / RobotSpheresScalar, which work for every kind.
enum class RobotKind {
  kArm,
  kMobileSphere,
  kFlyingSphere,
  kPanda = kArm,  // the name this enumerator had before arms came from URDFs
};

// A rigid transform in double precision: p_P = R p_C + p (frame C in P).
struct LinkPose {
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double p[3] = {0, 0, 0};

  LinkPose operator*(const LinkPose& b) const;
  std::array<double, 3> operator*(const std::array<double, 3>& v) const;
  Pose ToFloat() const;
  // The same transform in double precision (exact: every float is a double).
  static LinkPose FromFloat(const Pose& X);
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

// A collision mesh of a link, as the URDF names it: the file (resolved to a
// path: relative names and `package://X` are taken relative to the URDF's
// directory), its scale and its pose in the link frame.
struct CollisionMesh {
  std::string path;
  std::array<double, 3> scale = {1, 1, 1};
  LinkPose X_LM;
};

// One link of the model's kinematic tree and the joint that attaches it to
// its parent. Link 0 is the model's base link (frame B); every other link's
// parent comes before it. The joint's value is
//   q[dof] * multiplier + offset        if dof >= 0 (a planning joint, or a
//                                       mimic of one: multiplier != 1 or offset != 0)
//   fixed_value                          otherwise (held still)
struct LinkInfo {
  std::string name;
  int parent = -1;
  std::string joint;
  JointType joint_type = JointType::kFixed;
  LinkPose X_PJ;                           // the joint's <origin> in the parent link frame
  std::array<double, 3> axis = {0, 0, 1};  // unit, in the joint frame
  int dof = -1;
  double multiplier = 1, offset = 0;
  double fixed_value = 0;
  std::vector<CollisionMesh> meshes;
};

// A collision sphere fixed in link `frame` (an index into
// RobotDescription::links; 0 for the point robots' single body).
struct LinkSphere {
  int frame = 0;
  Vector3 p_F;
  float radius = 0;
};

// Spheres [begin, end) of the description, all on one link, and a sphere in
// that link's frame that contains all of them with a margin (kGroupBoundPad
// of robots/robot_loader.h), used to cull before testing the members.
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
  RobotKind kind = RobotKind::kArm;
  std::string source;  // the files it was loaded from, for messages
  std::vector<std::string> joint_names;
  std::vector<float> lower, upper;  // joint (C-space) bounds, per joint
  std::vector<LinkSphere> spheres;
  std::vector<SphereGroup> groups;
  // Group index pairs (a < b) tested for self-collision: every pair of
  // links that are not adjacent, not disabled by the SRDF and not on one
  // rigid body (robots/robot_loader.h).
  std::vector<std::pair<uint32_t, uint32_t>> self_collision_pairs;
  // The kinematic tree (arms only; empty for the point robots).
  std::vector<LinkInfo> links;

  // Index of the link named `name`, or -1.
  int FindLink(const std::string& name) const;

  std::size_t dof() const { return lower.size(); }
};

// What the SIMD kernels read about a model: plain pointers into the
// RobotModel (valid while it lives).
struct RobotLayout {
  RobotKind kind = RobotKind::kArm;
  std::size_t dof = 0;
  const robots_internal::ChainProgram* chain = nullptr;  // arms: the FK program
  std::size_t num_spheres = 0;
  std::size_t num_groups = 0;
  std::size_t num_self_pairs = 0;
  const float* sphere_radius = nullptr;   // [num_spheres]
  const float* group_radius = nullptr;    // [num_groups]
  const uint32_t* group_begin = nullptr;  // [num_groups + 1]; group g is [begin[g], begin[g+1])
  const uint32_t* self_pairs = nullptr;   // [2 * num_self_pairs]: a0, b0, a1, b1, ...
  // Runs of consecutive groups whose per-lane box (of their group bounds)
  // the environment check tests before the groups: box group k is groups
  // [box_begin[k], box_begin[k + 1]).
  std::size_t num_box_groups = 0;
  const uint32_t* box_begin = nullptr;  // [num_box_groups + 1]
  // How far the spheres can move along a straight motion q -> q + dq (base
  // frame): group g's by at most sum_j group_motion[g * dof + j] |dq_j|,
  // self pair p's relative to each other by sum_j pair_motion[p * dof + j]
  // |dq_j| (robots/internal/motion_bound.h).
  const float* group_motion = nullptr;  // [num_groups * dof]
  const float* pair_motion = nullptr;   // [num_self_pairs * dof]
  // The sphere pairs of each self pair that can touch somewhere within the
  // joint bounds (robots/internal/self_pair_spheres.h): self pair p's rows
  // are pair_rows[pair_row_begin[p] .. pair_row_begin[p + 1]) (spheres of
  // its first group), and pair_row_cols[r] has bit k set iff row r can touch
  // sphere k of its second group. Set for every model (the factories find
  // them); the self-collision kernel reads them.
  const uint32_t* pair_row_begin = nullptr;  // [num_self_pairs + 1]
  const uint32_t* pair_rows = nullptr;
  const uint64_t* pair_row_cols = nullptr;
  // The same lists for the sphere pairs that can come within
  // padded_pair_clearance (metres) of touching: the padded self check
  // reads them for a self pair whose pad is at most that.
  float padded_pair_clearance = -1;  // < 0: no padded lists (every pair)
  const uint32_t* padded_pair_row_begin = nullptr;
  const uint32_t* padded_pair_rows = nullptr;
  const uint64_t* padded_pair_row_cols = nullptr;
  // The generated model whose self-collision arrays these are, bit for bit
  // (robots/internal/chain_codegen.h): the SIMD self-collision kernel then
  // runs on that model's constants. kWalk (0, the default): the generic
  // kernel.
  robots_internal::ChainKernel self_kernel{};
};

// At most this many joints per model (Validate refuses more): kernels and
// checks gather a configuration on the stack.
inline constexpr std::size_t kMaxRobotDof = 64;

// At most this many box groups (robot_model.cc says how they are chosen).
inline constexpr std::size_t kMaxBoxGroups = 16;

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
  // A ball in the base frame that holds every sphere of the model in every
  // configuration within the joint bounds (by the triangle inequality along
  // the kinematic tree, with 1 mm to spare): obstacles outside it can never
  // touch the robot (Environment::Near; Team drops them).
  const Sphere& reach() const { return reach_; }

  // OK iff q has dof() entries, all finite and within the joint bounds
  // (inclusive). The error names the joint and the value.
  absl::Status CheckConfiguration(absl::Span<const float> q) const;
  // The same for a batch in structure-of-arrays form, q[j * kBatchWidth +
  // lane] (joint j of all lanes is contiguous), size dof() * kBatchWidth.
  absl::Status CheckBatch(absl::Span<const float> q_soa) const;

  // Checks that a description is consistent (bounds ordered, groups
  // contiguous and covering, radii positive, pairs valid, a tree whose
  // parents come first).
  static absl::Status Validate(const RobotDescription& desc);

  // Pose in the base frame of every link (double precision, std::sin and
  // std::cos): for the FCL baseline, tool frames and tests. `q` must be a
  // valid configuration (unchecked; see LinkPosesChecked). Point robots
  // have one link, the body, at the sphere centre.
  std::vector<LinkPose> LinkPoses(absl::Span<const float> q) const;
  // An arm's link poses for q from link `first` on, the links before it
  // kept from *X_BL (poses for the same values of their joints): the same
  // bits as LinkPoses(q), for a caller that changes only the joints of
  // links `first` and after (robots/internal/self_pair_spheres.cc).
  void LinkPosesFrom(absl::Span<const float> q, std::size_t first,
                     std::vector<LinkPose>* X_BL) const;
  absl::StatusOr<std::vector<LinkPose>> LinkPosesChecked(absl::Span<const float> q) const;
  // The pose of one link, by name (checked).
  absl::StatusOr<LinkPose> LinkPoseChecked(absl::Span<const float> q,
                                           const std::string& link) const;

 private:
  // Only the model factories make models: the FK program is compiled from
  // the description and must match its sphere table.
  friend struct robot_model_internal::Factory;

  explicit RobotModel(RobotDescription desc);
  void BuildLayout();

  RobotDescription desc_;
  std::shared_ptr<const robots_internal::ChainProgram> chain_;
  // Found once per model (it splits joint boxes: too slow to redo per copy).
  std::shared_ptr<const robots_internal::SelfPairLists> self_pair_spheres_;
  std::vector<float> sphere_radius_, group_radius_;
  std::vector<uint32_t> group_begin_, self_pairs_, box_begin_;
  std::vector<float> group_motion_, pair_motion_;
  Sphere reach_;  // found once, by the factory
  RobotLayout layout_;
};

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_ROBOT_MODEL_H_
