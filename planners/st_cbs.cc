#include "planners/st_cbs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "planners/node_store.h"
#include "planners/sampler.h"
#include "primitives/path.h"

namespace vamrmp {
namespace {

// Added to the first time bound so a robot whose straight path is tiny
// still gets room to wait for others.
constexpr int64_t kBoundSlack = 64;
// Timesteps between the tree seeds taken from a re-planned robot's old path.
constexpr std::size_t kPrefixStride = 8;
// The largest window margin accepted: a constraint stores 2 * window states
// at least, so an absurd margin would exhaust memory.
constexpr int kMaxWindow = 1 << 16;
// A contact longer than this (in timesteps) is constrained in parts.
constexpr std::size_t kMaxContact = 1024;

using SteadyClock = std::chrono::steady_clock;

int Timesteps(const float* a, const float* b, int dim) {
  return MotionTimesteps({a, std::size_t(dim)}, {b, std::size_t(dim)});
}

// `robot` following `segment` (state k at timestep t0 + k) against robot
// `other` following `other_path` at the same timesteps, robot-robot only:
// the prioritized MV with one higher-priority robot. These are the
// constraint queries of ST-CBS; they are metered with the single-robot
// motion checks, as the paper counts only FFC as ST-CBS's MV+FFC share.
bool ClearOf(ValidationBackend& backend, PrimitiveStats* stats, int robot, const RobotPath& segment,
             std::size_t t0, int other, const RobotPath& other_path, absl::Status* error) {
  if (!error->ok()) return false;
  const SteadyClock::time_point start = SteadyClock::now();
  const RobotPath* p = &other_path;
  absl::StatusOr<bool> r = backend.PrioritizedMotionValid(
      robot, segment, t0, {&other, 1}, {&p, 1}, /*check_environment=*/false, &stats->effort);
  stats->robot_motion_seconds += std::chrono::duration<double>(SteadyClock::now() - start).count();
  ++stats->robot_motion_calls;
  if (!r.ok()) *error = r.status();
  return r.ok() && *r;
}

// The end of the contact that starts at `c`: the last of the timesteps
// c.t, c.t + stride, c.t + 2 stride, ... (at most `cap` after c.t) up to
// which robots c.robot_i and c.robot_j still touch at each of them. The
// true end is less than `stride` later if the contact is one interval, so
// a window margin of at least `stride` covers it; probing every timestep
// would cost one backend call each.
std::size_t ContactEnd(ValidationBackend& backend, PrimitiveStats* stats, const PathSet& paths,
                       const Conflict& c, std::size_t stride, std::size_t cap,
                       absl::Status* error) {
  const std::size_t last = MaxTimesteps(paths) - 1;
  RobotPath state(paths[c.robot_i].dimension());
  std::size_t end = c.t;
  while (end + stride <= last && end - c.t < cap) {
    state.Clear();
    state.Append(paths[c.robot_i].StateAt(end + stride));
    if (ClearOf(backend, stats, c.robot_i, state, end + stride, c.robot_j, paths[c.robot_j],
                error)) {
      break;
    }
    end += stride;
  }
  return end;
}

// The constraints on one robot and the checks of its motions against them:
// the robot's states inside a constraint's window against the other
// robot's stored states, offset so that stored state k meets the robot's
// timestep lo + k (ClearOf).
class ConstraintChecker {
 public:
  ConstraintChecker(ValidationBackend& backend, PrimitiveStats* stats, int robot,
                    std::vector<const StConstraint*> constraints)
      : backend_(backend),
        stats_(stats),
        robot_(robot),
        constraints_(std::move(constraints)),
        window_(backend.team().dimensions()[robot]) {
    for (const StConstraint* c : constraints_) {
      last_ = std::max<int64_t>(last_, static_cast<int64_t>(c->hi()));
    }
  }

  // The latest constrained timestep; -1 without constraints.
  int64_t last_timestep() const { return last_; }
  const absl::Status& error() const { return error_; }

  // `segment`'s state k is at timestep t0 + k.
  bool Clears(const RobotPath& segment, std::size_t t0) {
    const std::size_t t1 = t0 + segment.size() - 1;
    for (const StConstraint* c : constraints_) {
      const std::size_t a = std::max(t0, c->lo), b = std::min(t1, c->hi());
      if (a > b) continue;
      window_.Clear();
      for (std::size_t t = a; t <= b; ++t) window_.Append(segment.StateAt(t - t0));
      if (!Check(*c, a)) return false;
    }
    return true;
  }

