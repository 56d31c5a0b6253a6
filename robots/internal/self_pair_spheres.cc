#include "robots/internal/self_pair_spheres.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "robots/robot_model.h"

namespace vamrmp {
namespace robots_internal {
namespace {

// A box of the pair's joints and the sphere pairs (i * nb + k) not yet
// proved apart in it.
struct Box {
  std::array<double, kMaxSelfPairJoints> lo{}, hi{};
  std::vector<uint32_t> open;
};

// Sphere centres of spheres [begin, end) in the base frame.
void Centres(const RobotDescription& d, const std::vector<LinkPose>& X_BL, uint32_t begin,
             uint32_t end, std::vector<std::array<double, 3>>* out) {
  out->clear();
  for (uint32_t s = begin; s < end; ++s) {
    const LinkSphere& sp = d.spheres[s];
    out->push_back(X_BL[sp.frame] * std::array<double, 3>{sp.p_F.x, sp.p_F.y, sp.p_F.z});
  }
}

// keep[i * nb + k] = whether sphere a0 + i may touch sphere b0 + k for self
// pair p (see the header for the argument).
std::vector<char> MayTouch(const RobotModel& m, std::size_t p) {
  const RobotDescription& d = m.description();
  const RobotLayout& L = m.layout();
  const std::size_t dof = d.dof();
  const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
  const uint32_t a0 = L.group_begin[a], na = L.group_begin[a + 1] - a0;
  const uint32_t b0 = L.group_begin[b], nb = L.group_begin[b + 1] - b0;
  std::vector<char> keep(std::size_t{na} * nb, 1);
  // The joints that move the pair's spheres relative to each other.
  std::vector<std::size_t> joints;
  for (std::size_t j = 0; j < dof; ++j) {
    if (L.pair_motion[p * dof + j] > 0 && d.upper[j] > d.lower[j]) joints.push_back(j);
  }
  if (joints.size() > static_cast<std::size_t>(kMaxSelfPairJoints)) return keep;
  std::fill(keep.begin(), keep.end(), 0);

  Box root;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    root.lo[k] = d.lower[joints[k]];
    root.hi[k] = d.upper[joints[k]];
  }
  root.open.resize(keep.size());
  for (uint32_t s = 0; s < root.open.size(); ++s) root.open[s] = s;
  std::vector<Box> stack;
  stack.push_back(std::move(root));
  std::vector<float> q(d.lower.begin(), d.lower.end());  // the other joints do not matter
  std::vector<std::array<double, 3>> ca, cb;
  int boxes = 0;
  while (!stack.empty()) {
    Box box = std::move(stack.back());
    stack.pop_back();
    box.open.erase(std::remove_if(box.open.begin(), box.open.end(),
                                  [&](uint32_t s) { return keep[s] != 0; }),
                   box.open.end());
    if (box.open.empty()) continue;
    // Gaps at the box's centre and how much they can shrink inside it.
    double slack = 0;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const std::size_t j = joints[k];
      q[j] = std::clamp(static_cast<float>(0.5 * (box.lo[k] + box.hi[k])), d.lower[j],
                        d.upper[j]);
      const double half = std::max(box.hi[k] - q[j], q[j] - box.lo[k]);
      slack += static_cast<double>(L.pair_motion[p * dof + j]) * half;
    }
    const std::vector<LinkPose> X_BL = m.LinkPoses(q);
    Centres(d, X_BL, a0, a0 + na, &ca);
    Centres(d, X_BL, b0, b0 + nb, &cb);
    std::vector<uint32_t> still;
    for (uint32_t s : box.open) {
      const uint32_t i = s / nb, k = s % nb;
      const double dx = ca[i][0] - cb[k][0], dy = ca[i][1] - cb[k][1], dz = ca[i][2] - cb[k][2];
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) -
                         static_cast<double>(L.sphere_radius[a0 + i]) -
                         static_cast<double>(L.sphere_radius[b0 + k]);
      if (gap <= kSelfPairNear) {
        keep[s] = 1;  // close here: kept (it may touch nearby)
      } else if (gap - slack <= kSelfPairMargin) {
        still.push_back(s);  // not proved apart in the whole box yet
      }
    }
    if (still.empty()) continue;
    if (++boxes > kMaxSelfPairBoxes) {
      for (uint32_t s : still) keep[s] = 1;
      continue;
    }
    // Split the joint whose half-width shrinks the gaps most.
    std::size_t split = 0;
    double widest = -1;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const double w = L.pair_motion[p * dof + joints[k]] * (box.hi[k] - box.lo[k]);
      if (w > widest) widest = w, split = k;
    }
    Box upper = box;
    upper.open = still;
    box.open = std::move(still);
    const double mid = 0.5 * (box.lo[split] + box.hi[split]);
    box.hi[split] = mid;
    upper.lo[split] = mid;
    stack.push_back(std::move(box));
    stack.push_back(std::move(upper));
  }
  return keep;
}

}  // namespace

SelfPairSpheres FindSelfPairSpheres(const RobotModel& m) {
  const RobotLayout& L = m.layout();
  SelfPairSpheres out;
  out.row_begin.push_back(0);
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
    const uint32_t a0 = L.group_begin[a], na = L.group_begin[a + 1] - a0;
    const uint32_t nb = L.group_begin[b + 1] - L.group_begin[b];
    std::vector<char> keep(std::size_t{na} * nb, 1);
    if (m.kind() == RobotKind::kArm && nb <= 64) keep = MayTouch(m, p);
    for (uint32_t i = 0; i < na; ++i) {
      uint64_t bits = 0;
      for (uint32_t k = 0; k < nb && k < 64; ++k) {
        bits |= static_cast<uint64_t>(keep[std::size_t{i} * nb + k] != 0) << k;
      }
      if (nb > 64) bits = ~uint64_t{0};  // every column (the kernel tests such groups whole)
      if (bits == 0) continue;
      out.rows.push_back(a0 + i);
      out.cols.push_back(bits);
    }
    out.row_begin.push_back(static_cast<uint32_t>(out.rows.size()));
  }
  return out;
}

}  // namespace robots_internal
}  // namespace vamrmp
