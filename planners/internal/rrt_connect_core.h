// The RRT-Connect search shared by the single-robot and the composite
// planner: balanced bidirectional trees in a box-bounded C-space, the direct
// start-goal edge first, extension by a range, greedy connection of the other
// tree. Generic over the edge check so the composite version validates with
// MotionValidation and the single-robot one with RobotMotionValid.
//
//   NodeTree tree;  tree.Init(dim, capacity);
//   absl::Status s = RunRrtConnect(space, start, goal, params, edge_valid, &waypoints, &stats);
#ifndef VAMRMP_PLANNERS_INTERNAL_RRT_CONNECT_CORE_H_
#define VAMRMP_PLANNERS_INTERNAL_RRT_CONNECT_CORE_H_

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "planners/planner.h"
#include "planners/random.h"

namespace vamrmp {
namespace planners_internal {

// Tree nodes in structure-of-arrays form: coordinate j of every node is
// contiguous, so the nearest-neighbour scan is a unit-stride loop per
// dimension that the compiler vectorises. Storage is reserved up front;
// adding a node allocates nothing until the reserve is used up.
class NodeTree {
 public:
  void Init(int dimension, std::size_t reserve) {
    dimension_ = dimension;
    coords_.assign(dimension, {});
    for (std::vector<float>& c : coords_) c.reserve(reserve);
    parent_.clear();
    parent_.reserve(reserve);
    dist_.reserve(reserve);
  }

  std::size_t size() const { return parent_.size(); }
  int dimension() const { return dimension_; }
  int parent(std::size_t i) const { return parent_[i]; }

  int Add(const float* q, int parent) {
    for (int j = 0; j < dimension_; ++j) coords_[j].push_back(q[j]);
    parent_.push_back(parent);
    return static_cast<int>(parent_.size() - 1);
  }

  void Get(std::size_t i, float* q) const {
    for (int j = 0; j < dimension_; ++j) q[j] = coords_[j][i];
  }

  // The node nearest to q (squared Euclidean distance); ties go to the
  // lowest index, so the answer does not depend on the scan's vectorisation.
  // A linear scan: for the trees these planners grow before they solve
  // (hundreds to tens of thousands of nodes) it is a few microseconds, and it
  // needs no rebalancing or per-node heap objects.
  int Nearest(const float* q) const {
    const std::size_t n = size();
    dist_.resize(n);
    float* d = dist_.data();
    {
      const float* c = coords_[0].data();
      const float qj = q[0];
      for (std::size_t i = 0; i < n; ++i) {
        const float e = c[i] - qj;
        d[i] = e * e;
      }
    }
    for (int j = 1; j < dimension_; ++j) {
      const float* c = coords_[j].data();
      const float qj = q[j];
      for (std::size_t i = 0; i < n; ++i) {
        const float e = c[i] - qj;
        d[i] += e * e;
      }
    }
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (d[i] < d[best]) best = i;
    }
    return static_cast<int>(best);
  }

 private:
  int dimension_ = 0;
  std::vector<std::vector<float>> coords_;
  std::vector<int> parent_;
  mutable std::vector<float> dist_;
};

// A box-bounded C-space: the concatenation of the robots' joint bounds.
struct BoxSpace {
  int dimension = 0;
  std::vector<float> lower, upper;

