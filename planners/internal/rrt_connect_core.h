// The RRT-Connect search shared by the single-robot and the composite
// planner: balanced bidirectional trees in a box-bounded C-space, the direct
// start-goal edge first, extension by a range, greedy connection of the other
// tree. Generic over the edge check so the composite version validates with
// MotionValidation and the single-robot one with RobotMotionValid.
//
//   std::vector<std::vector<float>> waypoints;
//   absl::Status s = RunRrtConnect(ctx, space, start, goal, range, edge_valid, &waypoints);
#ifndef VAMRMP_PLANNERS_INTERNAL_RRT_CONNECT_CORE_H_
#define VAMRMP_PLANNERS_INTERNAL_RRT_CONNECT_CORE_H_

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "planners/node_store.h"
#include "planners/sampler.h"
#include "planners/search_context.h"

namespace vamrmp {
namespace planners_internal {

// Runs RRT-Connect from `start` to `goal` (space.dimension() floats each).
// `edge_valid(a, b)` must validate the straight motion a -> b in the
// direction the final path traverses it (start-tree edges parent -> child,
// goal-tree edges child -> parent), so the returned path is made of exactly
// the discretised motions that were validated. On success `waypoints` runs
// from start to goal. The status is ctx.CheckLimits' when the search stops.
template <class EdgeValid>
absl::Status RunRrtConnect(const SearchContext& ctx, const ConfigurationSampler& space,
                           const float* start, const float* goal, double range,
                           EdgeValid&& edge_valid, std::vector<std::vector<float>>* waypoints) {
  const int dim = space.dimension();
  PlannerStats& stats = ctx.stats();
  waypoints->clear();
  ++stats.iterations;
  if (edge_valid(start, goal)) {
    waypoints->emplace_back(start, start + dim);
    waypoints->emplace_back(goal, goal + dim);
    stats.nodes += 2;
    return absl::OkStatus();
  }

  // Reserve for the common case (most queries end with trees of tens of
  // nodes; reserving 16k cost ~2% of a cage-4 plan and more of a single-arm
  // one in page faults); larger trees grow by amortised doubling.
  const std::size_t reserve = std::min<std::size_t>(ctx.options().max_nodes, 256);
  NodeStore trees[2] = {NodeStore(dim, reserve), NodeStore(dim, reserve)};
  trees[0].Add(start, -1);
  trees[1].Add(goal, -1);
  // trees[goal_index] holds the goal root; its edges are checked child -> parent.
  int a = 0, b = 1;
  const int goal_index = 1;
  std::vector<float> q_rand(dim), q_near(dim), q_new(dim), q_step(dim), q_cur(dim);

  auto edge = [&](int tree, const float* parent, const float* child) {
    return tree == goal_index ? edge_valid(child, parent) : edge_valid(parent, child);
  };
  auto nodes = [&] { return trees[0].size() + trees[1].size(); };
  absl::Status status;
  for (;;) {
    status = ctx.CheckLimits(nodes());
    if (!status.ok()) break;
    ++stats.iterations;
    space.Sample(ctx.rng(), q_rand.data());
    const int near = trees[a].Nearest(q_rand.data());
    trees[a].Get(near, q_near.data());
    Steer(q_near.data(), q_rand.data(), range, space, q_new.data());
    if (edge(a, q_near.data(), q_new.data())) {
      const int added = trees[a].Add(q_new.data(), near);
      // Greedy connect: grow tree b towards q_new, one range at a time.
      int cur = trees[b].Nearest(q_new.data());
      bool connected = false;
      for (;;) {
        trees[b].Get(cur, q_cur.data());
        const bool reached = Steer(q_cur.data(), q_new.data(), range, space, q_step.data());
        if (!edge(b, q_cur.data(), q_step.data())) break;
        cur = trees[b].Add(q_step.data(), cur);
        if (reached) {
          connected = true;
          break;
        }
        if (nodes() >= ctx.options().max_nodes || ctx.deadline().Expired()) break;
      }
      if (connected) {
        // start chain: root .. added (or cur); goal chain: the other node's
        // parent .. root (the meeting state is in both trees once).
        const int start_tree = goal_index == a ? b : a;
        const int start_node = start_tree == a ? added : cur;
        const int goal_node = start_tree == a ? cur : added;
        std::vector<float> q(dim);
        for (const int n : trees[start_tree].RootPath(start_node)) {
          trees[start_tree].Get(n, q.data());
          waypoints->push_back(q);
        }
        for (int n = trees[goal_index].parent(goal_node); n >= 0;
             n = trees[goal_index].parent(n)) {
          trees[goal_index].Get(n, q.data());
          waypoints->push_back(q);
        }
        break;
      }
    }
    // Balanced trees: always extend the smaller one.
    if (trees[a].size() > trees[b].size()) std::swap(a, b);
  }
  stats.nodes += nodes();
  return status;
}

}  // namespace planners_internal
}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_INTERNAL_RRT_CONNECT_CORE_H_
