#include "planners/pp_st_rrt.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "absl/strings/str_format.h"
#include "planners/internal/discretise.h"
#include "primitives/path.h"
#include "robots/robot_model.h"

namespace vamrmp {
namespace {

// Added to the first time bound so even a robot whose straight path is
// tiny gets room to wait for others.
constexpr int64_t kBoundSlack = 64;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kStepsPerUnitSquared = float(kTimestepsPerUnit * kTimestepsPerUnit);

// A space-time tree in structure-of-arrays form (see NodeTree in
// internal/rrt_connect_core.h): coordinate j of every node contiguous, plus
// the node's timestep and parent.
class SpaceTimeTree {
 public:
  // `forward`: the start tree (edges go forward in time from the parent);
  // otherwise a goal tree (edges go from the child forward to the parent).
  void Init(int dimension, bool forward, std::size_t reserve) {
    dimension_ = dimension;
    forward_ = forward;
    coords_.assign(dimension, {});
    for (std::vector<float>& c : coords_) c.reserve(reserve);
    t_.clear();
    t_.reserve(reserve);
    parent_.clear();
    parent_.reserve(reserve);
    score_.reserve(reserve);
  }
  bool forward() const { return forward_; }
  std::size_t size() const { return t_.size(); }
  int64_t t(std::size_t i) const { return t_[i]; }
  int parent(std::size_t i) const { return parent_[i]; }
  void Get(std::size_t i, float* q) const {
    for (int j = 0; j < dimension_; ++j) q[j] = coords_[j][i];
  }
  int Add(const float* q, int64_t t, int parent) {
    for (int j = 0; j < dimension_; ++j) coords_[j].push_back(q[j]);
    t_.push_back(t);
    parent_.push_back(parent);
    return static_cast<int>(t_.size() - 1);
  }

