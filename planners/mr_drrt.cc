#include "planners/mr_drrt.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "absl/strings/str_format.h"
#include "planners/node_store.h"
#include "planners/sampler.h"

namespace vamrmp {
namespace {

// Rejection sampling gives up on a roadmap after this many draws per
// missing vertex: a robot whose free space is that small is better served
// by the vertices it has (start, goal and the samples found so far).
constexpr int kSampleAttemptsPerVertex = 1000;

double SquaredDistance(const float* a, const float* b, int dim) {
  double d2 = 0;
  for (int j = 0; j < dim; ++j) {
    const double e = static_cast<double>(a[j]) - static_cast<double>(b[j]);
    d2 += e * e;
  }
  return d2;
}

// The states of the roadmap edge u -> v on the robot's 1/128 grid, into
// `path`. They are computed from the lower vertex id to the higher one and
// reversed when the edge is taken the other way, so a robot crossing an
// edge in either direction is at exactly the states RobotMotionValid
// checked (interpolating from the other end would round differently).
void RoadmapEdgePath(const RobotRoadmap& rm, int u, int v, RobotPath* path) {
  const int dim = rm.dimension;
  const float* a = rm.vertex(std::min(u, v));
  const float* b = rm.vertex(std::max(u, v));
  path->AssignMotion(a, b, MotionTimesteps({a, std::size_t(dim)}, {b, std::size_t(dim)}));
  if (u > v) {
    const std::size_t n = path->size();
    for (std::size_t t = 0; t < n / 2; ++t) {
      std::swap_ranges(path->MutableStateAt(t), path->MutableStateAt(t) + dim,
                       path->MutableStateAt(n - 1 - t));
    }
  }
}

class UnionFind {
 public:
  void Add() { parent_.push_back(static_cast<int>(parent_.size())); }
  int Find(int v) {
    while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
    return v;
  }
  void Union(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

// Grows one robot's roadmap: rejection-sampled vertices, each joined to its
// k nearest vertices (candidate pairs made once each). Lives as long as the
// search, which repairs a lazy roadmap through it.
class RoadmapBuilder {
 public:
  RoadmapBuilder(const SearchContext& ctx, int robot, const MrDrrtParams& params,
                 RobotRoadmap* roadmap)
      : ctx_(ctx),
        robot_(robot),
        params_(params),
        roadmap_(*roadmap),
        space_(ConfigurationSampler::ForRobot(ctx.team().model(robot))),
        cap_(std::max(params.roadmap_size,
                      static_cast<int>(std::ceil(params.max_growth * params.roadmap_size)))),
        growth_(std::max(1, params.roadmap_size / 4)) {}

  absl::Status Build(absl::Span<const float> start, absl::Span<const float> goal) {
    roadmap_ = RobotRoadmap();
    roadmap_.dimension = space_.dimension();
    AddVertex(start.data());
    AddVertex(goal.data());
    if (absl::Status s = AddSamples(std::max(2, params_.roadmap_size)); !s.ok()) return s;
    // An eager roadmap knows its components: grow until start and goal
    // share one (a lazy one is repaired during the search, see Repair).
    while (!params_.lazy && components_.Find(0) != components_.Find(1)) {
      const int before = roadmap_.size();
      if (absl::Status s = AddSamples(std::min(cap_, before + growth_)); !s.ok()) return s;
      if (roadmap_.size() == before) break;  // at the cap, or no free sample found
    }
    return absl::OkStatus();
  }

  // After lazy edges failed and the start no longer reaches the goal: k
  // more candidate edges from the start and from the goal, and growth_ more
  // vertices while under the cap. The deadline and backend errors surface
  // in the search's next CheckLimits.
  void Repair() {
    for (const int v : {0, 1}) {
      if (!Connect(v).ok()) return;
    }
    if (roadmap_.size() < cap_) (void)AddSamples(std::min(cap_, roadmap_.size() + growth_));
  }

 private:
  void AddVertex(const float* q) {
    roadmap_.vertices.insert(roadmap_.vertices.end(), q, q + space_.dimension());
    roadmap_.neighbours.emplace_back();
    components_.Add();
    paired_.push_back(0);
  }

  absl::Status Expired() const {
    return absl::DeadlineExceededError(absl::StrFormat(
        "time limit reached while building the roadmap of robot %d (%d vertices)", robot_,
        roadmap_.size()));
  }

  // Adds valid samples until the roadmap has `size` vertices (or the
  // attempts run out), then connects each new vertex (and, on the first
  // call, start and goal).
  absl::Status AddSamples(int size) {
    const int first = roadmap_.size() == 2 ? 0 : roadmap_.size();
    std::vector<float> q(space_.dimension());
    MeteredBackend& backend = ctx_.backend();
    const int64_t max_attempts = int64_t{kSampleAttemptsPerVertex} * (size - roadmap_.size());
    for (int64_t attempt = 0; roadmap_.size() < size && attempt < max_attempts; ++attempt) {
      if (ctx_.deadline().Expired()) return Expired();
      space_.Sample(ctx_.rng(), q.data());
      if (backend.StateValid(robot_, q)) AddVertex(q.data());
      if (!backend.ok()) return ctx_.BackendStatus();
    }
    for (int v = first; v < roadmap_.size(); ++v) {
      if (absl::Status s = Connect(v); !s.ok()) return s;
    }
    return absl::OkStatus();
  }

  // Edges from v to its k nearest vertices not paired with it before (ties
  // to the lower id): each pair is an edge candidate at most once.
  absl::Status Connect(int v) {
    RobotRoadmap& rm = roadmap_;
    const int dim = space_.dimension();
    // Written field by field into storage sized once: push_back built each
    // pair on the stack and reloaded it whole, a failed store-to-load
    // forward per vertex (a sixth of this function's time).
    candidates_.resize(static_cast<std::size_t>(rm.size()) - 1);
    for (int u = 0, m = 0; u < rm.size(); ++u) {
      if (u == v) continue;
      candidates_[m].first = SquaredDistance(rm.vertex(u), rm.vertex(v), dim);
      candidates_[m++].second = u;
    }
    const std::size_t k = std::min<std::size_t>(params_.k + paired_[v], candidates_.size());
    // The k smallest (distance, id) pairs, in order (a total order: ids differ).
    std::nth_element(candidates_.begin(), candidates_.begin() + k, candidates_.end());
    std::sort(candidates_.begin(), candidates_.begin() + k);
    for (std::size_t c = 0, made = 0; c < k && made < std::size_t(params_.k); ++c) {
      const int u = candidates_[c].second;
      if (!paired_set_.insert(RobotRoadmap::EdgeKey(u, v)).second) continue;
      ++made;
      ++paired_[u];
      ++paired_[v];
      if (ctx_.deadline().Expired()) return Expired();
      rm.neighbours[u].push_back(v);
      rm.neighbours[v].push_back(u);
      if (params_.lazy || CheckRoadmapEdge(ctx_.backend(), robot_, u, v, &rm)) {
        components_.Union(u, v);
      }
      if (!ctx_.backend().ok()) return ctx_.BackendStatus();
    }
    return absl::OkStatus();
  }

  const SearchContext& ctx_;
  const int robot_;
  const MrDrrtParams& params_;
  RobotRoadmap& roadmap_;
  const ConfigurationSampler space_;
  const int cap_, growth_;  // vertex cap, and vertices added per growth step
  UnionFind components_;    // over made edges (checked or candidates)
  std::unordered_set<uint64_t> paired_set_;
  std::vector<int> paired_;  // per vertex: candidate pairs it is in
  std::vector<std::pair<double, int>> candidates_;
};

// The direction oracle: from vertex v, the neighbour whose direction makes
// the smallest angle with the direction to `target`, or v itself (stay put)
// when v has no neighbour or the best-aligned one is farther from `target`
// than v is. Ties go to the first neighbour.
int DirectionOracle(const RobotRoadmap& rm, int v, const float* target) {
  const int dim = rm.dimension;
  const float* q = rm.vertex(v);
  const double to_target = SquaredDistance(target, q, dim);
  if (to_target == 0 || rm.neighbours[v].empty()) return v;
  int best = -1;
  double best_cos = -std::numeric_limits<double>::infinity();
  for (const int u : rm.neighbours[v]) {
    const float* p = rm.vertex(u);
    double dot = 0, length2 = 0;
    for (int j = 0; j < dim; ++j) {
      const double e = static_cast<double>(p[j]) - static_cast<double>(q[j]);
      dot += e * (static_cast<double>(target[j]) - static_cast<double>(q[j]));
      length2 += e * e;
    }
    const double cos = dot / std::sqrt(length2 * to_target);
    if (cos > best_cos) {
      best_cos = cos;
      best = u;
    }
  }
  return SquaredDistance(target, rm.vertex(best), dim) < to_target ? best : v;
}

// Shortest-path distances to the goal (vertex 1) over one roadmap's made
// edges, and the neighbour on such a path ("next hop"): dRRT*'s heuristic.
// Unreachable vertices have distance infinity and stay put.
struct GoalHeuristic {
  std::vector<double> to_goal;
  std::vector<int> next_hop;

  explicit GoalHeuristic(const RobotRoadmap& rm) {
    const int n = rm.size();
    to_goal.assign(n, std::numeric_limits<double>::infinity());
    next_hop.resize(n);
    std::iota(next_hop.begin(), next_hop.end(), 0);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    to_goal[1] = 0;
    open.push({0.0, 1});
    while (!open.empty()) {
      const auto [d, v] = open.top();
      open.pop();
      if (d > to_goal[v]) continue;
      for (const int u : rm.neighbours[v]) {
        const double du = d + std::sqrt(SquaredDistance(rm.vertex(u), rm.vertex(v), rm.dimension));
        if (du < to_goal[u]) {
          to_goal[u] = du;
          next_hop[u] = v;
          open.push({du, u});
        }
      }
    }
  }
};

// The tree vertices' tuples (one roadmap vertex per robot), hashed so that
// "already in the tree" is one lookup. Index kProbe stands for the tuple
// being built.
class TupleSet {
 public:
  explicit TupleSet(int robots)
      : robots_(robots), set_(64, Hash{this}, Equal{this}), probe_(robots) {}
  TupleSet(const TupleSet&) = delete;  // the hash functors point at this
  TupleSet& operator=(const TupleSet&) = delete;

  const int* tuple(int node) const {
    return node == kProbe ? probe_.data() : tuples_.data() + std::size_t(node) * robots_;
  }
  std::vector<int>& probe() { return probe_; }
  // The node holding the probe's tuple, or -1.
  int ProbeKnown() const {
    const auto it = set_.find(kProbe);
    return it == set_.end() ? -1 : *it;
  }
  // Adds the probe as the next node.
  void AddProbe() {
    tuples_.insert(tuples_.end(), probe_.begin(), probe_.end());
    set_.insert(static_cast<int>(tuples_.size() / robots_) - 1);
  }

 private:
  static constexpr int kProbe = -1;
  struct Hash {
    const TupleSet* s;
    std::size_t operator()(int node) const {
      const int* t = s->tuple(node);
      uint64_t h = 1469598103934665603ull;  // FNV-1a over the vertex ids
      for (int i = 0; i < s->robots_; ++i) h = (h ^ uint32_t(t[i])) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  struct Equal {
    const TupleSet* s;
    bool operator()(int a, int b) const {
      return std::equal(s->tuple(a), s->tuple(a) + s->robots_, s->tuple(b));
    }
  };

  int robots_;
  std::vector<int> tuples_;
  std::unordered_set<int, Hash, Equal> set_;
  std::vector<int> probe_;
};

// The discrete RRT over the tensor product of the roadmaps.
class DrrtSearch {
 public:
  DrrtSearch(const PlanningProblem& problem, std::vector<RobotRoadmap>& roadmaps,
             std::vector<RoadmapBuilder>& builders, const MrDrrtParams& params,
             const SearchContext& ctx)
      : roadmaps_(roadmaps),
        builders_(builders),
        params_(params),
        ctx_(ctx),
        backend_(ctx.backend()),
        rng_(ctx.rng()),
        robots_(static_cast<int>(roadmaps.size())),
        tuples_(robots_) {
    for (int i = 0; i < robots_; ++i) {
      offsets_.push_back(composite_dim_);
      spaces_.push_back(ConfigurationSampler::ForRobot(ctx.team().model(i)));
      composite_dim_ += spaces_[i].dimension();
      heuristics_.push_back(Heuristic(i));
    }
    goal_.resize(composite_dim_);
    for (int i = 0; i < robots_; ++i) {
      std::copy(problem.goal[i].begin(), problem.goal[i].end(), goal_.begin() + offsets_[i]);
    }
    q_.resize(composite_dim_);
    for (int i = 0; i < robots_; ++i) {
      edge_.emplace_back(spaces_[i].dimension());
      connect_.emplace_back(spaces_[i].dimension());
    }
    edge_cache_.resize(robots_);
    tree_.Init(composite_dim_, std::min<std::size_t>(ctx.options().max_nodes, 1 << 10));
    std::fill(tuples_.probe().begin(), tuples_.probe().end(), 0);  // the start everywhere
    AddProbe(-1);
  }

  // Searches until the goal is reached or a limit is hit; on success,
  // `paths` holds the solution.
  absl::Status Run(PathSet* paths) {
    int reached = -1, connected_from = -1;
    int greedy_from = -1;  // dRRT*: keep descending while the heuristic improves
    while (reached < 0 && connected_from < 0) {
      for (int it = 0; it < params_.n_it && reached < 0; ++it) {
        if (absl::Status s = ctx_.CheckLimits(tree_.size()); !s.ok()) return s;
        ++ctx_.stats().iterations;
        int node = -1;
        if (greedy_from < 0 && rng_.Uniform01() < params_.goal_bias) greedy_from = best_;
        if (greedy_from >= 0) {
          const int from = greedy_from;
          node = Greedy(from);
          greedy_from = node >= 0 && cost_[node] < cost_[from] ? node : -1;
          if (greedy_from < 0 && rng_.Uniform01() < params_.detour) {
            // Stuck: one or two robots step towards a random sample, and the
            // descent goes on from there (around the robot in the way).
            int parent = from;
            node = RandomExpansion(1 + static_cast<int>(rng_.UniformInt(0, 1)), &parent);
            greedy_from = node;
          }
        } else {
          int parent = -1;
          node = RandomExpansion(robots_, &parent);
          greedy_from = node >= 0 && cost_[node] < cost_[parent] ? node : -1;
        }
        if (!backend_.ok()) return ctx_.BackendStatus();
        if (node < 0) continue;
        if (cost_[node] < cost_[best_]) best_ = node;
        const int* t = tuples_.tuple(node);
        if (std::all_of(t, t + robots_, [](int v) { return v == 1; })) reached = node;
      }
      if (reached >= 0) break;
      // Connect: the straight composite motion to the goal from the vertex
      // nearest to it and from the one of smallest heuristic, each tried once.
      for (const int from : {tree_.Nearest(goal_.data()), best_}) {
        if (connect_tried_[from]) continue;
        connect_tried_[from] = true;
        tree_.Get(from, q_.data());
        StraightToGoal(q_.data());
        if (backend_.MotionValidation(connect_)) {
          connected_from = from;
          break;
        }
        if (!backend_.ok()) return ctx_.BackendStatus();
      }
    }
    ctx_.stats().nodes += tree_.size();
    Extract(reached >= 0 ? reached : connected_from, reached < 0, paths);
    return absl::OkStatus();
  }

 private:
  int AddProbe(int parent) {
    tuples_.AddProbe();
    const int* t = tuples_.probe().data();
    double cost = 0;
    for (int i = 0; i < robots_; ++i) {
      const float* v = roadmaps_[i].vertex(t[i]);
      std::copy(v, v + spaces_[i].dimension(), q_.data() + offsets_[i]);
      cost += heuristics_[i].to_goal[t[i]];
    }
    cost_.push_back(cost);
    connect_tried_.push_back(false);
    return tree_.Add(q_.data(), parent);
  }

  // Validates the composite edge from `from` to the probe and adds it: the
  // new node, or -1 when the edge collides. A moving robot whose (lazy)
  // roadmap edge fails its check stays put instead; then the probe may name
  // an existing node, which is returned.
  int TryProbe(int from) {
    const int* t = tuples_.tuple(from);
    std::vector<int>& to = tuples_.probe();
    bool moves = false, stays = false, distances_changed = false;
    for (int i = 0; i < robots_; ++i) {
      if (to[i] == t[i]) continue;
      if (CheckRoadmapEdge(backend_, i, t[i], to[i], &roadmaps_[i])) {
        moves = true;
        continue;
      }
      if (!backend_.ok()) return -1;
      // Distances change only when the edge was on the shortest-path tree.
      if (heuristics_[i].next_hop[t[i]] == to[i] || heuristics_[i].next_hop[to[i]] == t[i]) {
        heuristics_[i] = Heuristic(i);
        distances_changed = true;
      }
      to[i] = t[i];
      stays = true;
    }
    if (distances_changed) UpdateCosts();
    if (!moves) return -1;
    if (stays) {
      if (const int known = tuples_.ProbeKnown(); known >= 0) return known;
    }
    FillCompositeEdge(t, to.data());
    if (!backend_.MotionValidation(edge_, CompositeEdgeMvOptions())) return -1;
    return AddProbe(from);
  }

  // CompositeEdgePaths into edge_, with every robot's edge states computed
  // once per search (the same edges are tried from many tree vertices, and
  // discretising them was the search's largest cost): the same states, by
  // the same function.
  void FillCompositeEdge(const int* from, const int* to) {
    for (int i = 0; i < robots_; ++i) {
      if (from[i] == to[i]) {
        edge_[i].Clear();
        edge_[i].Append(roadmaps_[i].vertex(from[i]));
        continue;
      }
      const uint64_t key = (uint64_t(uint32_t(from[i])) << 32) | uint32_t(to[i]);
      auto it = edge_cache_[i].find(key);
      if (it != edge_cache_[i].end()) {
        // Read in place (the map's values never move), not copied: a copy
        // allocated on every try.
        edge_[i] = RobotPath::View(it->second.dimension(), it->second.states());
        continue;
      }
      RoadmapEdgePath(roadmaps_[i], from[i], to[i], &edge_[i]);
      if (cached_floats_ < kEdgeCacheFloats) {
        cached_floats_ += edge_[i].states().size();
        edge_cache_[i].emplace(key, edge_[i]);
      }
    }
  }

  // Robot i's distances to its goal; a roadmap whose start no longer
  // reaches the goal (its lazy edges failed) is repaired first.
  GoalHeuristic Heuristic(int i) {
    GoalHeuristic h(roadmaps_[i]);
    if (std::isinf(h.to_goal[0])) {
      builders_[i].Repair();
      h = GoalHeuristic(roadmaps_[i]);
    }
    return h;
  }

  // After a roadmap edge was removed: every node's heuristic, and the best.
  void UpdateCosts() {
    for (std::size_t n = 0; n < cost_.size(); ++n) {
      const int* t = tuples_.tuple(static_cast<int>(n));
      double cost = 0;
      for (int i = 0; i < robots_; ++i) cost += heuristics_[i].to_goal[t[i]];
      cost_[n] = cost;
    }
    best_ = static_cast<int>(std::min_element(cost_.begin(), cost_.end()) - cost_.begin());
  }

  // dRRT's expansion: a uniform sample, the tree vertex nearest to it
  // (unless *parent >= 0 names the vertex to expand), then each robot's
  // direction oracle; with movers < robots, only that many robots, drawn at
  // random, move. Returns a new node or -1.
  int RandomExpansion(int movers, int* parent) {
    for (int i = 0; i < robots_; ++i) spaces_[i].Sample(rng_, q_.data() + offsets_[i]);
    if (*parent < 0) *parent = tree_.Nearest(q_.data());
    const int* from = tuples_.tuple(*parent);
    std::vector<int>& to = tuples_.probe();
    std::copy(from, from + robots_, to.begin());
    if (movers >= robots_) {
      for (int i = 0; i < robots_; ++i) {
        to[i] = DirectionOracle(roadmaps_[i], from[i], q_.data() + offsets_[i]);
      }
    } else {
      for (int m = 0; m < movers; ++m) {
        const int i = static_cast<int>(rng_.UniformInt(0, robots_ - 1));
        to[i] = DirectionOracle(roadmaps_[i], from[i], q_.data() + offsets_[i]);
      }
    }
    int moving = 0;
    for (int i = 0; i < robots_; ++i) moving += to[i] != from[i];
    // Only a new vertex counts: an existing one is no expansion.
    const std::size_t before = tree_.size();
    const int node = TryMoves(*parent, moving);
    return tree_.size() > before ? node : -1;
  }

  // dRRT*'s informed expansion: every robot takes the next hop of its
  // shortest roadmap path to its goal. Returns the new node, an existing
  // node with that tuple, or -1.
  int Greedy(int from_node) {
    const int* from = tuples_.tuple(from_node);
    std::vector<int>& to = tuples_.probe();
    int movers = 0;
    for (int i = 0; i < robots_; ++i) {
      to[i] = heuristics_[i].next_hop[from[i]];
      movers += to[i] != from[i];
    }
    return TryMoves(from_node, movers);
  }

  // The composite edge from `from_node` to the probe (in which `movers`
  // robots move); when it collides, once more with a random half of the
  // moving robots staying put (at least one still moves): robots that get
  // in each other's way can then pass one after the other. Returns the new
  // node, an existing node with the probe's tuple, or -1.
  int TryMoves(int from_node, int movers) {
    if (movers == 0) return -1;
    if (const int known = tuples_.ProbeKnown(); known >= 0) return known;
    if (const int added = TryProbe(from_node); added >= 0 || movers == 1) return added;
    if (!backend_.ok()) return -1;
    const int* from = tuples_.tuple(from_node);
    std::vector<int>& to = tuples_.probe();
    int moving = 0;
    for (int i = 0; i < robots_; ++i) moving += to[i] != from[i];
    if (moving == 0) return -1;
    const int keep = static_cast<int>(rng_.UniformInt(0, moving - 1));
    for (int i = 0, m = 0; i < robots_; ++i) {
      if (to[i] == from[i]) continue;
      if (m++ != keep && rng_.Uniform01() < 0.5f) to[i] = from[i];
    }
    if (const int known = tuples_.ProbeKnown(); known >= 0) return known;
    return TryProbe(from_node);
  }

  // The straight composite motion from q to the goal into connect_, every
  // robot interpolated over the slowest robot's duration (validated in full).
  void StraightToGoal(const float* q) {
    int timesteps = 1;
    for (int i = 0; i < robots_; ++i) {
      const std::size_t d = spaces_[i].dimension();
      timesteps = std::max(timesteps,
                           MotionTimesteps({q + offsets_[i], d}, {goal_.data() + offsets_[i], d}));
    }
    for (int i = 0; i < robots_; ++i) {
      connect_[i].AssignMotion(q + offsets_[i], goal_.data() + offsets_[i], timesteps);
    }
  }

  // Root .. `last`, then the connect motion when `connect`; every segment is
  // rebuilt by the function that built it for validation, and robots that
  // arrive early wait, as the backends' padding had them do.
  void Extract(int last, bool connect, PathSet* paths) {
    paths->clear();
    for (int i = 0; i < robots_; ++i) {
      paths->emplace_back(spaces_[i].dimension());
      paths->back().Append(roadmaps_[i].vertex(0));
    }
    // A segment's states after its first (the state before it), padded to
    // the segment's length: one insert per robot and segment, not one per
    // state.
    auto append = [&](const PathSet& segment) {
      const std::size_t end = MaxTimesteps(segment);
      for (int i = 0; i < robots_; ++i) {
        RobotPath& path = (*paths)[i];
        path.AppendPath(segment[i], 1);
        path.AppendCopies(segment[i].StateAt(end), end - segment[i].size());  // its last state
      }
    };
    const std::vector<int> chain = tree_.RootPath(last);
    for (std::size_t k = 1; k < chain.size(); ++k) {
      FillCompositeEdge(tuples_.tuple(chain[k - 1]), tuples_.tuple(chain[k]));
      append(edge_);
    }
    if (connect) append(connect_);
  }

  std::vector<RobotRoadmap>& roadmaps_;  // lazy edges are checked (or removed) as used
  std::vector<RoadmapBuilder>& builders_;
  const MrDrrtParams& params_;
  const SearchContext& ctx_;
  MeteredBackend& backend_;
  Rng& rng_;
  const int robots_;
  int composite_dim_ = 0;
  std::vector<int> offsets_;
  std::vector<ConfigurationSampler> spaces_;
  std::vector<GoalHeuristic> heuristics_;
  std::vector<float> goal_, q_;
  NodeStore tree_;
  TupleSet tuples_;
  std::vector<double> cost_;         // per tree node: the summed heuristic
  int best_ = 0;                     // the tree node of smallest cost_
  std::vector<bool> connect_tried_;  // per tree node
  PathSet edge_, connect_;
  // Per robot: directed roadmap edge (from << 32 | to) -> its states, up to
  // kEdgeCacheFloats floats in all (64 MB; a long search on a large team
  // computes the rest each time).
  static constexpr std::size_t kEdgeCacheFloats = std::size_t{16} << 20;
  std::vector<std::unordered_map<uint64_t, RobotPath>> edge_cache_;
  std::size_t cached_floats_ = 0;
};

}  // namespace

bool CheckRoadmapEdge(MeteredBackend& backend, int robot, int u, int v, RobotRoadmap* rm) {
  const uint64_t key = RobotRoadmap::EdgeKey(u, v);
  if (rm->checked.count(key) != 0) return true;
  RobotPath edge(rm->dimension);
  RoadmapEdgePath(*rm, u, v, &edge);
  ++rm->edges_checked;
  if (backend.RobotMotionValid(robot, edge)) {
    rm->checked.insert(key);
    return true;
  }
  ++rm->edges_rejected;
  for (auto [x, y] : {std::pair<int, int>{u, v}, {v, u}}) {
    std::vector<int>& n = rm->neighbours[x];
    n.erase(std::remove(n.begin(), n.end(), y), n.end());
  }
  return false;
}

bool RobotRoadmap::Connected() const {
  std::vector<bool> seen(neighbours.size(), false);
  std::vector<int> stack = {0};
  seen[0] = true;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    if (v == 1) return true;
    for (const int u : neighbours[v]) {
      if (!seen[u]) {
        seen[u] = true;
        stack.push_back(u);
      }
    }
  }
  return false;
}

absl::Status MrDrrtPlanner::DoCheckParams() const {
  const MrDrrtParams& p = params_;
  if (p.roadmap_size < 2) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "roadmap_size must be at least 2 (start and goal), got %d", p.roadmap_size));
  }
  if (p.k < 1) return absl::InvalidArgumentError(absl::StrFormat("k must be positive, got %d", p.k));
  if (p.n_it < 1) {
    return absl::InvalidArgumentError(absl::StrFormat("n_it must be positive, got %d", p.n_it));
  }
  if (!(p.goal_bias >= 0 && p.goal_bias <= 1)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("goal_bias must be in [0, 1], got %f", p.goal_bias));
  }
  if (!(p.detour >= 0 && p.detour <= 1)) {
    return absl::InvalidArgumentError(absl::StrFormat("detour must be in [0, 1], got %f", p.detour));
  }
  if (!(p.max_growth >= 1 && p.max_growth <= 1000)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("max_growth must be in [1, 1000], got %f", p.max_growth));
  }
  return absl::OkStatus();
}