  // The earliest timestep from which waiting at q for ever clears every
  // constraint. Waiting from t clears them iff waiting from any later t
  // does, so per constraint a bisection finds it.
  int64_t EarliestWait(const float* q) {
    int64_t earliest = 0;
    for (const StConstraint* c : constraints_) {
      if (WaitClears(*c, q, c->lo)) continue;
      // Waiting from lo does not clear c; from hi there is nothing left.
      int64_t lo = static_cast<int64_t>(c->lo), hi = static_cast<int64_t>(c->hi()) + 1;
      while (hi - lo > 1) {
        const int64_t mid = lo + (hi - lo) / 2;
        (WaitClears(*c, q, static_cast<std::size_t>(mid)) ? hi : lo) = mid;
      }
      earliest = std::max(earliest, hi);
    }
    return earliest;
  }

 private:
  bool WaitClears(const StConstraint& c, const float* q, std::size_t from) {
    window_.Clear();
    window_.AppendCopies(q, c.hi() + 1 - from);
    return Check(c, from);
  }

  // window_ (its state k at timestep a + k, inside c's window) against c.
  bool Check(const StConstraint& c, std::size_t a) {
    return ClearOf(backend_, stats_, robot_, window_, a - c.lo, c.other, c.states, &error_);
  }

  ValidationBackend& backend_;
  PrimitiveStats* stats_;
  const int robot_;
  const std::vector<const StConstraint*> constraints_;
  int64_t last_ = -1;
  RobotPath window_;  // scratch, cleared (keeping its capacity) per check
  absl::Status error_;
};

// One UST-RRT query of one robot under its constraints.
class UstRrt {
 public:
  UstRrt(const StCbsParams& params, const SearchContext& ctx, int robot,
         ConstraintChecker& constraints)
      : params_(params),
        ctx_(ctx),
        robot_(robot),
        constraints_(constraints),
        space_(ConfigurationSampler::ForRobot(ctx.team().model(robot))),
        dim_(space_.dimension()),
        segment_(dim_) {}

  // On success `path` runs from start at t = 0 to goal at its last state.
  // kNotFound when `max_samples` (0 = no cap) samples found no path.
  // `prefix` (may be null): a path from the start that clears all the
  // constraints before timestep prefix_end; the tree is seeded with its
  // states every kPrefixStride timesteps before that, so the new path may
  // keep it up to any of them.
  absl::Status Plan(const float* start, const float* goal, const RobotPath* prefix,
                    std::size_t prefix_end, uint64_t max_samples, RobotPath* path) {
    start_ = start;
    goal_ = goal;
    prefix_ = prefix;
    t_arrive_ = constraints_.EarliestWait(goal_);
    if (absl::Status s = Errors(); !s.ok()) return s;
    const int64_t t_lo = std::max<int64_t>(Timesteps(start_, goal_, dim_), t_arrive_);
    tree_.Init(dim_, std::min<std::size_t>(ctx_.options().max_nodes, 1 << 12));
    tree_.Add(start_, -1, 0);
    num_prefix_ = 1;
    if (prefix != nullptr) {
      for (std::size_t t = kPrefixStride; t < prefix_end && t < prefix->size();
           t += kPrefixStride) {
        tree_.Add(prefix->StateAt(t), num_prefix_ - 1, static_cast<int64_t>(t));
        ++num_prefix_;
      }
    }
    ++ctx_.stats().iterations;
    absl::Status status;
    // Straight to the goal from the start, then from the latest prefix state.
    if (ConnectToGoal(0, path) || (num_prefix_ > 1 && ConnectToGoal(num_prefix_ - 1, path))) {
      ctx_.stats().nodes += tree_.size();
      return Errors();
    }
    int64_t bound =
        static_cast<int64_t>(std::ceil(params_.initial_bound_factor * static_cast<double>(t_lo))) +
        kBoundSlack;
    const int64_t max_bound =
        static_cast<int64_t>(std::ceil(params_.max_bound_factor * static_cast<double>(bound)));
    std::vector<float> q_s(dim_), q_near(dim_), q_new(dim_);
    uint64_t samples = 0;
    int batch = 0;
    for (;;) {
      status = Limits(samples, max_samples);
      if (!status.ok()) break;
      if (++batch > params_.batch_iterations && bound < max_bound) {
        // ST-RRT's batches: open a later time range.
        batch = 0;
        bound = std::min(
            max_bound,
            std::max(bound + 1, static_cast<int64_t>(
                                    std::ceil(params_.bound_growth * static_cast<double>(bound)))));
      }
      ++samples;
      ++ctx_.stats().iterations;
      int64_t t_s = 0;
      if (!Sample(bound, q_s.data(), &t_s)) continue;
      const int near = tree_.NearestReachable(q_s.data(), t_s, TimeDirection::kForward);
      if (near < 0) continue;
      tree_.Get(near, q_near.data());
      int64_t t_new = 0;
      if (SpaceTimeSteer(q_near.data(), tree_.time(near), q_s.data(), t_s, q_new.data(), &t_new) &&
          EdgeValid(q_near.data(), tree_.time(near), q_new.data(), t_new)) {
        const int added = tree_.Add(q_new.data(), near, t_new);
        if (ConnectToGoal(added, path)) break;
      }
      status = Errors();
      if (!status.ok()) break;
    }
    ctx_.stats().nodes += tree_.size();
    if (!status.ok()) return status;
    return Errors();
  }

