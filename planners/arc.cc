#include "planners/arc.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "planners/composite_rrt_connect.h"
#include "planners/random.h"
#include "planners/rrt_connect.h"
#include "planners/sampler.h"
#include "planners/search_context.h"
#include "primitives/composite_motion.h"

namespace vamrmp {
namespace {

std::vector<float> StateVector(const RobotPath& p, std::size_t t) {
  const float* q = p.StateAt(t);
  return std::vector<float>(q, q + p.dimension());
}

bool SameState(const float* a, const float* b, int dim) {
  return std::memcmp(a, b, sizeof(float) * dim) == 0;
}

// States first..last (padded) of p as a path of their own: one bulk copy of
// the stored states, then the padding (these copies run once per repair on
// every robot's whole path, so they are kept cheap), in storage for at least
// `capacity` states.
RobotPath Slice(const RobotPath& p, std::size_t first, std::size_t last,
                std::size_t capacity = 0) {
  const std::size_t dim = static_cast<std::size_t>(p.dimension());
  RobotPath out(p.dimension());
  out.Reserve(std::max(capacity, last - first + 1));
  out.Resize(last - first + 1);
  const std::size_t stored = first < p.size() ? std::min(last + 1, p.size()) - first : 0;
  if (stored > 0) {
    std::memcpy(out.MutableStateAt(0), p.StateAt(first), sizeof(float) * dim * stored);
  }
  for (std::size_t t = stored; t < out.size(); ++t) {
    std::memcpy(out.MutableStateAt(t), p.StateAt(p.size() - 1), sizeof(float) * dim);
  }
  return out;
}

// Drops trailing repeats of every path's last state, then pads all paths to
// the longest: a robot that arrived waits at its goal.
void TrimAndPad(PathSet* paths) {
  for (RobotPath& p : *paths) {
    std::size_t n = p.size();
    const int dim = p.dimension();
    while (n > 1 && SameState(p.StateAt(n - 1), p.StateAt(n - 2), dim)) --n;
    p.Resize(n);
  }
  PadToCommonLength(paths);
}

// Random shortcuts of timestep-synchronised paths: `attempts` times, two
// timesteps a < b are drawn and, if the straight composite motion between
// the states there is faster than the path and `valid` accepts it (given
// its endpoints as composite configurations, so a motion that fails early
// is never built), it replaces the states between them. Endpoints never
// change.
template <class Valid>
void Shortcut(int attempts, Rng& rng, Valid&& valid, PathSet* paths) {
  std::vector<int> all(paths->size()), dims(paths->size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = static_cast<int>(i);
    dims[i] = (*paths)[i].dimension();
  }
  std::vector<std::vector<float>> qa(paths->size()), qb(paths->size());
  std::vector<float> ca, cb;
  for (int k = 0; k < attempts; ++k) {
    const std::size_t n = (*paths)[0].size();
    if (n < 3) return;
    const std::size_t a = static_cast<std::size_t>(rng.UniformInt(0, int64_t(n) - 3));
    const std::size_t b = static_cast<std::size_t>(rng.UniformInt(int64_t(a) + 2, int64_t(n) - 1));
    ca.clear();
    cb.clear();
    for (const RobotPath& p : *paths) {
      ca.insert(ca.end(), p.StateAt(a), p.StateAt(a) + p.dimension());
      cb.insert(cb.end(), p.StateAt(b), p.StateAt(b) + p.dimension());
    }
    const int T = CompositeMotionTimesteps(dims, ca.data(), cb.data());
    if (static_cast<std::size_t>(T) >= b - a || !valid(ca, cb)) continue;
    for (std::size_t i = 0; i < paths->size(); ++i) {
      qa[i] = StateVector((*paths)[i], a);
      qb[i] = StateVector((*paths)[i], b);
    }
    absl::StatusOr<PathSet> motion = DiscretiseCompositeMotion(qa, qb);
    if (!motion.ok()) continue;
    SpliceLocalSolution(all, {a, b}, *motion, paths);
  }
}

// Sub-teams of the problem's team and a backend of the caller's kind for
// each, made once per robot set within one Plan call.
class SubteamBackends {
 public:
  explicit SubteamBackends(const ValidationBackend& backend) : backend_(backend) {}

