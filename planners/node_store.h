// The tree nodes of every sampling-based planner, in structure-of-arrays
// form (coordinate j of every node contiguous, so the nearest-neighbour scan
// is a unit-stride loop per dimension the compiler vectorises), with a parent
// and an integer timestep per node; and the one Steer.
//
//   NodeStore tree(space.dimension(), /*reserve=*/1 << 14);
//   tree.Add(start, /*parent=*/-1);                  // space-time: Add(q, -1, t)
//   const int near = tree.Nearest(q_rand);           // or NearestReachable(q, t, kForward)
//
// Steer(from, to, range, space, out) moves at most `range` towards `to`,
// clamped to the bounds of a ConfigurationSampler (planners/sampler.h);
// SteerSpaceTime does the same for (q, t) nodes under the 1/128 rule.
#ifndef VAMRMP_PLANNERS_NODE_STORE_H_
#define VAMRMP_PLANNERS_NODE_STORE_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planners/sampler.h"

namespace vamrmp {

// Which nodes NearestReachable considers.
enum class TimeDirection {
  kForward,   // nodes earlier than t (a start tree: edges go node -> sample)
  kBackward,  // nodes later than t (a goal tree: edges go sample -> node)
};

class NodeStore {
 public:
  NodeStore() = default;
  NodeStore(int dimension, std::size_t reserve) { Init(dimension, reserve); }
  // Empties the store for nodes of `dimension` coordinates; storage for
  // `reserve` nodes is allocated up front (more grow by amortised doubling).
  void Init(int dimension, std::size_t reserve);

  std::size_t size() const { return parent_.size(); }
  bool empty() const { return parent_.empty(); }
  int dimension() const { return dimension_; }
  int parent(std::size_t i) const { return parent_[i]; }
  int64_t time(std::size_t i) const { return time_[i]; }
  float coordinate(std::size_t i, int j) const { return coords_[j][i]; }

  // Adds a node (dimension() floats at q); returns its index. parent -1: a root.
  int Add(const float* q, int parent, int64_t time = 0);
  // Copies node i's coordinates into q.
  void Get(std::size_t i, float* q) const {
    for (int j = 0; j < dimension_; ++j) q[j] = coords_[j][i];
  }
  // The node indices from its root down to `node` (root first).
  std::vector<int> RootPath(int node) const;

  // The node nearest to q by squared Euclidean distance (float); ties go to
  // the lowest index, so the answer does not depend on vectorisation.
  // Requires !empty(). A linear SIMD scan, fused with the minimum: for the
  // trees these planners grow (hundreds to tens of thousands of nodes in 28
  // to 32 dimensions) it beats nanoflann's kd-trees and OMPL's GNAT at every
  // size (planners/node_store_benchmark), with no rebalancing or per-node
  // heap objects.
  int Nearest(const float* q) const;

  // Space-time trees: among the nodes from which (q, t) can be reached under
  // the 1/128 speed rule (kForward: time(i) < t and 128 |q_i - q| <= t -
  // time(i); kBackward: the same with time running the other way), the one
  // nearest by |q_i - q|^2 + (dt / 128)^2 (time measured as the distance a
  // robot could cover in it), in float; ties to the lowest index; -1 if none.
  // The float filter only preselects: check the edge exactly with
  // MotionTimesteps.
  int NearestReachable(const float* q, int64_t t, TimeDirection direction) const;

  // The min(k, size()) nodes nearest to q, nearest first (squared Euclidean
  // distance in float; ties to the lower index), into `out` (roadmaps: the
  // k nearest neighbours of a new vertex).
  void NearestK(const float* q, std::size_t k, std::vector<int>* out) const;

 private:
  // dist_[i] = |node i - q|^2 in float, accumulated coordinate by coordinate
  // (SIMD, dispatched at run time; the same bits on every target).
  void SquaredDistances(const float* q) const;
  // Pointers to the coordinate arrays (refreshed per query: Add may move them).
  const float* const* Columns() const;

  int dimension_ = 0;
  // Coordinate j of node i is coords_[j][i]; the columns hold padded_ >=
  // size() entries, whole vectors for the scan (node_store.cc).
  std::vector<std::vector<float>> coords_;
  std::size_t padded_ = 0;
  std::vector<int> parent_;
  std::vector<int64_t> time_;
  mutable std::vector<float> dist_;
  mutable std::vector<const float*> columns_;
};

// Moves at most `range` (Euclidean, computed in double) from `from` towards
// `to`: if |to - from| <= range, out = to exactly and the result is true;
// otherwise out = from + s (to - from) with s = float(range / |to - from|),
// clamped to the bounds of `space` (rounding must not leave the bounds the
// endpoints obey), and false. `fraction` (optional) gets 1 or range / |to - from|.
// dimension = space.dimension(); out may not alias from or to.
bool Steer(const float* from, const float* to, double range, const ConfigurationSampler& space,
           float* out, double* fraction = nullptr);

// Steer in space-time, from a tree node (q_near, t_near) towards a sample
// (q_s, t_s) that lies in `direction` of it (kForward: t_s > t_near): at
// most `range` in space (Steer), the time taken in proportion to the
// distance covered and rounded up (slower, never faster than the whole
// edge), and at least the 1/128 rule's MotionTimesteps. False when the
// sample is not after (kForward) or before (kBackward) the node, or the
// step cannot obey the speed rule in the time available; otherwise
// (q_new, t_new) is the new node and `reached` tells whether it is the
// sample itself.
bool SteerSpaceTime(const float* q_near, int64_t t_near, const float* q_s, int64_t t_s,
                    TimeDirection direction, double range, const ConfigurationSampler& space,
                    float* q_new, int64_t* t_new, bool* reached);

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_NODE_STORE_H_