 private:
  absl::Status Errors() const {
    if (absl::Status s = ctx_.BackendStatus(); !s.ok()) return s;
    if (!constraints_.error().ok()) return absl::InternalError(constraints_.error().message());
    return absl::OkStatus();
  }

  absl::Status Limits(uint64_t samples, uint64_t max_samples) const {
    if (absl::Status s = ctx_.CheckLimits(tree_.size()); !s.ok()) {
      return absl::Status(s.code(),
                          absl::StrFormat("%s while planning robot %d", s.message(), robot_));
    }
    if (!constraints_.error().ok()) return absl::InternalError(constraints_.error().message());
    if (max_samples != 0 && samples >= max_samples) {
      return absl::NotFoundError(
          absl::StrFormat("no path for robot %d within %d samples", robot_, max_samples));
    }
    return absl::OkStatus();
  }

  // The edge (q1, t1) -> (q2, t2), t1 < t2, under the speed rule: free of
  // the environment and itself at every timestep, and of the constraints.
  bool EdgeValid(const float* q1, int64_t t1, const float* q2, int64_t t2) {
    const int64_t dt = t2 - t1;
    if (dt < 1 || Timesteps(q1, q2, dim_) > dt) return false;
    segment_.AssignMotion(q1, q2, static_cast<int>(dt));
    return ctx_.backend().RobotMotionValid(robot_, segment_) &&
           constraints_.Clears(segment_, static_cast<std::size_t>(t1));
  }

  // The straight edge from `node` to the goal at the earliest arrival the
  // speed rule and the constraints after arrival allow.
  bool ConnectToGoal(int node, RobotPath* path) {
    q_node_.resize(dim_);
    tree_.Get(node, q_node_.data());
    const int64_t t = tree_.time(node);
    const int64_t t_goal = std::max<int64_t>(t + Timesteps(q_node_.data(), goal_, dim_), t_arrive_);
    if (!EdgeValid(q_node_.data(), t, goal_, t_goal)) return false;
    *path = Extract(node, t_goal);
    return true;
  }

  // A state in bounds at a timestep reachable from the start and from which
  // the goal is reachable by `bound`.
  bool Sample(int64_t bound, float* q, int64_t* t) {
    for (int attempt = 0; attempt < params_.sample_attempts; ++attempt) {
      space_.Sample(ctx_.rng(), q);
      const int64_t lo = Timesteps(start_, q, dim_);
      const int64_t hi = bound - Timesteps(q, goal_, dim_);
      if (lo <= hi) {
        *t = ctx_.rng().UniformInt(lo, hi);
        return true;
      }
    }
    return false;
  }

  // From (q_near, t_near) towards (q_s, t_s): the shared space-time steer
  // (node_store.h), forward in time.
  bool SpaceTimeSteer(const float* q_near, int64_t t_near, const float* q_s, int64_t t_s,
                      float* q_new, int64_t* t_new) const {
    bool reached = false;
    return SteerSpaceTime(q_near, t_near, q_s, t_s, TimeDirection::kForward, params_.range, space_,
                          q_new, t_new, &reached);
  }