  // `robots` sorted ascending, without repeats.
  absl::StatusOr<ValidationBackend*> Get(const std::vector<int>& robots) {
    auto it = made_.find(robots);
    if (it != made_.end()) return it->second.get();
    const Team& team = backend_.team();
    std::vector<TeamMember> members;
    for (const int r : robots) members.push_back({team.model(r), team.mount(r)});
    absl::StatusOr<std::shared_ptr<const Team>> sub =
        Team::Create(std::move(members), team.world());
    if (!sub.ok()) return sub.status();
    absl::StatusOr<std::unique_ptr<ValidationBackend>> made = backend_.ForTeam(*std::move(sub));
    if (!made.ok()) return made.status();
    ValidationBackend* raw = made->get();
    made_.emplace(robots, *std::move(made));
    return raw;
  }

 private:
  const ValidationBackend& backend_;
  std::map<std::vector<int>, std::unique_ptr<ValidationBackend>> made_;
};

// An earlier repair: its robots, its last half-width and where its local
// solution lies in the paths it was spliced into.
struct Repair {
  std::vector<int> robots;
  std::size_t half_width = 0;
  TimeWindow window;
  int hits = 0;  // later conflicts of its robots with outsiders inside it
};

bool Contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

bool Overlap(TimeWindow a, TimeWindow b) { return a.lo <= b.hi && b.lo <= a.hi; }

class ArcSearch {
 public:
  ArcSearch(const ArcParams& params, const PlanningProblem& problem, SearchContext& ctx,
            PathSet* paths)
      : params_(params),
        problem_(problem),
        ctx_(ctx),
        subteams_(ctx.backend().backend()),
        paths_(*paths),
        n_(static_cast<int>(problem.team->size())) {}

  absl::Status Run() {
    // 1. Every robot alone, shortcut.
    RrtConnectParams single;
    single.range = params_.range;
    for (int i = 0; i < n_; ++i) {
      paths_.emplace_back(problem_.team->dimensions()[i]);
      absl::Status s =
          PlanRobotRrtConnect(ctx_, i, problem_.start[i], problem_.goal[i], single, &paths_.back());
      if (!s.ok())
        return absl::Status(s.code(), absl::StrCat("robot ", i, " alone: ", s.message()));
      PathSet alone(1, paths_.back());
      Shortcut(
          params_.shortcut_attempts, ctx_.rng(),
          [&](const std::vector<float>& qa, const std::vector<float>& qb) {
            return ctx_.backend().RobotMotionValid(i, qa, qb);
          },
          &alone);
      paths_.back() = std::move(alone[0]);
    }
    TrimAndPad(&paths_);
    // 2. Repair the first conflict until there is none.
    for (;;) {
      if (absl::Status s = ctx_.CheckLimits(0); !s.ok()) return s;
      const std::optional<Conflict> conflict = FirstConflict();
      if (absl::Status s = ctx_.BackendStatus(); !s.ok()) return s;
      if (!conflict.has_value()) return absl::OkStatus();
      if (absl::Status s = Resolve(*conflict); !s.ok()) return s;
    }
  }

  void ReportCounters() {
    std::map<std::string, double>& c = ctx_.stats().counters;
    c["subproblems"] = static_cast<double>(solved_);
    c["subproblem_attempts"] = static_cast<double>(attempts_);
    c["wait_repairs"] = static_cast<double>(wait_repairs_);
    c["subproblem_robots_max"] = static_cast<double>(robots_max_);
    c["subproblem_robots_mean"] = solved_ == 0 ? 0.0 : double(robots_sum_) / double(solved_);
    c["window_timesteps_max"] = static_cast<double>(window_max_);
    c["window_timesteps_mean"] = solved_ == 0 ? 0.0 : double(window_sum_) / double(solved_);
  }

 private:
  // The bounding box of the robots' states over the window, padded by
  // local_margin * scale and clipped to their joint bounds.
  ConfigurationSampler LocalBox(const std::vector<int>& robots, TimeWindow window, double scale) {
    const ConfigurationSampler bounds = ConfigurationSampler::ForRobots(ctx_.team(), robots);
    std::vector<float> lower, upper;
    for (const int r : robots) {
      const RobotPath& p = paths_[r];
      const std::size_t at = lower.size();
      lower.insert(lower.end(), p.StateAt(window.lo), p.StateAt(window.lo) + p.dimension());
      upper.insert(upper.end(), p.StateAt(window.lo), p.StateAt(window.lo) + p.dimension());
      for (std::size_t t = window.lo + 1; t <= window.hi; ++t) {
        for (int j = 0; j < p.dimension(); ++j) {
          lower[at + j] = std::min(lower[at + j], p.StateAt(t)[j]);
          upper[at + j] = std::max(upper[at + j], p.StateAt(t)[j]);
        }
      }
    }
    const float margin = static_cast<float>(params_.local_margin * scale);
    for (std::size_t j = 0; j < lower.size(); ++j) {
      lower[j] = std::max(bounds.lower()[j], lower[j] - margin);
      upper[j] = std::min(bounds.upper()[j], upper[j] + margin);
    }
    return ConfigurationSampler(std::move(lower), std::move(upper));
  }

