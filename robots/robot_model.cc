#include "robots/robot_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"
#include "robots/internal/chain_program.h"
#include "robots/internal/generated_kernels.h"
#include "robots/internal/motion_bound.h"
#include "robots/internal/self_pair_spheres.h"
#include "simd/width.h"

namespace vamrmp {
namespace {
// RobotModel::reach's margin: far above the FK's float rounding.
constexpr double kReachMargin = 1e-3;

double Norm(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

// The point robots' sphere is centred at q: the box of the bounds.
Sphere PointReach(const RobotDescription& d) {
  double c[3] = {0, 0, 0}, h2 = 0;
  for (std::size_t j = 0; j < d.dof() && j < 3; ++j) {
    c[j] = 0.5 * (static_cast<double>(d.lower[j]) + d.upper[j]);
    const double h = 0.5 * (static_cast<double>(d.upper[j]) - d.lower[j]);
    h2 += h * h;
  }
  const double r = std::sqrt(h2) + d.spheres[0].radius + kReachMargin;
  return {{static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])},
          static_cast<float>(r)};
}

// An arm's program: a step's origin is its parent's plus t (in the parent's
// orthonormal axes, so |t| away) plus, for a prismatic step, at most the
// joint's largest |value| along its axis; a point is |p| from its step's
// origin. The ball is centred at the origin of the one revolute root step
// when all steps descend from it (it never moves: the Panda's shoulder),
// else at the base origin.
Sphere ArmReach(const RobotDescription& d, const robots_internal::ChainProgram& prog) {
  using robots_internal::StepKind;
  const std::size_t n = prog.steps.size();
  int roots = 0, root = -1;
  for (std::size_t s = 0; s < n; ++s) {
    if (prog.steps[s].parent < 0) ++roots, root = static_cast<int>(s);
  }
  double c[3] = {0, 0, 0};
  if (roots == 1 && prog.steps[root].kind == StepKind::kRevolute) {
    for (int k = 0; k < 3; ++k) c[k] = prog.steps[root].t[k];
  }
  std::vector<double> from_c(n);  // bound on |origin of step s - c|
  for (std::size_t s = 0; s < n; ++s) {
    const robots_internal::ChainStep& st = prog.steps[s];
    double v = 0;
    if (st.kind == StepKind::kPrismatic) {
      const robots_internal::ChainValue& cv = prog.values[st.value];
      const double m = cv.multiplier, o = cv.offset;
      v = std::max(std::abs(d.lower[cv.dof] * m + o), std::abs(d.upper[cv.dof] * m + o));
    }
    from_c[s] = st.parent < 0 ? Norm(st.t[0] - c[0], st.t[1] - c[1], st.t[2] - c[2]) + v
                              : from_c[st.parent] + Norm(st.t[0], st.t[1], st.t[2]) + v;
  }
  double r = 0;
  auto add = [&](const robots_internal::ChainPoint& p, double from_origin) {
    if (p.dest < prog.num_spheres) r = std::max(r, from_origin + d.spheres[p.dest].radius);
  };
  for (const robots_internal::ChainPoint& p : prog.constant_points) {
    add(p, Norm(p.x - c[0], p.y - c[1], p.z - c[2]));
  }
  for (std::size_t s = 0; s < n; ++s) {
    const robots_internal::ChainStep& st = prog.steps[s];
    auto add_range = [&](uint32_t begin, uint32_t end) {
      for (uint32_t k = begin; k < end; ++k) {
        const robots_internal::ChainPoint& p = prog.points[k];
        add(p, from_c[s] + Norm(p.x, p.y, p.z));
      }
    };
    add_range(st.point_begin[0], st.point_begin[robots_internal::kNumPointClasses]);
    for (uint32_t w = st.row_begin; w < st.row_end; ++w) {
      add_range(prog.rows[w].begin, prog.rows[w].end);
    }
  }
  return {{static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])},
          static_cast<float>(r + kReachMargin)};
}
}  // namespace