  // The nearest node from which (q, t) can be reached under the speed bound
  // (start tree: earlier nodes; goal tree: later ones), by |dq|^2 +
  // (dt / 128)^2, i.e. with time measured as the distance a robot could
  // cover in it. -1 if none. The float filter only preselects; the edge
  // itself is checked exactly with MotionTimesteps.
  int Nearest(const float* q, int64_t t) const {
    const std::size_t n = size();
    score_.resize(n);
    float* d = score_.data();
    std::fill(d, d + n, 0.0f);
    for (int j = 0; j < dimension_; ++j) {
      const float* c = coords_[j].data();
      const float qj = q[j];
      for (std::size_t i = 0; i < n; ++i) {
        const float e = c[i] - qj;
        d[i] += e * e;
      }
    }
    int best = -1;
    float best_score = kInf;
    for (std::size_t i = 0; i < n; ++i) {
      const float dt = static_cast<float>(forward_ ? t - t_[i] : t_[i] - t);
      if (dt <= 0 || kStepsPerUnitSquared * d[i] > dt * dt) continue;
      const float s = d[i] + dt * dt / kStepsPerUnitSquared;
      if (s < best_score) {
        best_score = s;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

 private:
  int dimension_ = 0;
  bool forward_ = true;
  std::vector<std::vector<float>> coords_;
  std::vector<int64_t> t_;
  std::vector<int> parent_;
  mutable std::vector<float> score_;
};

double Distance(const float* a, const float* b, int dim) {
  double d2 = 0;
  for (int j = 0; j < dim; ++j) {
    const double e = double(b[j]) - double(a[j]);
    d2 += e * e;
  }
  return std::sqrt(d2);
}

int Timesteps(const float* a, const float* b, int dim) {
  return MotionTimesteps({a, std::size_t(dim)}, {b, std::size_t(dim)});
}

// One robot's space-time search against the paths of the robots planned
// before it.
class StRrt {
 public:
  StRrt(const PpStRrtParams& params, const PlannerOptions& options, const Deadline& deadline,
        MeteredBackend& backend, Rng& rng, PlannerStats* stats, int robot,
        const std::vector<int>& others, const std::vector<const RobotPath*>& others_paths)
      : params_(params),
        options_(options),
        deadline_(deadline),
        backend_(backend),
        rng_(rng),
        stats_(stats),
        robot_(robot),
        others_(others),
        others_paths_(others_paths),
        model_(backend.backend().team().model(robot)),
        dim_(static_cast<int>(model_.dof())),
        empty_(dim_),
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
      *path = planners_internal::MotionPath(start_, goal_, dim_, static_cast<int>(t_lo), &buffer_);
      return absl::OkStatus();
    }
    if (!backend_.ok()) return absl::InternalError(backend_.error().message());

    const std::size_t reserve = std::min<std::size_t>(options_.max_nodes, 1 << 13);
    trees_[0].Init(dim_, /*forward=*/true, reserve);
    trees_[1].Init(dim_, /*forward=*/false, reserve);
    trees_[0].Add(start_, 0, -1);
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
      if (trees_[a].size() > 0) {
        const int near = trees_[a].Nearest(q_s.data(), t_s);
        if (near >= 0) {
          int64_t t_new = 0;
          trees_[a].Get(near, q_near.data());
          bool reached = false;
          if (Steer(trees_[a], near, q_near.data(), q_s.data(), t_s, q_new.data(), &t_new,
                    &reached) &&
              TreeEdgeValid(trees_[a], q_near.data(), trees_[a].t(near), q_new.data(), t_new)) {
            added = trees_[a].Add(q_new.data(), t_new, near);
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
      if (!backend_.ok()) {
        status = absl::InternalError(backend_.error().message());
        break;
      }
      if (trees_[a].size() > trees_[b].size()) std::swap(a, b);
    }
    stats_->nodes += trees_[0].size() + trees_[1].size();
    return status;
  }

 private:
  absl::Status Limits() const {
    if (deadline_.Expired()) {
      return absl::DeadlineExceededError(
          absl::StrFormat("time limit reached while planning robot %d after %d iterations", robot_,
                          stats_->iterations));
    }
    if (options_.max_iterations != 0 && stats_->iterations >= options_.max_iterations) {
      return absl::ResourceExhaustedError(absl::StrFormat(
          "iteration cap %d reached while planning robot %d", options_.max_iterations, robot_));
    }
    if (trees_[0].size() + trees_[1].size() >= options_.max_nodes) {
      return absl::ResourceExhaustedError(absl::StrFormat(
          "node cap %d reached while planning robot %d", options_.max_nodes, robot_));
    }
    return absl::OkStatus();
  }

  // The earliest timestep from which the robot can wait at its goal until
  // t_parked without a collision. Waiting from t is valid iff waiting from
  // any later t is, so bisection finds it in log2(t_parked) checks.
  absl::StatusOr<int64_t> EarliestGoalArrival(int64_t t_parked) {
    if (!WaitValid(t_parked, t_parked)) {
      if (!backend_.ok()) return absl::InternalError(backend_.error().message());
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
    if (!backend_.ok()) return absl::InternalError(backend_.error().message());
    return hi;
  }

  bool WaitValid(int64_t from, int64_t to) {
    segment_ = empty_;
    for (int64_t t = from; t <= to; ++t) segment_.Append(goal_);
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
    segment_ = planners_internal::MotionPath(q1, q2, dim_, static_cast<int>(dt), &buffer_);
    return Validate(t1);
  }

  // An edge between a tree node and a new state, in the direction of time.
  bool TreeEdgeValid(const SpaceTimeTree& tree, const float* q_node, int64_t t_node,
                     const float* q_new, int64_t t_new) {
    return tree.forward() ? EdgeValid(q_node, t_node, q_new, t_new)
                          : EdgeValid(q_new, t_new, q_node, t_node);
  }

  // Goal roots at random timesteps in [lo, hi] (all of them waiting-valid,
  // lo being at least the earliest valid arrival).
  void AddGoalRoots(int64_t lo, int64_t hi) {
    for (int k = 0; k < params_.goal_roots_per_batch; ++k) {
      trees_[1].Add(goal_, rng_.UniformInt(lo, hi), -1);
    }
  }

  // A state in bounds at a timestep in [1, bound] that is reachable from
  // the start and from which the goal is reachable by `bound`.
  bool Sample(int64_t bound, float* q, int64_t* t) {
    const RobotDescription& d = model_.description();
    for (int attempt = 0; attempt < params_.sample_attempts; ++attempt) {
      for (int j = 0; j < dim_; ++j) q[j] = rng_.Uniform(d.lower[j], d.upper[j]);
      *t = rng_.UniformInt(1, bound);
      if (Timesteps(start_, q, dim_) <= *t && Timesteps(q, goal_, dim_) <= bound - *t) return true;
    }
    return false;
  }

  // From node (q_near, t_near) of `tree` towards (q_s, t_s): at most `range`
  // in space, time scaled in proportion (rounded up: slower, never faster
  // than the full edge). `reached` iff the result is (q_s, t_s) itself.
  bool Steer(const SpaceTimeTree& tree, int near, const float* q_near, const float* q_s,
             int64_t t_s, float* q_new, int64_t* t_new, bool* reached) const {
    const int64_t t_near = tree.t(near);
    const int64_t span = tree.forward() ? t_s - t_near : t_near - t_s;
    if (span < 1) return false;
    const double d = Distance(q_near, q_s, dim_);
    if (d <= params_.range) {
      std::copy(q_s, q_s + dim_, q_new);
      *t_new = t_s;
      *reached = true;
      return Timesteps(q_near, q_new, dim_) <= span;
    }
    const RobotDescription& desc = model_.description();
    const double lambda = params_.range / d;
    const float s = static_cast<float>(lambda);
    for (int j = 0; j < dim_; ++j) {
      q_new[j] = std::clamp(q_near[j] + s * (q_s[j] - q_near[j]), desc.lower[j], desc.upper[j]);
    }
    const int64_t steps =
        std::max<int64_t>(static_cast<int64_t>(std::ceil(lambda * static_cast<double>(span))),
                          Timesteps(q_near, q_new, dim_));
    if (steps > span) return false;
    *t_new = tree.forward() ? t_near + steps : t_near - steps;
    *reached = false;
    return true;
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
    trees_[a].Get(target, q_target.data());
    const int64_t t_target = trees_[a].t(target);
    int cur = trees_[b].Nearest(q_target.data(), t_target);
    if (cur < 0) return false;
    for (;;) {
      trees_[b].Get(cur, q_cur.data());
      int64_t t_new = 0;
      bool reached = false;
      if (!Steer(trees_[b], cur, q_cur.data(), q_target.data(), t_target, q_new.data(), &t_new,
                 &reached) ||
          !TreeEdgeValid(trees_[b], q_cur.data(), trees_[b].t(cur), q_new.data(), t_new)) {
        return false;
      }
      cur = trees_[b].Add(q_new.data(), t_new, cur);
      if (reached) {
        *start_node = trees_[b].forward() ? cur : target;
        *goal_node = trees_[b].forward() ? target : cur;
        return true;
      }
      if (trees_[0].size() + trees_[1].size() >= options_.max_nodes || deadline_.Expired()) {
        return false;
      }
    }
  }

  // Start root .. start_node (= goal_node's state) .. goal root, on the grid.
  RobotPath Extract(int start_node, int goal_node) const {
    std::vector<int> chain;
    for (int n = start_node; n >= 0; n = trees_[0].parent(n)) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    std::vector<float> q(dim_), prev(dim_);
    trees_[0].Get(chain[0], prev.data());
    std::vector<float> states(prev);
    int64_t t_prev = 0;
    auto append = [&](const SpaceTimeTree& tree, int n) {
      tree.Get(n, q.data());
      planners_internal::AppendMotionStates(prev.data(), q.data(), dim_,
                                            static_cast<int>(tree.t(n) - t_prev), &states);
      t_prev = tree.t(n);
      std::swap(prev, q);
    };
    for (std::size_t k = 1; k < chain.size(); ++k) append(trees_[0], chain[k]);
    for (int n = trees_[1].parent(goal_node); n >= 0; n = trees_[1].parent(n)) {
      append(trees_[1], n);
    }
    return *RobotPath::FromStates(dim_, std::move(states));
  }

  const PpStRrtParams& params_;
  const PlannerOptions& options_;
  const Deadline& deadline_;
  MeteredBackend& backend_;
  Rng& rng_;
  PlannerStats* stats_;
  const int robot_;
  const std::vector<int>& others_;
  const std::vector<const RobotPath*>& others_paths_;
  const RobotModel& model_;
  const int dim_;
  const float* start_ = nullptr;
  const float* goal_ = nullptr;
  // Copy-assigning empty_ into segment_ keeps segment_'s capacity (the
  // waits reuse it); edges are written into buffer_ and handed to a path.
  const RobotPath empty_;
  RobotPath segment_;
  std::vector<float> buffer_;
  SpaceTimeTree trees_[2];
  std::vector<float> q_target_, q_cur_, q_step_;
};

absl::Status CheckParams(const PpStRrtParams& p) {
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

}  // namespace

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

PlanResult PpStRrtPlanner::Plan(const PlanningProblem& problem, const PlannerOptions& options,
                                ValidationBackend& backend) {
  const Deadline deadline(options.time_limit_seconds);
  PlanResult result;
  if (absl::Status s = CheckParams(params_); !s.ok()) {
    result.status = s;
  } else if (absl::Status s = ValidateOptions(options); !s.ok()) {
    result.status = s;
  } else {
    result.status = ValidateProblem(problem, backend);
  }
  if (!result.status.ok()) {
    result.stats.wall_seconds = deadline.Elapsed();
    return result;
  }
  const Team& team = *problem.team;
  MeteredBackend metered(backend, &result.stats.primitives);
  Rng rng(options.seed);
  const std::vector<int> order = SamplePriorityOrder(team, rng);
  PathSet paths;
  for (std::size_t i = 0; i < team.size(); ++i) paths.emplace_back(team.dimensions()[i]);
  std::vector<int> planned;
  std::vector<const RobotPath*> planned_paths;
  for (const int robot : order) {
    StRrt search(params_, options, deadline, metered, rng, &result.stats, robot, planned,
                 planned_paths);
    absl::Status s = search.Plan(problem.start[robot], problem.goal[robot], &paths[robot]);
    if (!s.ok()) {
      result.status = absl::Status(
          s.code(), absl::StrFormat("%s (robot %d is number %d of %d in the priority order)",
                                    s.message(), robot, planned.size() + 1, order.size()));
      break;
    }
    planned.push_back(robot);
    planned_paths.push_back(&paths[robot]);
  }
  if (planned.size() == order.size()) {
    PadToCommonLength(&paths);
    result.paths = std::move(paths);
  }
  result.stats.wall_seconds = deadline.Elapsed();
  return result;
}

}  // namespace vamrmp