  // Root .. node, then the edge to the goal arriving at t_goal. The prefix
  // nodes on the way are copied from the prefix path, every timestep.
  RobotPath Extract(int node, int64_t t_goal) const {
    const std::vector<int> chain = tree_.RootPath(node);
    std::size_t first = 0;  // the last prefix node of the chain
    while (first + 1 < chain.size() && chain[first + 1] < num_prefix_) ++first;
    RobotPath path(dim_);
    std::vector<float> q(dim_);
    if (first == 0) {
      tree_.Get(chain[0], q.data());
      path.Append(q.data());
    } else {
      const std::size_t end = static_cast<std::size_t>(tree_.time(chain[first])) + 1;
      path.Reserve(end);
      for (std::size_t t = 0; t < end; ++t) path.Append(prefix_->StateAt(t));
    }
    for (std::size_t k = first + 1; k < chain.size(); ++k) {
      tree_.Get(chain[k], q.data());
      path.AppendMotion(q.data(),
                        static_cast<int>(tree_.time(chain[k]) - tree_.time(chain[k - 1])));
    }
    path.AppendMotion(goal_, static_cast<int>(t_goal - tree_.time(node)));
    return path;
  }

  const StCbsParams& params_;
  const SearchContext& ctx_;
  const int robot_;
  ConstraintChecker& constraints_;
  const ConfigurationSampler space_;
  const int dim_;
  const float* start_ = nullptr;
  const float* goal_ = nullptr;
  int64_t t_arrive_ = 0;
  const RobotPath* prefix_ = nullptr;
  int num_prefix_ = 1;  // nodes 0 .. num_prefix_ - 1: the root and the prefix seeds
  NodeStore tree_;
  RobotPath segment_;
  std::vector<float> q_node_;
};

}  // namespace

absl::Status CheckStCbsParams(const StCbsParams& p) {
  if (p.window < 0 || p.window > kMaxWindow) {
    return absl::InvalidArgumentError(
        absl::StrFormat("window must be in [0, %d] timesteps, got %d", kMaxWindow, p.window));
  }
  if (!(p.range > 0)) {
    return absl::InvalidArgumentError(absl::StrFormat("range must be positive, got %f", p.range));
  }
  if (p.batch_iterations < 1 || p.sample_attempts < 1 || p.replan_samples < 1 ||
      p.max_ct_nodes < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "batch_iterations (%d), sample_attempts (%d), replan_samples (%d) and max_ct_nodes (%d) "
        "must be positive",
        p.batch_iterations, p.sample_attempts, p.replan_samples, p.max_ct_nodes));
  }
  if (!(p.initial_bound_factor >= 1) || !(p.bound_growth > 1) || !(p.max_bound_factor >= 1)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "initial_bound_factor (%f) and max_bound_factor (%f) must be >= 1, bound_growth (%f) > 1",
        p.initial_bound_factor, p.max_bound_factor, p.bound_growth));
  }
  return absl::OkStatus();
}