namespace robot_model_internal {
absl::StatusOr<RobotModel> Factory::Make(RobotDescription desc) {
  if (absl::Status s = RobotModel::Validate(desc); !s.ok()) return s;
  std::shared_ptr<const robots_internal::ChainProgram> chain;
  if (desc.kind == RobotKind::kArm) {
    absl::StatusOr<robots_internal::ChainProgram> p = robots_internal::CompileChain(desc);
    if (!p.ok()) return p.status();
    chain = std::make_shared<const robots_internal::ChainProgram>(*std::move(p));
  }
  RobotModel m(std::move(desc));
  m.chain_ = std::move(chain);
  m.reach_ = m.chain_ != nullptr ? ArmReach(m.desc_, *m.chain_) : PointReach(m.desc_);
  m.BuildLayout();
  // Needs the layout's pair motion bounds, then goes into the layout.
  m.self_pair_spheres_ =
      std::make_shared<const robots_internal::SelfPairLists>(robots_internal::FindSelfPairLists(m));
  m.BuildLayout();
  return m;
}
}  // namespace robot_model_internal

LinkPose LinkPose::operator*(const LinkPose& b) const {
  LinkPose c;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      c.R[i][j] = R[i][0] * b.R[0][j] + R[i][1] * b.R[1][j] + R[i][2] * b.R[2][j];
    }
    c.p[i] = R[i][0] * b.p[0] + R[i][1] * b.p[1] + R[i][2] * b.p[2] + p[i];
  }
  return c;
}

std::array<double, 3> LinkPose::operator*(const std::array<double, 3>& v) const {
  std::array<double, 3> r;
  for (int i = 0; i < 3; ++i) r[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2] + p[i];
  return r;
}

Pose LinkPose::ToFloat() const {
  Rotation3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.r[i][j] = static_cast<float>(R[i][j]);
  }
  return Pose(r, {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
}

LinkPose LinkPose::FromFloat(const Pose& X) {
  LinkPose P;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) P.R[i][j] = X.rotation().r[i][j];
  }
  P.p[0] = X.translation().x;
  P.p[1] = X.translation().y;
  P.p[2] = X.translation().z;
  return P;
}

int RobotDescription::FindLink(const std::string& link) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link) return static_cast<int>(i);
  }
  return -1;
}

RobotModel::RobotModel(RobotDescription desc) : desc_(std::move(desc)) { BuildLayout(); }

// The layout points into this object's own vectors, so copies rebuild it.
RobotModel::RobotModel(const RobotModel& other)
    : desc_(other.desc_),
      chain_(other.chain_),
      self_pair_spheres_(other.self_pair_spheres_),
      reach_(other.reach_) {
  BuildLayout();
}
RobotModel& RobotModel::operator=(const RobotModel& other) {
  if (this != &other) {
    desc_ = other.desc_;
    chain_ = other.chain_;
    self_pair_spheres_ = other.self_pair_spheres_;
    reach_ = other.reach_;
    BuildLayout();
  }
  return *this;
}

namespace {
// Box groups gather consecutive groups until they hold this many spheres:
// chosen by measurement (robots_benchmark BM_PandaCageOnly_Simd, README
// "Kernels").
constexpr std::size_t kBoxGroupSpheres = 12;
}  // namespace

