#include "robots/internal/self_pair_spheres.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <map>
#include <utility>
#include <vector>

#include "robots/robot_model.h"

namespace vamrmp {
namespace robots_internal {
namespace {

// A box of a joint set and the sphere pairs (indices into the set's items)
// not yet proved apart in it.
struct Box {
  std::array<double, kMaxSelfPairJoints> lo{}, hi{};
  std::vector<uint32_t> open;
};

// A sphere pair of a self pair: spheres i and k, and the self pair's
// position in the set (for its motion bound).
struct Item {
  uint32_t i, k, pair;
};

// The joints that move self pair p's spheres relative to each other.
std::vector<std::size_t> PairJoints(const RobotModel& m, std::size_t p) {
  const RobotDescription& d = m.description();
  std::vector<std::size_t> joints;
  for (std::size_t j = 0; j < d.dof(); ++j) {
    if (m.layout().pair_motion[p * d.dof() + j] > 0 && d.upper[j] > d.lower[j]) {
      joints.push_back(j);
    }
  }
  return joints;
}

// Clears keep[p][i * nb + k] for the sphere pairs of the self pairs
// `pairs`, all moved by the same joints, that stay more than `clearance`
// apart throughout the joint bounds (see the header for the argument). The
// pairs share their boxes: each box costs one FK, whatever the number of
// pairs.
void DropApart(const RobotModel& m, const std::vector<std::size_t>& joints,
               const std::vector<std::size_t>& pairs, double clearance,
               std::vector<std::vector<char>>* keep) {
  const RobotDescription& d = m.description();
  const RobotLayout& L = m.layout();
  const std::size_t dof = d.dof();
  std::vector<Item> items;
  for (uint32_t n = 0; n < pairs.size(); ++n) {
    const std::size_t p = pairs[n];
    const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
    for (uint32_t i = L.group_begin[a]; i < L.group_begin[a + 1]; ++i) {
      for (uint32_t k = L.group_begin[b]; k < L.group_begin[b + 1]; ++k) items.push_back({i, k, n});
    }
  }
  std::vector<char> close(items.size(), 0);  // within kSelfPairNear somewhere
  Box root;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    root.lo[k] = d.lower[joints[k]];
    root.hi[k] = d.upper[joints[k]];
  }
  root.open.resize(items.size());
  for (uint32_t t = 0; t < root.open.size(); ++t) root.open[t] = t;
  // Breadth first, so that a budget run out leaves the sphere pairs open in
  // boxes of one size everywhere, not all those beside one deep corner.
  std::deque<Box> queue;
  queue.push_back(std::move(root));
  std::vector<float> q(d.lower.begin(), d.lower.end());  // the other joints do not matter
  std::vector<std::array<double, 3>> c(d.spheres.size());
  std::vector<double> slack(pairs.size());
  int boxes = 0;
  while (!queue.empty()) {
    Box box = std::move(queue.front());
    queue.pop_front();
    box.open.erase(std::remove_if(box.open.begin(), box.open.end(),
                                  [&](uint32_t t) { return close[t] != 0; }),
                   box.open.end());
    if (box.open.empty()) continue;
    // The gaps at the box's centre, and how much each pair's can shrink
    // inside it.
    std::array<double, kMaxSelfPairJoints> half{};
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const std::size_t j = joints[k];
      q[j] = std::clamp(static_cast<float>(0.5 * (box.lo[k] + box.hi[k])), d.lower[j],
                        d.upper[j]);
      half[k] = std::max(box.hi[k] - q[j], q[j] - box.lo[k]);
    }
    for (std::size_t n = 0; n < pairs.size(); ++n) {
      slack[n] = 0;
      for (std::size_t k = 0; k < joints.size(); ++k) {
        slack[n] += static_cast<double>(L.pair_motion[pairs[n] * dof + joints[k]]) * half[k];
      }
    }
    const std::vector<LinkPose> X_BL = m.LinkPoses(q);
    for (std::size_t s = 0; s < d.spheres.size(); ++s) {
      const Vector3& p = d.spheres[s].p_F;
      c[s] = X_BL[d.spheres[s].frame] * std::array<double, 3>{p.x, p.y, p.z};
    }
    std::vector<uint32_t> still;
    for (uint32_t t : box.open) {
      const Item& it = items[t];
      const double dx = c[it.i][0] - c[it.k][0], dy = c[it.i][1] - c[it.k][1];
      const double dz = c[it.i][2] - c[it.k][2];
      // Less the clearance: a pair within it counts as touching.
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) -
                         static_cast<double>(L.sphere_radius[it.i]) -
                         static_cast<double>(L.sphere_radius[it.k]) - clearance;
      if (gap <= kSelfPairNear) {
        close[t] = 1;  // kept (it may come within the clearance nearby)
      } else if (gap - slack[it.pair] <= kSelfPairMargin) {
        still.push_back(t);  // not proved apart in the whole box yet
      }
    }
    if (still.empty()) continue;
    if (++boxes > kMaxSelfPairBoxes) {
      for (uint32_t t : still) close[t] = 1;
      continue;
    }
    // Split the joint whose half-width shrinks the gaps most.
    std::size_t split = 0;
    double widest = -1;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      double coef = 0;
      for (std::size_t p : pairs) coef = std::max<double>(coef, L.pair_motion[p * dof + joints[k]]);
      const double w = coef * (box.hi[k] - box.lo[k]);
      if (w > widest) widest = w, split = k;
    }
    Box upper = box;
    upper.open = still;
    box.open = std::move(still);
    const double mid = 0.5 * (box.lo[split] + box.hi[split]);
    box.hi[split] = mid;
    upper.lo[split] = mid;
    queue.push_back(std::move(box));
    queue.push_back(std::move(upper));
  }
  for (std::size_t t = 0; t < items.size(); ++t) {
    if (close[t] != 0) continue;
    const Item& it = items[t];
    const std::size_t p = pairs[it.pair];
    const uint32_t a0 = L.group_begin[L.self_pairs[2 * p]];
    const uint32_t b0 = L.group_begin[L.self_pairs[2 * p + 1]];
    const uint32_t nb = L.group_begin[L.self_pairs[2 * p + 1] + 1] - b0;
    (*keep)[p][std::size_t{it.i - a0} * nb + (it.k - b0)] = 0;
  }
}

}  // namespace