  std::size_t Grown(std::size_t w) const {
    return static_cast<std::size_t>(double(w) * params_.window_factor) +
           static_cast<std::size_t>(params_.window_growth);
  }

  std::size_t Last() const { return paths_[0].size() - 1; }

  // FindFirstConflict on all paths, from timestep free_before_ on: a repair
  // changes its robots' paths only from its window's lo, and the conflict it
  // repaired was the first, so no conflict lies before that lo (the paths
  // there are unchanged). On long paths this turns each FFC's cost from the
  // whole prefix into the stretch up to the next conflict.
  std::optional<Conflict> FirstConflict() {
    const std::size_t from = std::min(free_before_, Last());
    if (from == 0) return ctx_.backend().FindFirstConflict(paths_);
    PathSet rest;
    rest.reserve(paths_.size());
    for (const RobotPath& p : paths_) rest.push_back(Slice(p, from, Last()));
    std::optional<Conflict> c = ctx_.backend().FindFirstConflict(rest);
    if (c.has_value()) c->t += from;
    return c;
  }

  // True iff the robots' states at timestep t are mutually collision-free.
  bool StatesFree(ValidationBackend& sub, const std::vector<int>& robots, std::size_t t) {
    PathSet states;
    for (const int r : robots) states.push_back(Slice(paths_[r], t, t));
    MeteredBackend metered(sub, &ctx_.stats().primitives);
    MvOptions o;
    o.check_environment = false;  // every state lies on an environment-valid path
    const bool free = metered.MotionValidation(states, o);
    if (!metered.ok()) sub_error_ = metered.error();
    return free;
  }

  // The robot outside `robots` of lowest index whose path collides with one
  // of theirs inside `window`; else the lowest index outside `robots`.
  int RobotToAdd(const std::vector<int>& robots, TimeWindow window) {
    std::vector<const RobotPath*> others;
    for (const int r : robots) others.push_back(&paths_[r]);
    int fallback = -1;
    for (int k = 0; k < n_; ++k) {
      if (Contains(robots, k)) continue;
      if (fallback < 0) fallback = k;
      const RobotPath segment = Slice(paths_[k], window.lo, window.hi);
      if (!ctx_.backend().PrioritizedMotionValid(k, segment, window.lo, robots, others)) return k;
    }
    return fallback;
  }

  // The cheapest repair of the original ARC's escalation: one robot of the
  // pair waits at its state at lo. Accepted only if the pair is then free
  // for the rest of the paths.
  absl::StatusOr<bool> TryWait(const std::vector<int>& robots, TimeWindow window,
                               std::size_t half_width) {
    absl::StatusOr<ValidationBackend*> sub = subteams_.Get(robots);
    if (!sub.ok()) return sub.status();
    MeteredBackend metered(**sub, &ctx_.stats().primitives);
    PathSet& paths = paths_;
    for (int k = static_cast<int>(robots.size()) - 1; k >= 0; --k) {
      const int waiter = robots[k];
      for (std::size_t wait = std::max<std::size_t>(half_width, 1); wait <= 4 * half_width;
           wait *= 2) {
        const RobotPath& p = paths[waiter];
        std::vector<float> s(p.states().begin(),
                             p.states().begin() + (window.lo + 1) * p.dimension());
        for (std::size_t d = 0; d < wait; ++d)
          s.insert(s.end(), p.StateAt(window.lo), p.StateAt(window.lo) + p.dimension());
        s.insert(s.end(), p.states().begin() + (window.lo + 1) * p.dimension(), p.states().end());
        RobotPath waited = *RobotPath::FromStates(p.dimension(), std::move(s));
        PathSet pair;
        for (const int r : robots) {
          const RobotPath& q = r == waiter ? waited : paths[r];
          pair.push_back(Slice(q, window.lo, std::max(waited.size(), p.size()) - 1));
        }
        MvOptions o;
        o.check_environment = false;  // waiting on a valid path stays valid
        if (metered.MotionValidation(pair, o)) {
          paths[waiter] = std::move(waited);
          TrimAndPad(&paths);
          free_before_ = window.lo;
          ++wait_repairs_;
          return true;
        }
        if (!metered.ok()) return absl::InternalError(metered.error().message());
      }
    }
    return false;
  }

