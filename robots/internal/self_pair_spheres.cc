#include "robots/internal/self_pair_spheres.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <utility>
#include <vector>

#include "robots/robot_model.h"

namespace vamrmp {
namespace robots_internal {
namespace {

// A sphere pair (an index into the set's items) not yet proved apart in a
// box, and the clearances (bits: indices into those proved for) it is
// still open for there.
using OpenPair = std::pair<uint32_t, uint32_t>;

// Drops the pairs open for no clearance any more.
void DropSettled(std::vector<OpenPair>* open) {
  open->erase(
      std::remove_if(open->begin(), open->end(), [](const OpenPair& o) { return o.second == 0; }),
      open->end());
}

// A box of a joint set and its open sphere pairs.
struct Box {
  std::array<double, kMaxSelfPairJoints> lo{}, hi{};
  std::vector<OpenPair> open;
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

// For each clearance c = clearances[n], clears keep[n][p][i * nb + k] for
// the sphere pairs of the self pairs `pairs`, all moved by the same joints,
// that stay more than c apart throughout the joint bounds (see the header
// for the argument). The pairs and the clearances share their boxes: each
// box costs one FK, whatever the number of pairs and clearances. Each
// clearance's proof visits the boxes it would visit alone and has its own
// budget, so its answer is the one of proving it alone.
void DropApart(const RobotModel& m, const std::vector<std::size_t>& joints,
               const std::vector<std::size_t>& pairs, const std::vector<double>& clearances,
               std::vector<std::vector<std::vector<char>>>* keep) {
  const RobotDescription& d = m.description();
  const RobotLayout& L = m.layout();
  const std::size_t dof = d.dof();
  const std::size_t num_clearances = clearances.size();
  std::vector<Item> items;
  std::vector<char> used(d.spheres.size(), 0);
  for (uint32_t n = 0; n < pairs.size(); ++n) {
    const std::size_t p = pairs[n];
    const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
    for (uint32_t i = L.group_begin[a]; i < L.group_begin[a + 1]; ++i) {
      for (uint32_t k = L.group_begin[b]; k < L.group_begin[b + 1]; ++k) {
        items.push_back({i, k, n});
        used[i] = used[k] = 1;
      }
    }
  }
  // Only the spheres of these pairs are placed at a box's centre.
  std::vector<uint32_t> spheres;
  for (uint32_t s = 0; s < used.size(); ++s) {
    if (used[s] != 0) spheres.push_back(s);
  }
  // close[n][t]: item t within kSelfPairNear of clearance n somewhere.
  std::vector<std::vector<char>> close(num_clearances, std::vector<char>(items.size(), 0));
  Box root;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    root.lo[k] = d.lower[joints[k]];
    root.hi[k] = d.upper[joints[k]];
  }
  const uint32_t all_clearances = (uint32_t{1} << num_clearances) - 1;
  root.open.resize(items.size());
  for (uint32_t t = 0; t < root.open.size(); ++t) root.open[t] = {t, all_clearances};
  // Breadth first, so that a budget run out leaves the sphere pairs open in
  // boxes of one size everywhere, not all those beside one deep corner.
  std::deque<Box> queue;
  queue.push_back(std::move(root));
  std::vector<float> q(d.lower.begin(), d.lower.end());  // the other joints do not matter
  // The links before the first one these joints move keep their poses.
  std::size_t first_moved = d.links.size();
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    const int dof_i = d.links[i].dof;
    if (dof_i >= 0 &&
        std::find(joints.begin(), joints.end(), static_cast<std::size_t>(dof_i)) != joints.end()) {
      first_moved = i;
      break;
    }
  }
  std::vector<LinkPose> X_BL = m.LinkPoses(q);
  std::vector<std::array<double, 3>> c(d.spheres.size());
  // motion[n][k]: pair n's motion bound per unit of joint k; fastest[k],
  // the largest over the pairs.
  std::vector<std::array<double, kMaxSelfPairJoints>> motion(pairs.size());
  std::array<double, kMaxSelfPairJoints> fastest{};
  for (std::size_t n = 0; n < pairs.size(); ++n) {
    for (std::size_t k = 0; k < joints.size(); ++k) {
      motion[n][k] = L.pair_motion[pairs[n] * dof + joints[k]];
      fastest[k] = std::max(fastest[k], motion[n][k]);
    }
  }
  std::vector<double> slack(pairs.size());
  std::vector<int> boxes(num_clearances, 0);
  while (!queue.empty()) {
    Box box = std::move(queue.front());
    queue.pop_front();
    for (auto& [t, bits] : box.open) {
      for (std::size_t n = 0; n < num_clearances; ++n) {
        if (close[n][t] != 0) bits &= ~(uint32_t{1} << n);
      }
    }
    DropSettled(&box.open);
    if (box.open.empty()) continue;
    // The box's centre, and how far the joints reach from it.
    std::array<double, kMaxSelfPairJoints> half{};
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const std::size_t j = joints[k];
      q[j] = std::clamp(static_cast<float>(0.5 * (box.lo[k] + box.hi[k])), d.lower[j],
                        d.upper[j]);
      half[k] = std::max(box.hi[k] - q[j], q[j] - box.lo[k]);
    }
    // How much each pair's gap can shrink inside the box.
    for (std::size_t n = 0; n < pairs.size(); ++n) {
      slack[n] = 0;
      for (std::size_t k = 0; k < joints.size(); ++k) slack[n] += motion[n][k] * half[k];
    }
    m.LinkPosesFrom(q, first_moved, &X_BL);
    for (uint32_t s : spheres) {
      const Vector3& p = d.spheres[s].p_F;
      c[s] = X_BL[d.spheres[s].frame] * std::array<double, 3>{p.x, p.y, p.z};
    }
    std::vector<OpenPair> still;
    uint32_t still_bits = 0;  // the clearances some pair is still open for
    for (const auto& [t, bits] : box.open) {
      const Item& it = items[t];
      const double dx = c[it.i][0] - c[it.k][0], dy = c[it.i][1] - c[it.k][1];
      const double dz = c[it.i][2] - c[it.k][2];
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) -
                         static_cast<double>(L.sphere_radius[it.i]) -
                         static_cast<double>(L.sphere_radius[it.k]);
      uint32_t open = 0;
      for (std::size_t n = 0; n < num_clearances; ++n) {
        if ((bits >> n & 1) == 0) continue;
        // Less the clearance: a pair within it counts as touching.
        const double gap_n = gap - clearances[n];
        if (gap_n <= kSelfPairNear) {
          close[n][t] = 1;  // kept (it may come within the clearance nearby)
        } else if (gap_n - slack[it.pair] <= kSelfPairMargin) {
          open |= uint32_t{1} << n;  // not proved apart in the whole box yet
        }
      }
      if (open != 0) still.emplace_back(t, open);
      still_bits |= open;
    }
    for (std::size_t n = 0; n < num_clearances; ++n) {
      if ((still_bits >> n & 1) == 0 || ++boxes[n] <= kMaxSelfPairBoxes) continue;
      // Clearance n's budget is spent: its open pairs are kept.
      for (auto& [t, open] : still) {
        if ((open >> n & 1) == 0) continue;
        close[n][t] = 1;
        open &= ~(uint32_t{1} << n);
      }
    }
    DropSettled(&still);
    if (still.empty()) continue;
    // Split the joint whose half-width shrinks the gaps most.
    std::size_t split = 0;
    double widest = -1;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const double w = fastest[k] * (box.hi[k] - box.lo[k]);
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
  for (std::size_t n = 0; n < num_clearances; ++n) {
    for (std::size_t t = 0; t < items.size(); ++t) {
      if (close[n][t] != 0) continue;
      const Item& it = items[t];
      const std::size_t p = pairs[it.pair];
      const uint32_t a0 = L.group_begin[L.self_pairs[2 * p]];
      const uint32_t b0 = L.group_begin[L.self_pairs[2 * p + 1]];
      const uint32_t nb = L.group_begin[L.self_pairs[2 * p + 1] + 1] - b0;
      (*keep)[n][p][std::size_t{it.i - a0} * nb + (it.k - b0)] = 0;
    }
  }
}

// The sphere pairs kept (keep[p][i * nb + k], as DropApart clears them)
// as rows and column bits.
SelfPairSpheres ListKept(const RobotLayout& L, const std::vector<std::vector<char>>& keep) {
  SelfPairSpheres out;
  out.row_begin.push_back(0);
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
    const uint32_t a0 = L.group_begin[a], na = L.group_begin[a + 1] - a0;
    const uint32_t nb = L.group_begin[b + 1] - L.group_begin[b];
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

}  // namespace

SelfPairLists FindSelfPairLists(const RobotModel& m) {
  const RobotLayout& L = m.layout();
  auto size = [&](uint32_t g) { return L.group_begin[g + 1] - L.group_begin[g]; };
  const std::vector<double> clearances = {0.0, kPaddedPairClearance};
  // keep[n][p]: clearance n's, self pair p's.
  std::vector<std::vector<std::vector<char>>> keep(
      clearances.size(), std::vector<std::vector<char>>(L.num_self_pairs));
  std::map<std::vector<std::size_t>, std::vector<std::size_t>> by_joints;
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    const uint32_t nb = size(L.self_pairs[2 * p + 1]);
    for (auto& k : keep) k[p].assign(std::size_t{size(L.self_pairs[2 * p])} * nb, 1);
    if (m.kind() != RobotKind::kArm || nb > 64) continue;
    std::vector<std::size_t> joints = PairJoints(m, p);
    if (joints.size() <= static_cast<std::size_t>(kMaxSelfPairJoints)) {
      by_joints[std::move(joints)].push_back(p);
    }
  }
  for (const auto& [joints, pairs] : by_joints) DropApart(m, joints, pairs, clearances, &keep);
  return {ListKept(L, keep[0]), ListKept(L, keep[1])};
}

}  // namespace robots_internal
}  // namespace vamrmp
