#include "planners/pp_st_rrt.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "absl/strings/str_format.h"
#include "planners/node_store.h"
#include "planners/sampler.h"
#include "primitives/path.h"
#include "robots/robot_model.h"

namespace vamrmp {
namespace {

// Added to the first time bound so even a robot whose straight path is
// tiny gets room to wait for others.
constexpr int64_t kBoundSlack = 64;

// A space-time tree: the start tree grows forward in time from (q_start, 0),
// a goal tree backward from its goal roots.
struct SpaceTimeTree {
  NodeStore nodes;
  // The start tree (edges go forward in time from the parent); otherwise a
  // goal tree (edges go from the child forward to the parent).
  bool forward = true;

  TimeDirection direction() const {
    return forward ? TimeDirection::kForward : TimeDirection::kBackward;
  }
};

int Timesteps(const float* a, const float* b, int dim) {
  return MotionTimesteps({a, std::size_t(dim)}, {b, std::size_t(dim)});
}

// One robot's space-time search against the paths of the robots planned
// before it.
class StRrt {
 public:
  StRrt(const PpStRrtParams& params, const SearchContext& ctx, int robot,
        const std::vector<int>& others, const std::vector<const RobotPath*>& others_paths)
      : params_(params),
        ctx_(ctx),
        backend_(ctx.backend()),
        stats_(&ctx.stats()),
        robot_(robot),
        others_(others),
        others_paths_(others_paths),
        space_(ConfigurationSampler::ForRobot(ctx.team().model(robot))),
        dim_(space_.dimension()),
        segment_(dim_) {}

  // On success `path` runs from start at t = 0 to goal at its last state.
  absl::Status Plan(const std::vector<float>& start, const std::vector<float>& goal,
                    RobotPath* path) {
    start_ = start.data();
    goal_ = goal.data();
    // The last timestep at which a higher-priority robot moves; after it
    // everyone before this robot is parked.
    int64_t t_parked = 0;
    for (const RobotPath* p : others_paths_) {
      t_parked = std::max<int64_t>(t_parked, static_cast<int64_t>(p->size()) - 1);
    }
    const int64_t t_min = Timesteps(start_, goal_, dim_);
    absl::StatusOr<int64_t> t_wait = EarliestGoalArrival(t_parked);
    if (!t_wait.ok()) return t_wait.status();
    const int64_t t_lo = std::max(t_min, *t_wait);

    // Direct motion first: straight to the goal at the earliest arrival
    // the goal admits (a wait in place is the same edge, slower).
    ++stats_->iterations;
    if (EdgeValid(start_, 0, goal_, t_lo)) {
      stats_->nodes += 2;
      path->AssignMotion(start_, goal_, static_cast<int>(t_lo));
      return absl::OkStatus();
    }

    const std::size_t reserve = std::min<std::size_t>(ctx_.options().max_nodes, 1 << 13);
    trees_[0].nodes.Init(dim_, reserve);
    trees_[0].forward = true;
    trees_[1].nodes.Init(dim_, reserve);
    trees_[1].forward = false;
    trees_[0].nodes.Add(start_, -1, 0);
    int64_t bound_lo = t_lo;  // goal roots of the next batch go in [bound_lo, bound]
    int64_t bound =
        static_cast<int64_t>(std::ceil(params_.initial_bound_factor * static_cast<double>(t_lo))) +
        kBoundSlack;
    const int64_t max_bound =
        static_cast<int64_t>(std::ceil(params_.max_bound_factor * static_cast<double>(bound)));
    AddGoalRoots(bound_lo, bound);
    int a = 0, b = 1;
    std::vector<float> q_s(dim_), q_near(dim_), q_new(dim_);
    int batch = 0;
    absl::Status status;
    for (;;) {
      status = Limits();
      if (!status.ok()) break;
      if (++batch > params_.batch_iterations && bound < max_bound) {
        // ST-RRT's batches: open a later time range and root goals in it.
        batch = 0;
        const int64_t grown = std::min(
            max_bound,
            static_cast<int64_t>(std::ceil(params_.bound_growth * static_cast<double>(bound))));
        bound_lo = bound + 1;
        bound = std::max(grown, bound + 1);
        AddGoalRoots(bound_lo, bound);
      }
      ++stats_->iterations;
      int64_t t_s = 0;
      if (!Sample(bound, q_s.data(), &t_s)) continue;
      int added = -1;
      NodeStore& tree_a = trees_[a].nodes;
      if (!tree_a.empty()) {
        const int near = tree_a.NearestReachable(q_s.data(), t_s, trees_[a].direction());
        if (near >= 0) {
          int64_t t_new = 0;
          tree_a.Get(near, q_near.data());
          bool reached = false;
          if (SpaceTimeSteer(trees_[a], near, q_near.data(), q_s.data(), t_s, q_new.data(),
                             &t_new, &reached) &&
              TreeEdgeValid(trees_[a], q_near.data(), tree_a.time(near), q_new.data(), t_new)) {
            added = tree_a.Add(q_new.data(), near, t_new);
          }
        }
      }
      if (added >= 0) {
        int start_node = -1, goal_node = -1;
        if (Connect(b, a, added, &start_node, &goal_node)) {
          *path = Extract(start_node, goal_node);
          break;
        }
      }
      if (trees_[a].nodes.size() > trees_[b].nodes.size()) std::swap(a, b);
    }
    stats_->nodes += Nodes();
    return status;
  }