  void Sample(Rng& rng, float* q) const {
    for (int j = 0; j < dimension; ++j) q[j] = rng.Uniform(lower[j], upper[j]);
  }
};

// Moves at most `range` from `from` towards `to` (Euclidean); returns true
// iff `to` itself was reached (then out == to exactly).
inline bool Steer(const BoxSpace& space, const float* from, const float* to, double range,
                  float* out) {
  double d2 = 0;
  for (int j = 0; j < space.dimension; ++j) {
    const double e = static_cast<double>(to[j]) - static_cast<double>(from[j]);
    d2 += e * e;
  }
  if (d2 <= range * range) {
    std::copy(to, to + space.dimension, out);
    return true;
  }
  const float s = static_cast<float>(range / std::sqrt(d2));
  for (int j = 0; j < space.dimension; ++j) {
    // Clamped: rounding must not leave the joint bounds the endpoints obey.
    out[j] = std::clamp(from[j] + s * (to[j] - from[j]), space.lower[j], space.upper[j]);
  }
  return false;
}

struct RrtConnectSettings {
  double range = 1.0;
};

// Runs RRT-Connect from `start` to `goal`. `edge_valid(a, b)` must validate
// the straight motion a -> b in the direction the final path traverses it
// (start-tree edges parent -> child, goal-tree edges child -> parent), so
// the returned path is made of exactly the discretised motions that were
// validated. On success `waypoints` runs from start to goal. `backend_ok()`
// reports a failed backend call (kInternal).
template <class EdgeValid, class BackendOk>
absl::Status RunRrtConnect(const BoxSpace& space, const float* start, const float* goal,
                           const RrtConnectSettings& settings, const PlannerOptions& options,
                           const Deadline& deadline, Rng& rng, EdgeValid&& edge_valid,
                           BackendOk&& backend_ok, std::vector<std::vector<float>>* waypoints,
                           PlannerStats* stats) {
  const int dim = space.dimension;
  waypoints->clear();
  ++stats->iterations;
  if (edge_valid(start, goal)) {
    waypoints->emplace_back(start, start + dim);
    waypoints->emplace_back(goal, goal + dim);
    stats->nodes += 2;
    return absl::OkStatus();
  }
  if (!backend_ok()) return absl::InternalError("a validation call failed");

  // Reserve for the common case; larger trees grow by amortised doubling.
  const std::size_t reserve = std::min<std::size_t>(options.max_nodes, 1 << 14);
  NodeTree trees[2];
  trees[0].Init(dim, reserve);
  trees[1].Init(dim, reserve);
  trees[0].Add(start, -1);
  trees[1].Add(goal, -1);
  // trees[goal_index] holds the goal root; its edges are checked child -> parent.
  int a = 0, b = 1;
  const int goal_index = 1;
  std::vector<float> q_rand(dim), q_near(dim), q_new(dim), q_step(dim), q_cur(dim);

  auto edge = [&](int tree, const float* parent, const float* child) {
    return tree == goal_index ? edge_valid(child, parent) : edge_valid(parent, child);
  };
  auto finish = [&](const absl::Status& s) {
    stats->nodes += trees[0].size() + trees[1].size();
    return s;
  };

  for (;;) {
    if (deadline.Expired()) {
      return finish(absl::DeadlineExceededError(
          absl::StrFormat("time limit reached after %d iterations", stats->iterations)));
    }
    if (options.max_iterations != 0 && stats->iterations >= options.max_iterations) {
      return finish(absl::ResourceExhaustedError(
          absl::StrFormat("iteration cap %d reached", options.max_iterations)));
    }
    if (trees[0].size() + trees[1].size() >= options.max_nodes) {
      return finish(
          absl::ResourceExhaustedError(absl::StrFormat("node cap %d reached", options.max_nodes)));
    }
    ++stats->iterations;
    space.Sample(rng, q_rand.data());
    const int near = trees[a].Nearest(q_rand.data());
    trees[a].Get(near, q_near.data());
    Steer(space, q_near.data(), q_rand.data(), settings.range, q_new.data());
    if (edge(a, q_near.data(), q_new.data())) {
      const int added = trees[a].Add(q_new.data(), near);
      // Greedy connect: grow tree b towards q_new, one range at a time.
      int cur = trees[b].Nearest(q_new.data());
      for (;;) {
        trees[b].Get(cur, q_cur.data());
        const bool reached =
            Steer(space, q_cur.data(), q_new.data(), settings.range, q_step.data());
        if (!edge(b, q_cur.data(), q_step.data())) break;
        cur = trees[b].Add(q_step.data(), cur);
        if (reached) {
          // start chain: root .. added (or cur); goal chain: the other node's
          // parent .. root (the meeting state is in both trees once).
          const int start_tree = goal_index == a ? b : a;
          const int start_node = start_tree == a ? added : cur;
          const int goal_node = start_tree == a ? cur : added;
          std::vector<float> q(dim);
          for (int n = start_node; n >= 0; n = trees[start_tree].parent(n)) {
            trees[start_tree].Get(n, q.data());
            waypoints->push_back(q);
          }
          std::reverse(waypoints->begin(), waypoints->end());
          for (int n = trees[goal_index].parent(goal_node); n >= 0;
               n = trees[goal_index].parent(n)) {
            trees[goal_index].Get(n, q.data());
            waypoints->push_back(q);
          }
          return finish(absl::OkStatus());
        }
        if (trees[0].size() + trees[1].size() >= options.max_nodes || deadline.Expired()) break;
      }
    }
    if (!backend_ok()) return finish(absl::InternalError("a validation call failed"));
    // Balanced trees: always extend the smaller one.
    if (trees[a].size() > trees[b].size()) std::swap(a, b);
  }
}

}  // namespace planners_internal
}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_INTERNAL_RRT_CONNECT_CORE_H_