absl::Status BuildRoadmap(const SearchContext& ctx, int robot, absl::Span<const float> start,
                          absl::Span<const float> goal, const MrDrrtParams& params,
                          RobotRoadmap* roadmap) {
  return RoadmapBuilder(ctx, robot, params, roadmap).Build(start, goal);
}

MvOptions CompositeEdgeMvOptions() {
  MvOptions o;
  o.check_environment = false;
  return o;
}

void CompositeEdgePaths(absl::Span<const RobotRoadmap> roadmaps, absl::Span<const int> from,
                        absl::Span<const int> to, PathSet* paths) {
  paths->resize(roadmaps.size(), RobotPath(1));
  for (std::size_t i = 0; i < roadmaps.size(); ++i) {
    RobotPath& p = (*paths)[i];
    if (p.dimension() != roadmaps[i].dimension) p = RobotPath(roadmaps[i].dimension);
    if (from[i] == to[i]) {
      p.Clear();
      p.Append(roadmaps[i].vertex(from[i]));
    } else {
      RoadmapEdgePath(roadmaps[i], from[i], to[i], &p);
    }
  }
}

absl::Status MrDrrtPlanner::DoPlan(const PlanningProblem& problem, SearchContext& ctx,
                                   PathSet* paths) {
  const int robots = static_cast<int>(problem.team->size());
  PlannerStats& stats = ctx.stats();
  const double t0 = ctx.deadline().Elapsed();
  std::vector<RobotRoadmap> roadmaps(robots);
  std::vector<RoadmapBuilder> builders;
  builders.reserve(robots);  // builders hold references into roadmaps: no reallocation
  absl::Status status;
  for (int i = 0; i < robots && status.ok(); ++i) {
    builders.emplace_back(ctx, i, params_, &roadmaps[i]);
    status = builders[i].Build(problem.start[i], problem.goal[i]);
  }
  const double t1 = ctx.deadline().Elapsed();
  stats.phase_seconds.push_back({"roadmap", t1 - t0});
  if (status.ok()) {
    DrrtSearch search(problem, roadmaps, builders, params_, ctx);
    status = search.Run(paths);
    stats.phase_seconds.push_back({"search", ctx.deadline().Elapsed() - t1});
  }
  for (const RobotRoadmap& rm : roadmaps) stats.nodes += rm.size();
  return status;
}

}  // namespace vamrmp