 private:
  std::size_t Nodes() const { return trees_[0].nodes.size() + trees_[1].nodes.size(); }

  absl::Status Limits() const {
    absl::Status s = ctx_.CheckLimits(Nodes());
    if (s.ok()) return s;
    return absl::Status(s.code(), absl::StrFormat("%s while planning robot %d", s.message(), robot_));
  }

  // The earliest timestep from which the robot can wait at its goal until
  // t_parked without a collision. Waiting from t is valid iff waiting from
  // any later t is, so bisection finds it in log2(t_parked) checks.
  absl::StatusOr<int64_t> EarliestGoalArrival(int64_t t_parked) {
    if (!WaitValid(t_parked, t_parked)) {
      if (absl::Status s = ctx_.BackendStatus(); !s.ok()) return s;
      return absl::FailedPreconditionError(absl::StrFormat(
          "robot %d's goal collides with the environment or a parked higher-priority robot at "
          "timestep %d (priority order infeasible)",
          robot_, t_parked));
    }
    int64_t lo = 0, hi = t_parked;  // invariant: waiting from hi is valid
    if (WaitValid(0, t_parked)) return 0;
    while (hi - lo > 1) {  // waiting from lo is invalid
      const int64_t mid = lo + (hi - lo) / 2;
      (WaitValid(mid, t_parked) ? hi : lo) = mid;
    }
    if (absl::Status s = ctx_.BackendStatus(); !s.ok()) return s;
    return hi;
  }

  bool WaitValid(int64_t from, int64_t to) {
    segment_.Clear();
    segment_.AppendCopies(goal_, static_cast<std::size_t>(to - from + 1));
    return Validate(from);
  }

  // Validates segment_, whose state k is at timestep t0 + k.
  bool Validate(int64_t t0) {
    if (others_.empty()) return backend_.RobotMotionValid(robot_, segment_);
    return backend_.PrioritizedMotionValid(robot_, segment_, static_cast<std::size_t>(t0), others_,
                                           others_paths_);
  }

  // The edge (q1, t1) -> (q2, t2), t1 < t2, under the speed rule.
  bool EdgeValid(const float* q1, int64_t t1, const float* q2, int64_t t2) {
    const int64_t dt = t2 - t1;
    if (dt < 1 || Timesteps(q1, q2, dim_) > dt) return false;
    segment_.AssignMotion(q1, q2, static_cast<int>(dt));
    return Validate(t1);
  }

  // An edge between a tree node and a new state, in the direction of time.
  bool TreeEdgeValid(const SpaceTimeTree& tree, const float* q_node, int64_t t_node,
                     const float* q_new, int64_t t_new) {
    return tree.forward ? EdgeValid(q_node, t_node, q_new, t_new)
                          : EdgeValid(q_new, t_new, q_node, t_node);
  }

  // Goal roots at random timesteps in [lo, hi] (all of them waiting-valid,
  // lo being at least the earliest valid arrival).
  void AddGoalRoots(int64_t lo, int64_t hi) {
    for (int k = 0; k < params_.goal_roots_per_batch; ++k) {
      trees_[1].nodes.Add(goal_, -1, ctx_.rng().UniformInt(lo, hi));
    }
  }

  // A state in bounds at a timestep in [1, bound] that is reachable from
  // the start and from which the goal is reachable by `bound`.
  bool Sample(int64_t bound, float* q, int64_t* t) {
    for (int attempt = 0; attempt < params_.sample_attempts; ++attempt) {
      space_.Sample(ctx_.rng(), q);
      *t = ctx_.rng().UniformInt(1, bound);
      if (Timesteps(start_, q, dim_) <= *t && Timesteps(q, goal_, dim_) <= bound - *t) return true;
    }
    return false;
  }

  // From node (q_near, t_near) of `tree` towards (q_s, t_s): at most `range`
  // in space, time scaled in proportion (rounded up: slower, never faster
  // than the full edge). `reached` iff the result is (q_s, t_s) itself.
  bool SpaceTimeSteer(const SpaceTimeTree& tree, int near, const float* q_near, const float* q_s,
                      int64_t t_s, float* q_new, int64_t* t_new, bool* reached) const {
    return SteerSpaceTime(q_near, tree.nodes.time(near), q_s, t_s, tree.direction(),
                          params_.range, space_, q_new, t_new, reached);
  }