  // The local solution of `robots` against every other robot's path inside
  // the window (prioritized MV), for check_others: -1 if it clears them all,
  // else the lowest-numbered robot it collides with.
  int FirstOtherHit(const std::vector<int>& robots, TimeWindow window, const PathSet& local) {
    std::vector<int> others;
    std::vector<const RobotPath*> others_paths;
    for (int k = 0; k < n_; ++k) {
      if (Contains(robots, k)) continue;
      others.push_back(k);
      others_paths.push_back(&paths_[k]);
    }
    for (std::size_t k = 0; k < robots.size(); ++k) {
      if (others.empty() || ctx_.backend().PrioritizedMotionValid(robots[k], local[k], window.lo,
                                                                  others, others_paths)) {
        continue;
      }
      for (std::size_t o = 0; o < others.size(); ++o) {
        if (!ctx_.backend().PrioritizedMotionValid(robots[k], local[k], window.lo, {others[o]},
                                                   {others_paths[o]})) {
          return others[o];
        }
      }
    }
    return -1;
  }

  absl::Status Resolve(const Conflict& c) {
    const std::size_t w0 = static_cast<std::size_t>(params_.initial_window);
    std::vector<int> robots = {c.robot_i, c.robot_j};
    std::size_t w = w0;
    // A conflict inside the window of an earlier repair: if that repair had
    // both robots, it failed to keep them apart, so its grown window and
    // its robots are taken over; if it had one of them, that is one more
    // conflict of its robots with outsiders there, and after couple_after
    // of them they are planned together.
    const TimeWindow around = ConflictWindow(c.t, w0, Last());
    for (auto it = repairs_.begin(); it != repairs_.end();) {
      const bool i_in = Contains(it->robots, c.robot_i), j_in = Contains(it->robots, c.robot_j);
      bool take = false;
      if (Overlap(it->window, around)) {
        if (i_in && j_in) {
          take = true;
        } else if (i_in || j_in) {
          take = params_.couple_after > 0 && ++it->hits >= params_.couple_after;
        }
      }
      if (take) {
        for (const int r : it->robots) {
          if (!Contains(robots, r)) robots.push_back(r);
        }
        w = std::max(w, it->half_width);
        it = repairs_.erase(it);
      } else {
        ++it;
      }
    }
    std::sort(robots.begin(), robots.end());
    if (params_.wait_repair && robots.size() == 2) {
      absl::StatusOr<bool> waited = TryWait(robots, ConflictWindow(c.t, w, Last()), w);
      if (!waited.ok()) return waited.status();
      if (*waited) return absl::OkStatus();
    }

    CompositeRrtConnectParams composite;
    composite.range = params_.composite_range;
    int hits = 0;
    for (;;) {
      if (absl::Status s = ctx_.CheckLimits(0); !s.ok()) return s;
      const std::size_t last = Last();
      TimeWindow window = ConflictWindow(c.t, w, last);
      absl::StatusOr<ValidationBackend*> sub = subteams_.Get(robots);
      if (!sub.ok()) return sub.status();
      while (window.hi < last && !StatesFree(**sub, robots, window.hi)) {
        window.hi = std::min(last, window.hi + w0);
      }
      if (!sub_error_.ok()) return absl::InternalError(sub_error_.message());
      const bool whole_paths = window.lo == 0 && window.hi == last;
      const bool whole_team = whole_paths && static_cast<int>(robots.size()) == n_;

      CompositeConfig local_start, local_goal;
      for (const int r : robots) {
        local_start.push_back(StateVector(paths_[r], window.lo));
        local_goal.push_back(StateVector(paths_[r], window.hi));
      }
      // Samples near the paths being repaired: their box over the window,
      // padded by a margin that grows with the window.
      std::optional<ConfigurationSampler> box;
      if (params_.local_margin > 0) box = LocalBox(robots, window, double(w) / double(w0));
      composite.space = box.has_value() ? &*box : nullptr;
      // The sub-team's MV, metered into the same statistics; the whole team
      // as one composite problem gets everything that is left.
      MeteredBackend sub_metered(**sub, &ctx_.stats().primitives);
      SearchContext local_ctx = ctx_.WithBackend(sub_metered);
      if (!whole_team) {
        local_ctx = local_ctx.WithIterationBudget(
            static_cast<uint64_t>(params_.subproblem_iterations) * robots.size());
      }
      ++attempts_;
      PathSet local_paths;
      const absl::Status local =
          PlanCompositeRrtConnect(local_ctx, local_start, local_goal, composite, &local_paths);
      if (absl::Status s = ctx_.CheckLimits(0); !s.ok()) return s;  // deadline, caps, errors
      if (local.ok()) {
        Shortcut(
            params_.shortcut_attempts, ctx_.rng(),
            [&](const std::vector<float>& qa, const std::vector<float>& qb) {
              return sub_metered.MotionValidation(qa, qb);
            },
            &local_paths);
        if (absl::Status s = local_ctx.BackendStatus(); !s.ok()) return s;
        const int hit = params_.check_others ? FirstOtherHit(robots, window, local_paths) : -1;
        if (absl::Status s = ctx_.BackendStatus(); !s.ok()) return s;
        if (hit >= 0) {
          // The repair would collide with that robot inside the window: try
          // other seeds, then plan it with the others.
          if (++hits >= params_.others_retries) {
            hits = 0;
            robots.push_back(hit);
            std::sort(robots.begin(), robots.end());
          }
          continue;
        }
        SpliceLocalSolution(robots, window, local_paths, &paths_);
        free_before_ = window.lo;
        ++solved_;
        robots_sum_ += robots.size();
        robots_max_ = std::max(robots_max_, robots.size());
        window_sum_ += window.length();
        window_max_ = std::max(window_max_, window.length());
        repairs_.push_back({robots, w, {window.lo, window.lo + local_paths[0].size() - 1}});
        return absl::OkStatus();
      } else if (local.code() != absl::StatusCode::kResourceExhausted) {
        return absl::InternalError(
            absl::StrCat("subproblem of ", robots.size(), " robots: ", local.ToString()));
      }
      // Failed: grow the window, then the robot set.
      if (!whole_paths) {
        w = Grown(w);
      } else if (!whole_team) {
        robots.push_back(RobotToAdd(robots, window));
        std::sort(robots.begin(), robots.end());
      }
    }
  }