namespace {

// A constraint-tree node: one path per robot (shared with the parent where
// unchanged) and every constraint so far, oldest first.
struct CtNode {
  std::vector<std::shared_ptr<const RobotPath>> paths;
  std::vector<std::shared_ptr<const StConstraint>> constraints;
  uint64_t cost = 0;
  uint64_t id = 0;
};

// Sum over robots of the timestep of arrival.
uint64_t Cost(const std::vector<std::shared_ptr<const RobotPath>>& paths) {
  uint64_t c = 0;
  for (const auto& p : paths) c += p->size() - 1;
  return c;
}

// Orders the open list as a min-heap on (cost, id): ties go to the older
// node, so the search order is fully determined by the seed.
bool Later(const CtNode& a, const CtNode& b) {
  return a.cost != b.cost ? a.cost > b.cost : a.id > b.id;
}

std::vector<const StConstraint*> ConstraintsOn(
    int robot, const std::vector<std::shared_ptr<const StConstraint>>& all) {
  std::vector<const StConstraint*> on;
  for (const auto& c : all) {
    if (c->robot == robot) on.push_back(c.get());
  }
  return on;
}

// One low-level query of `robot` under `constraints` (all on it).
absl::Status PlanRobot(const SearchContext& ctx, int robot, absl::Span<const float> start,
                       absl::Span<const float> goal, std::vector<const StConstraint*> constraints,
                       const StCbsParams& params, const RobotPath* prefix, std::size_t prefix_end,
                       uint64_t max_samples, RobotPath* path) {
  ConstraintChecker checker(ctx.backend().backend(), &ctx.stats().primitives, robot,
                            std::move(constraints));
  UstRrt search(params, ctx, robot, checker);
  return search.Plan(start.data(), goal.data(), prefix, prefix_end, max_samples, path);
}

// The constraints on `robot` among user-given ones, checked.
absl::StatusOr<std::vector<const StConstraint*>> CheckedConstraintsOn(
    const Team& team, int robot, const std::vector<StConstraint>& constraints) {
  if (robot < 0 || static_cast<std::size_t>(robot) >= team.size()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("robot %d is out of range for a team of %d", robot, team.size()));
  }
  std::vector<const StConstraint*> on;
  for (const StConstraint& c : constraints) {
    if (c.robot != robot) continue;
    if (c.other < 0 || static_cast<std::size_t>(c.other) >= team.size() || c.other == robot ||
        c.states.empty() || c.states.dimension() != team.dimensions()[c.other]) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "constraint on robot %d against robot %d is malformed (other robot out of range or "
          "itself, or states empty or of the wrong dimension)",
          robot, c.other));
    }
    on.push_back(&c);
  }
  return on;
}

}  // namespace

absl::StatusOr<bool> PathClearsConstraints(int robot, const RobotPath& path,
                                           const std::vector<StConstraint>& constraints,
                                           ValidationBackend& backend) {
  absl::StatusOr<std::vector<const StConstraint*>> on =
      CheckedConstraintsOn(backend.team(), robot, constraints);
  if (!on.ok()) return on.status();
  if (path.empty() || path.dimension() != backend.team().dimensions()[robot]) {
    return absl::InvalidArgumentError(
        absl::StrFormat("path of robot %d is empty or of the wrong dimension", robot));
  }
  PrimitiveStats stats;
  ConstraintChecker checker(backend, &stats, robot, *std::move(on));
  // The path padded to the last constrained timestep: a robot at its goal
  // stays there.
  RobotPath padded = path;
  while (static_cast<int64_t>(padded.size()) <= checker.last_timestep()) {
    padded.Append(path.StateAt(path.size() - 1));
  }
  const bool clear = checker.Clears(padded, 0);
  if (!checker.error().ok()) return checker.error();
  return clear;
}

absl::Status PlanRobotUnderConstraints(const SearchContext& ctx, int robot,
                                       absl::Span<const float> start, absl::Span<const float> goal,
                                       const std::vector<StConstraint>& constraints,
                                       const StCbsParams& params, uint64_t max_samples,
                                       RobotPath* path) {
  if (absl::Status s = CheckStCbsParams(params); !s.ok()) return s;
  absl::StatusOr<std::vector<const StConstraint*>> on =
      CheckedConstraintsOn(ctx.team(), robot, constraints);
  if (!on.ok()) return on.status();
  return PlanRobot(ctx, robot, start, goal, *std::move(on), params, nullptr, 0, max_samples, path);
}

absl::Status StCbsPlanner::DoCheckParams() const { return CheckStCbsParams(params_); }