  // Grows tree `b` greedily towards node `target` of tree `a`. On reaching
  // it, returns the meeting node in the start tree and in the goal tree.
  bool Connect(int b, int a, int target, int* start_node, int* goal_node) {
    std::vector<float>& q_target = q_target_;
    std::vector<float>& q_cur = q_cur_;
    std::vector<float>& q_new = q_step_;
    q_target.resize(dim_);
    q_cur.resize(dim_);
    q_new.resize(dim_);
    const NodeStore& tree_a = trees_[a].nodes;
    NodeStore& tree_b = trees_[b].nodes;
    tree_a.Get(target, q_target.data());
    const int64_t t_target = tree_a.time(target);
    int cur = tree_b.NearestReachable(q_target.data(), t_target, trees_[b].direction());
    if (cur < 0) return false;
    for (;;) {
      tree_b.Get(cur, q_cur.data());
      int64_t t_new = 0;
      bool reached = false;
      if (!SpaceTimeSteer(trees_[b], cur, q_cur.data(), q_target.data(), t_target, q_new.data(),
                          &t_new, &reached) ||
          !TreeEdgeValid(trees_[b], q_cur.data(), tree_b.time(cur), q_new.data(), t_new)) {
        return false;
      }
      cur = tree_b.Add(q_new.data(), cur, t_new);
      if (reached) {
        *start_node = trees_[b].forward ? cur : target;
        *goal_node = trees_[b].forward ? target : cur;
        return true;
      }
      if (Nodes() >= ctx_.options().max_nodes || ctx_.deadline().Expired()) return false;
    }
  }

  // Start root .. start_node (= goal_node's state) .. goal root, on the grid.
  RobotPath Extract(int start_node, int goal_node) const {
    const NodeStore& start_tree = trees_[0].nodes;
    const NodeStore& goal_tree = trees_[1].nodes;
    std::vector<float> q(dim_);
    RobotPath path(dim_);
    int64_t t_prev = 0;
    auto append = [&](const NodeStore& tree, int n) {
      tree.Get(n, q.data());
      if (path.empty()) {
        path.Append(q.data());
      } else {
        path.AppendMotion(q.data(), static_cast<int>(tree.time(n) - t_prev));
      }
      t_prev = tree.time(n);
    };
    for (const int n : start_tree.RootPath(start_node)) append(start_tree, n);
    for (int n = goal_tree.parent(goal_node); n >= 0; n = goal_tree.parent(n)) {
      append(goal_tree, n);
    }
    return path;
  }

  const PpStRrtParams& params_;
  const SearchContext& ctx_;
  MeteredBackend& backend_;
  PlannerStats* stats_;
  const int robot_;
  const std::vector<int>& others_;
  const std::vector<const RobotPath*>& others_paths_;
  const ConfigurationSampler space_;
  const int dim_;
  const float* start_ = nullptr;
  const float* goal_ = nullptr;
  RobotPath segment_;  // the motion being validated, refilled in place
  SpaceTimeTree trees_[2];
  std::vector<float> q_target_, q_cur_, q_step_;
};

}  // namespace

absl::Status CheckPpStRrtParams(const PpStRrtParams& p) {
  if (!(p.range > 0)) {
    return absl::InvalidArgumentError(absl::StrFormat("range must be positive, got %f", p.range));
  }
  if (p.batch_iterations < 1 || p.goal_roots_per_batch < 1 || p.sample_attempts < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "batch_iterations (%d), goal_roots_per_batch (%d) and sample_attempts (%d) must be "
        "positive",
        p.batch_iterations, p.goal_roots_per_batch, p.sample_attempts));
  }
  if (!(p.initial_bound_factor >= 1) || !(p.bound_growth > 1) || !(p.max_bound_factor >= 1)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "initial_bound_factor (%f) and max_bound_factor (%f) must be >= 1, bound_growth (%f) > 1",
        p.initial_bound_factor, p.max_bound_factor, p.bound_growth));
  }
  return absl::OkStatus();
}

std::vector<int> SamplePriorityOrder(const Team& team, Rng& rng) {
  std::vector<int> order(team.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  // Fisher-Yates with our own draws: std::shuffle's sequence differs
  // between standard libraries.
  for (std::size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[rng.UniformInt(0, static_cast<int64_t>(i) - 1)]);
  }
  std::stable_partition(order.begin(), order.end(),
                        [&](int r) { return team.model(r).kind() == RobotKind::kPanda; });
  return order;
}

absl::Status PpStRrtPlanner::DoCheckParams() const { return CheckPpStRrtParams(params_); }

absl::Status PpStRrtPlanner::DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                                    PathSet* result) {
  const Team& team = *problem.team;
  const std::vector<int> order = SamplePriorityOrder(team, ctx.rng());
  PathSet paths;
  for (std::size_t i = 0; i < team.size(); ++i) paths.emplace_back(team.dimensions()[i]);
  std::vector<int> planned;
  std::vector<const RobotPath*> planned_paths;
  for (const int robot : order) {
    StRrt search(params_, ctx, robot, planned, planned_paths);
    absl::Status s = search.Plan(problem.start[robot], problem.goal[robot], &paths[robot]);
    if (!s.ok()) {
      return absl::Status(
          s.code(), absl::StrFormat("%s (robot %d is number %d of %d in the priority order)",
                                    s.message(), robot, planned.size() + 1, order.size()));
    }
    planned.push_back(robot);
    planned_paths.push_back(&paths[robot]);
  }
  *result = std::move(paths);
  return absl::OkStatus();
}

}  // namespace vamrmp