void RobotModel::BuildLayout() {
  sphere_radius_.clear();
  group_radius_.clear();
  group_begin_.clear();
  self_pairs_.clear();
  for (const LinkSphere& s : desc_.spheres) sphere_radius_.push_back(s.radius);
  for (const SphereGroup& g : desc_.groups) {
    group_radius_.push_back(g.radius);
    group_begin_.push_back(g.begin);
  }
  group_begin_.push_back(static_cast<uint32_t>(desc_.spheres.size()));
  // Box groups: runs of consecutive groups (links in tree order, so near
  // links) holding at least kBoxGroupSpheres spheres, at most kMaxBoxGroups.
  box_begin_.clear();
  const std::size_t min_spheres = std::max<std::size_t>(
      kBoxGroupSpheres, (desc_.spheres.size() + kMaxBoxGroups - 1) / kMaxBoxGroups);
  std::size_t run = 0;
  for (std::size_t g = 0; g < desc_.groups.size(); ++g) {
    if (run == 0) box_begin_.push_back(static_cast<uint32_t>(g));
    run += desc_.groups[g].end - desc_.groups[g].begin;
    if (run >= min_spheres) run = 0;
  }
  box_begin_.push_back(static_cast<uint32_t>(desc_.groups.size()));
  for (const auto& [a, b] : desc_.self_collision_pairs) {
    self_pairs_.push_back(a);
    self_pairs_.push_back(b);
  }
  layout_.kind = desc_.kind;
  layout_.dof = desc_.dof();
  layout_.chain = chain_.get();
  layout_.num_spheres = sphere_radius_.size();
  layout_.num_groups = group_radius_.size();
  layout_.num_self_pairs = desc_.self_collision_pairs.size();
  layout_.sphere_radius = sphere_radius_.data();
  layout_.group_radius = group_radius_.data();
  layout_.group_begin = group_begin_.data();
  layout_.self_pairs = self_pairs_.data();
  layout_.num_box_groups = box_begin_.size() - 1;
  layout_.box_begin = box_begin_.data();
  robots_internal::MotionBoundCoefficients motion = robots_internal::ComputeMotionBounds(desc_);
  group_motion_ = std::move(motion.group);
  pair_motion_ = std::move(motion.pair);
  layout_.group_motion = group_motion_.data();
  layout_.pair_motion = pair_motion_.data();
  if (self_pair_spheres_ != nullptr) {
    const robots_internal::SelfPairSpheres& touching = self_pair_spheres_->touching;
    layout_.pair_row_begin = touching.row_begin.data();
    layout_.pair_rows = touching.rows.data();
    layout_.pair_row_cols = touching.cols.data();
    const robots_internal::SelfPairSpheres& padded = self_pair_spheres_->padded;
    layout_.padded_pair_clearance = static_cast<float>(robots_internal::kPaddedPairClearance);
    layout_.padded_pair_row_begin = padded.row_begin.data();
    layout_.padded_pair_rows = padded.rows.data();
    layout_.padded_pair_row_cols = padded.cols.data();
  }
  layout_.self_kernel = robots_internal::GeneratedSelfKernelFor(layout_);
}

absl::Status RobotModel::Validate(const RobotDescription& d) {
  if (d.lower.size() != d.upper.size() || d.lower.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(d.name, ": ", d.lower.size(), " lower and ",
                                                   d.upper.size(), " upper joint bounds"));
  }
  for (std::size_t j = 0; j < d.lower.size(); ++j) {
    if (!(d.lower[j] <= d.upper[j]) || !std::isfinite(d.lower[j]) || !std::isfinite(d.upper[j])) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": joint ", j, " bounds [", d.lower[j], ", ", d.upper[j], "]"));
    }
  }
  if (d.lower.size() > kMaxRobotDof || d.joint_names.size() != d.lower.size()) {
    return absl::InvalidArgumentError(absl::StrCat(d.name, ": ", d.lower.size(), " joints and ",
                                                   d.joint_names.size(), " joint names (at most ",
                                                   kMaxRobotDof, ")"));
  }
  if (d.spheres.empty() || d.groups.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(d.name, ": no spheres or no groups"));
  }
  for (std::size_t i = 0; i < d.spheres.size(); ++i) {
    if (!(d.spheres[i].radius > 0) || !std::isfinite(d.spheres[i].radius)) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": sphere ", i, " has radius ", d.spheres[i].radius));
    }
  }
  uint32_t next = 0;
  for (const SphereGroup& g : d.groups) {
    if (g.begin != next || g.end <= g.begin || !(g.radius > 0)) {
      return absl::InvalidArgumentError(absl::StrCat(d.name, ": group ", g.name, " [", g.begin,
                                                     ", ", g.end, ") radius ", g.radius));
    }
    next = g.end;
  }
  if (next != d.spheres.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat(d.name, ": groups cover ", next, " of ", d.spheres.size(), " spheres"));
  }
  for (const auto& [a, b] : d.self_collision_pairs) {
    if (a >= b || b >= d.groups.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": bad self-collision pair (", a, ", ", b, ")"));
    }
  }
  if (d.kind != RobotKind::kArm) return absl::OkStatus();
  if (d.links.empty()) return absl::InvalidArgumentError(absl::StrCat(d.name, ": no links"));
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    const LinkInfo& l = d.links[i];
    if (i > 0 && (l.parent < 0 || static_cast<std::size_t>(l.parent) >= i)) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": link ", l.name, " has parent index ", l.parent));
    }
    if (l.dof >= static_cast<int>(d.dof())) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": joint ", l.joint, " drives joint ", l.dof));
    }
  }
  for (const LinkSphere& sp : d.spheres) {
    if (sp.frame < 0 || static_cast<std::size_t>(sp.frame) >= d.links.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": a sphere on link index ", sp.frame));
    }
  }
  for (const SphereGroup& g : d.groups) {
    if (g.frame < 0 || static_cast<std::size_t>(g.frame) >= d.links.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat(d.name, ": group ", g.name, " on link index ", g.frame));
    }
  }
  return absl::OkStatus();
}

