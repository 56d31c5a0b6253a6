#include "robots/robot_model.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "simd/width.h"

namespace vamrmp {
namespace {
// CheckBatch gathers one lane on the stack.
constexpr std::size_t kMaxDof = 64;
}  // namespace

namespace robot_model_internal {
RobotModel Factory::Make(RobotDescription desc) { return RobotModel(std::move(desc)); }
}  // namespace robot_model_internal

RobotModel::RobotModel(RobotDescription desc) : desc_(std::move(desc)) { BuildLayout(); }

// The layout points into this object's own vectors, so copies rebuild it.
RobotModel::RobotModel(const RobotModel& other) : desc_(other.desc_) { BuildLayout(); }
RobotModel& RobotModel::operator=(const RobotModel& other) {
  if (this != &other) {
    desc_ = other.desc_;
    BuildLayout();
  }
  return *this;
}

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
  for (const auto& [a, b] : desc_.self_collision_pairs) {
    self_pairs_.push_back(a);
    self_pairs_.push_back(b);
  }
  layout_.num_spheres = sphere_radius_.size();
  layout_.num_groups = group_radius_.size();
  layout_.num_self_pairs = desc_.self_collision_pairs.size();
  layout_.sphere_radius = sphere_radius_.data();
  layout_.group_radius = group_radius_.data();
  layout_.group_begin = group_begin_.data();
  layout_.self_pairs = self_pairs_.data();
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
  if (d.lower.size() > kMaxDof || d.joint_names.size() != d.lower.size()) {
    return absl::InvalidArgumentError(absl::StrCat(d.name, ": ", d.lower.size(), " joints and ",
                                                   d.joint_names.size(), " joint names (at most ",
                                                   kMaxDof, ")"));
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
  return absl::OkStatus();
}

absl::Status RobotModel::CheckConfiguration(absl::Span<const float> q) const {
  if (q.size() != dof()) {
    return absl::InvalidArgumentError(
        absl::StrCat(desc_.name, ": configuration has ", q.size(), " values, expected ", dof()));
  }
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
  float q[kMaxDof];
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    for (std::size_t j = 0; j < dof(); ++j) q[j] = q_soa[j * kBatchWidth + lane];
    const absl::Status s = CheckConfiguration(absl::MakeConstSpan(q, dof()));
    if (!s.ok()) {
      return absl::Status(s.code(), absl::StrCat("lane ", lane, ": ", s.message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace vamrmp