absl::Status StCbsPlanner::DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                                  PathSet* result) {
  trace_ = StCbsTrace();
  const Team& team = *problem.team;
  const std::size_t n = team.size();

  // The root: every robot alone, without constraints and without a sample
  // cap (only the deadline and the options' caps end it).
  CtNode root;
  for (std::size_t i = 0; i < n; ++i) {
    RobotPath path(team.dimensions()[i]);
    if (absl::Status s = PlanRobot(ctx, static_cast<int>(i), problem.start[i], problem.goal[i], {},
                                   params_, nullptr, 0, 0, &path);
        !s.ok()) {
      return absl::Status(s.code(),
                          absl::StrFormat("root of the constraint tree: %s", s.message()));
    }
    root.paths.push_back(std::make_shared<const RobotPath>(std::move(path)));
  }
  root.cost = Cost(root.paths);
  trace_.ct_nodes_generated = 1;
  std::vector<CtNode> open;
  open.push_back(std::move(root));

  // The expanded node's paths as one PathSet for FindFirstConflict. A child
  // differs from its parent in one robot's path, so only the paths that
  // differ from the previous node's are copied, into storage kept from node
  // to node (copying every path of every node was ST-CBS's largest cost
  // outside the backend). `assembled` holds the sources: a path cannot be
  // freed and another allocated at its address while it is cached.
  PathSet paths;
  std::vector<std::shared_ptr<const RobotPath>> assembled;
  while (!open.empty()) {
    if (ctx.deadline().Expired()) {
      return absl::DeadlineExceededError(
          absl::StrFormat("time limit reached after expanding %d constraint-tree nodes (%d open)",
                          trace_.ct_nodes_expanded, open.size()));
    }
    std::pop_heap(open.begin(), open.end(), Later);
    CtNode node = std::move(open.back());
    open.pop_back();
    ++trace_.ct_nodes_expanded;
    if (paths.empty()) {
      for (const auto& p : node.paths) paths.push_back(*p);
      assembled = node.paths;
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        if (assembled[i] == node.paths[i]) continue;
        paths[i] = *node.paths[i];
        assembled[i] = node.paths[i];
      }
    }
    const std::optional<Conflict> conflict = ctx.backend().FindFirstConflict(paths);
    if (absl::Status s = ctx.BackendStatus(); !s.ok()) return s;
    if (!conflict.has_value()) {
      for (const auto& c : node.constraints) trace_.solution_constraints.push_back(*c);
      *result = std::move(paths);
      return absl::OkStatus();
    }
    // The window: the whole contact that starts at the conflict, and
    // `window` timesteps either side.
    const std::size_t t = conflict->t;
    absl::Status error;
    const std::size_t end =
        ContactEnd(ctx.backend().backend(), &ctx.stats().primitives, paths, *conflict,
                   std::max<std::size_t>(1, params_.window), kMaxContact, &error);
    if (!error.ok()) return absl::InternalError(error.message());
    const std::size_t lo = t >= static_cast<std::size_t>(params_.window) ? t - params_.window : 0;
    const std::size_t hi = end + params_.window;
    for (const int k : {conflict->robot_i, conflict->robot_j}) {
      const int o = k == conflict->robot_i ? conflict->robot_j : conflict->robot_i;
      if (trace_.ct_nodes_generated >= static_cast<uint64_t>(params_.max_ct_nodes)) {
        return absl::ResourceExhaustedError(
            absl::StrFormat("constraint-tree node cap %d reached (%d nodes expanded)",
                            params_.max_ct_nodes, trace_.ct_nodes_expanded));
      }
      // Robot o's spheres over the window, as the parent placed them.
      auto c = std::make_shared<StConstraint>();
      c->robot = k;
      c->other = o;
      c->lo = lo;
      c->states = RobotPath(team.dimensions()[o]);
      c->states.Reserve(hi - lo + 1);
      for (std::size_t s = lo; s <= hi; ++s) c->states.Append(paths[o].StateAt(s));
      CtNode child;
      child.constraints = node.constraints;
      child.constraints.push_back(std::move(c));
      RobotPath path(team.dimensions()[k]);
      const absl::Status s =
          PlanRobot(ctx, k, problem.start[k], problem.goal[k], ConstraintsOn(k, child.constraints),
                    params_, params_.keep_prefix ? &paths[k] : nullptr, lo,
                    static_cast<uint64_t>(params_.replan_samples), &path);
      if (absl::IsNotFound(s)) {
        ++trace_.replans_failed;
        continue;
      }
      if (!s.ok()) {
        return absl::Status(s.code(), absl::StrFormat("%s (re-planning after conflict %s)",
                                                      s.message(), ToString(*conflict)));
      }
      child.paths = node.paths;
      child.paths[k] = std::make_shared<const RobotPath>(std::move(path));
      child.cost = Cost(child.paths);
      child.id = trace_.ct_nodes_generated++;
      open.push_back(std::move(child));
      std::push_heap(open.begin(), open.end(), Later);
    }
  }
  return absl::NotFoundError(absl::StrFormat(
      "the open list emptied after expanding %d constraint-tree nodes: no child's robot could be "
      "re-planned within replan_samples = %d (%d re-plans failed)",
      trace_.ct_nodes_expanded, params_.replan_samples, trace_.replans_failed));
}

}  // namespace vamrmp