namespace {
// The motion of a joint at value v: a rotation about the unit axis
// (Rodrigues) or a translation along it.
LinkPose JointMotion(const LinkInfo& l, double v) {
  LinkPose M;
  const auto& a = l.axis;
  if (l.joint_type == JointType::kPrismatic) {
    for (int k = 0; k < 3; ++k) M.p[k] = v * a[k];
  } else if (l.joint_type != JointType::kFixed) {
    const double c = std::cos(v), s = std::sin(v), t = 1 - c;
    M.R[0][0] = c + t * a[0] * a[0];
    M.R[0][1] = t * a[0] * a[1] - s * a[2];
    M.R[0][2] = t * a[0] * a[2] + s * a[1];
    M.R[1][0] = t * a[1] * a[0] + s * a[2];
    M.R[1][1] = c + t * a[1] * a[1];
    M.R[1][2] = t * a[1] * a[2] - s * a[0];
    M.R[2][0] = t * a[2] * a[0] - s * a[1];
    M.R[2][1] = t * a[2] * a[1] + s * a[0];
    M.R[2][2] = c + t * a[2] * a[2];
  }
  return M;
}
}  // namespace

std::vector<LinkPose> RobotModel::LinkPoses(absl::Span<const float> q) const {
  if (desc_.kind != RobotKind::kArm) {
    LinkPose body;
    body.p[0] = q[0];
    body.p[1] = q[1];
    body.p[2] = desc_.kind == RobotKind::kFlyingSphere ? q[2] : 0.0;
    return {body};
  }
  std::vector<LinkPose> X_BL(desc_.links.size());
  LinkPosesFrom(q, 1, &X_BL);
  return X_BL;
}

void RobotModel::LinkPosesFrom(absl::Span<const float> q, std::size_t first,
                               std::vector<LinkPose>* X_BL) const {
  std::vector<LinkPose>& X = *X_BL;
  for (std::size_t i = std::max<std::size_t>(first, 1); i < desc_.links.size(); ++i) {
    const LinkInfo& l = desc_.links[i];
    const double v = l.dof >= 0 ? q[l.dof] * l.multiplier + l.offset : l.fixed_value;
    X[i] = X[l.parent] * l.X_PJ * JointMotion(l, v);
  }
}

absl::StatusOr<std::vector<LinkPose>> RobotModel::LinkPosesChecked(
    absl::Span<const float> q) const {
  if (absl::Status s = CheckConfiguration(q); !s.ok()) return s;
  return LinkPoses(q);
}

absl::StatusOr<LinkPose> RobotModel::LinkPoseChecked(absl::Span<const float> q,
                                                     const std::string& link) const {
  const int i = desc_.kind == RobotKind::kArm ? desc_.FindLink(link) : (link == "body" ? 0 : -1);
  if (i < 0) {
    return absl::NotFoundError(absl::StrCat(desc_.name, " has no link named '", link, "'"));
  }
  absl::StatusOr<std::vector<LinkPose>> all = LinkPosesChecked(q);
  if (!all.ok()) return all.status();
  return (*all)[i];
}