  const ArcParams& params_;
  const PlanningProblem& problem_;
  SearchContext& ctx_;
  SubteamBackends subteams_;
  PathSet& paths_;
  const int n_;
  std::vector<Repair> repairs_;
  absl::Status sub_error_;
  std::size_t free_before_ = 0;  // no conflict before this timestep (see FirstConflict)
  std::size_t solved_ = 0, attempts_ = 0, wait_repairs_ = 0;
  std::size_t robots_sum_ = 0, robots_max_ = 0, window_sum_ = 0, window_max_ = 0;
};

}  // namespace

TimeWindow ConflictWindow(std::size_t t, std::size_t half_width, std::size_t last) {
  TimeWindow w;
  w.lo = t > half_width ? t - half_width : 0;
  w.hi = std::min(last, t + half_width);
  if (w.lo > w.hi) w.lo = w.hi;  // t past the end: the window is the last state
  return w;
}

void SpliceLocalSolution(absl::Span<const int> robots, TimeWindow window, const PathSet& local,
                         PathSet* paths) {
  for (std::size_t k = 0; k < robots.size(); ++k) {
    RobotPath& p = (*paths)[robots[k]];
    // Storage for the whole result up front (reserving after the prefix
    // copied the prefix into a second allocation).
    const std::size_t total =
        window.lo + local[k].size() + (p.size() > window.hi ? p.size() - window.hi : 0);
    RobotPath spliced = Slice(p, 0, window.lo, total);
    spliced.Resize(window.lo);  // the prefix before lo (padded if p is shorter)
    spliced.AppendPath(local[k]);
    spliced.AppendPath(p, window.hi + 1);
    p = std::move(spliced);
  }
  TrimAndPad(paths);
}

absl::Status ArcPlanner::DoCheckParams() const {
  if (!(params_.range > 0) || !(params_.composite_range > 0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("range and composite_range must be positive, got %f and %f", params_.range,
                        params_.composite_range));
  }
  if (params_.shortcut_attempts < 0 || params_.couple_after < 0 || params_.others_retries < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "shortcut_attempts and couple_after must not be negative, others_retries must be at "
        "least 1; got %d, %d and %d",
        params_.shortcut_attempts, params_.couple_after, params_.others_retries));
  }
  if (params_.initial_window < 1 || params_.subproblem_iterations < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "initial_window and subproblem_iterations must be at least 1, got %d and %d",
        params_.initial_window, params_.subproblem_iterations));
  }
  if (params_.window_growth < 0 || !(params_.window_factor >= 1) ||
      (params_.window_factor == 1 && params_.window_growth == 0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the window must grow: window_factor >= 1 and window_growth >= 0, not both neutral; got "
        "%g and %d",
        params_.window_factor, params_.window_growth));
  }
  return absl::OkStatus();
}

absl::Status ArcPlanner::DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                                PathSet* paths) {
  ArcSearch search(params_, problem, ctx, paths);
  const absl::Status s = search.Run();
  search.ReportCounters();
  return s;
}

}  // namespace vamrmp