SelfPairSpheres FindSelfPairSpheres(const RobotModel& m, double clearance) {
  const RobotLayout& L = m.layout();
  auto size = [&](uint32_t g) { return L.group_begin[g + 1] - L.group_begin[g]; };
  std::vector<std::vector<char>> keep(L.num_self_pairs);
  std::map<std::vector<std::size_t>, std::vector<std::size_t>> by_joints;
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    const uint32_t nb = size(L.self_pairs[2 * p + 1]);
    keep[p].assign(std::size_t{size(L.self_pairs[2 * p])} * nb, 1);
    if (m.kind() != RobotKind::kArm || nb > 64) continue;
    std::vector<std::size_t> joints = PairJoints(m, p);
    if (joints.size() <= static_cast<std::size_t>(kMaxSelfPairJoints)) {
      by_joints[std::move(joints)].push_back(p);
    }
  }
  for (const auto& [joints, pairs] : by_joints) DropApart(m, joints, pairs, clearance, &keep);

  SelfPairSpheres out;
  out.row_begin.push_back(0);
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    const uint32_t a0 = L.group_begin[L.self_pairs[2 * p]], na = size(L.self_pairs[2 * p]);
    const uint32_t nb = size(L.self_pairs[2 * p + 1]);
    for (uint32_t i = 0; i < na; ++i) {
      uint64_t bits = 0;
      for (uint32_t k = 0; k < nb && k < 64; ++k) {
        bits |= static_cast<uint64_t>(keep[p][std::size_t{i} * nb + k] != 0) << k;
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

SelfPairLists FindSelfPairLists(const RobotModel& m) {
  return {FindSelfPairSpheres(m), FindSelfPairSpheres(m, kPaddedPairClearance)};
}

}  // namespace robots_internal
}  // namespace vamrmp