absl::Status RobotModel::CheckConfiguration(absl::Span<const float> q) const {
  if (q.size() != dof()) {
    return absl::InvalidArgumentError(
        absl::StrCat(desc_.name, ": configuration has ", q.size(), " values, expected ", dof()));
  }
  // The common case first, without a branch per joint (planners check both
  // ends of every motion); the loop below names what is wrong. The bounds
  // are finite (Validate), so these comparisons also reject NaN and +-inf.
  bool inside = true;
  for (std::size_t j = 0; j < q.size(); ++j) {
    inside &= (q[j] >= desc_.lower[j]) & (q[j] <= desc_.upper[j]);
  }
  if (inside) return absl::OkStatus();
  for (std::size_t j = 0; j < q.size(); ++j) {
    const std::string& joint = desc_.joint_names[j];
    if (!std::isfinite(q[j])) {
      return absl::InvalidArgumentError(
          absl::StrCat(desc_.name, ": ", joint, " (index ", j, ") is ", q[j]));
    }
    if (q[j] < desc_.lower[j] || q[j] > desc_.upper[j]) {
      return absl::OutOfRangeError(absl::StrCat(desc_.name, ": ", joint, " (index ", j,
                                                ") = ", q[j], " is outside [", desc_.lower[j], ", ",
                                                desc_.upper[j], "]"));
    }
  }
  return absl::OkStatus();
}

absl::Status RobotModel::CheckBatch(absl::Span<const float> q_soa) const {
  if (q_soa.size() != dof() * kBatchWidth) {
    return absl::InvalidArgumentError(absl::StrCat(
        desc_.name, ": batch has ", q_soa.size(), " values, expected ", dof(), " x ", kBatchWidth));
  }
  float q[kMaxRobotDof];
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    for (std::size_t j = 0; j < dof(); ++j) q[j] = q_soa[j * kBatchWidth + lane];
    const absl::Status s = CheckConfiguration(absl::MakeConstSpan(q, dof()));
    if (!s.ok()) {
      return absl::Status(s.code(), absl::StrCat("lane ", lane, ": ", s.message()));
    }
  }
  return absl::OkStatus();
}

namespace robots_internal {
namespace {

// n elements at a equal to b, bit for bit.
template <class T, std::size_t N>
bool SameArray(const T* a, std::size_t n, const std::array<T, N>& b) {
  return n == N && (n == 0 || std::memcmp(a, b.data(), n * sizeof(T)) == 0);
}

// Every array a self-collision kernel reads (SelfLayout's members).
template <class Self>
bool SameSelfLayout(const RobotLayout& L) {
  if (L.num_self_pairs != Self::kNumPairs || L.pair_row_begin == nullptr) return false;
  const std::size_t n = L.num_self_pairs, rows = L.pair_row_begin[n];
  return SameArray(L.self_pairs, 2 * n, Self::self_pairs) &&
         SameArray(L.sphere_radius, L.num_spheres, Self::sphere_radius) &&
         SameArray(L.group_radius, L.num_groups, Self::group_radius) &&
         SameArray(L.group_begin, L.num_groups + 1, Self::group_begin) &&
         SameArray(L.pair_row_begin, n + 1, Self::pair_row_begin) &&
         SameArray(L.pair_rows, rows, Self::pair_rows) &&
         SameArray(L.pair_row_cols, rows, Self::pair_row_cols);
}

}  // namespace

// RobotLayout::self_kernel's default (robot_model.h sees only the name).
static_assert(static_cast<int>(ChainKernel::kWalk) == 0, "kWalk is the zero value");

ChainKernel GeneratedSelfKernelFor(const RobotLayout& layout) {
  if (SameSelfLayout<generated_panda59::SelfLayout>(layout)) return ChainKernel::kPanda59;
  if (SameSelfLayout<generated_ur5::SelfLayout>(layout)) return ChainKernel::kUr5;
  if (SameSelfLayout<generated_panda50::SelfLayout>(layout)) return ChainKernel::kPanda50;
  if (SameSelfLayout<generated_panda_covering::SelfLayout>(layout)) {
    return ChainKernel::kPandaCovering;
  }
  return ChainKernel::kWalk;
}

}  // namespace robots_internal
}  // namespace vamrmp
