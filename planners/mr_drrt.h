// MR-dRRT (paper Sec. III-C; Solovey, Salzman and Halperin's discrete RRT):
// one PRM roadmap per robot, built with the single-robot primitives
// (StateValid, RobotMotionValid with rake), then an RRT over the implicit
// tensor product of the roadmaps, whose composite edges are validated with
// MotionValidation skipping the robot-obstacle checks the roadmaps already
// did, and a connect-to-goal step validated with the full MotionValidation.
//
//   PlannerParams params = *DefaultPlannerParams("mr_drrt", "cage");   // planner_registry.h
//   PlanResult r = (*MakePlanner("mr_drrt", params))->Plan({team, start, goal}, options, *mv);
//   // r.stats.phase_seconds: {"roadmap", s}, {"search", s}
//
// Roadmaps (one per robot, PRM): start and goal are vertices 0 and 1, then
// roadmap_size - 2 uniform samples that pass StateValid; each vertex is
// joined to its k nearest vertices. An edge's motion is checked with
// RobotMotionValid (rake) when it is made (lazy = false) or the first time
// the search moves the robot along it (lazy = true, Lazy PRM: the search
// touches a small fraction of the edges); an edge that fails is removed.
//
// Search over the tensor-product graph (one round = n_it expansions, then
// the connection attempts):
//  - a tree vertex is one roadmap vertex per robot; the root is the start;
//  - dRRT's expansion: a uniform composite sample, the tree vertex nearest
//    to it (Euclidean distance in the composite C-space), and every robot's
//    direction oracle: the roadmap neighbour whose direction makes the
//    smallest angle with the direction to that robot's sample, or staying
//    put when that move would take it farther from the sample;
//  - dRRT*'s informed expansion (with probability goal_bias, and for as
//    long as it improves): from the tree vertex of smallest summed roadmap
//    distance to the goal, every robot takes the next hop of its shortest
//    roadmap path; when that step is blocked, a detour (one or two random
//    robots take a dRRT step) and the descent goes on from there;
//  - a blocked composite step is retried once with a random half of the
//    moving robots waiting (robots in each other's way pass one by one);
//  - every new tree edge is validated with MV, check_environment = false;
//  - connect: from the tree vertex nearest to the goal and from the one of
//    smallest roadmap distance, the straight composite motion to the goal,
//    validated with MV, check_environment = true.
//
// A composite edge moves every robot along its own roadmap edge at full
// speed, exactly the states the roadmap validated (its own 1/128 grid), and
// lets a robot that arrives first wait at its vertex until the slowest one
// arrives. Interpolating every robot over the slowest robot's duration (the
// straight composite motion's grid) would put a robot at states its roadmap
// check never saw, and skipping the environment checks would then be
// unsound. The returned path is the concatenation of exactly the PathSets
// that were validated.
#ifndef VAMRMP_PLANNERS_MR_DRRT_H_
#define VAMRMP_PLANNERS_MR_DRRT_H_

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"
#include "planners/planner.h"
#include "planners/search_context.h"
#include "primitives/path.h"

namespace vamrmp {

struct MrDrrtParams {
  // Valid vertices per robot roadmap (start and goal included).
  int roadmap_size = 100;
  // Each vertex is joined to its k nearest vertices.
  int k = 10;
  // Expansions per round, between two rounds of connect-to-goal attempts.
  int n_it = 8;
  // Probability that an expansion not already descending starts a dRRT*
  // descent from the tree vertex of smallest roadmap distance to the goal
  // (instead of a dRRT expansion towards a uniform sample).
  double goal_bias = 0.3;
  // Probability that a stuck descent (its next composite step collides or
  // does not improve) continues from a detour: one or two random robots
  // step towards a uniform sample, then the descent resumes from there.
  double detour = 1.0;
  // When a robot's start and goal are in different components (eager: after
  // building; lazy: after failed edges were removed), its roadmap grows by
  // roadmap_size / 4 samples at a time up to this multiple of roadmap_size.
  double max_growth = 4.0;
  // Lazy roadmap (Lazy PRM): edges join the k nearest vertices unchecked
  // and are validated with RobotMotionValid the first time the search moves
  // a robot along them; an edge that fails is removed and the robot's goal
  // distances are recomputed. The search moves robots only along checked
  // edges either way; lazy = false checks every edge while building.
  bool lazy = true;
};

// A PRM roadmap of one robot: vertices (0 = start, 1 = goal) and undirected
// edges, each either checked (its motion passed RobotMotionValid on the
// 1/128 grid) or, in a lazy roadmap, a candidate not checked yet. Edges
// that failed their check are not in `neighbours`.
struct RobotRoadmap {
  int dimension = 0;
  std::vector<float> vertices;               // vertex-major: vertices[v * dimension + j]
  std::vector<std::vector<int>> neighbours;  // in the order the edges were made
  std::unordered_set<uint64_t> checked;      // EdgeKey of every checked edge
  uint64_t edges_checked = 0, edges_rejected = 0;

  int size() const { return static_cast<int>(neighbours.size()); }
  const float* vertex(int v) const { return vertices.data() + std::size_t(v) * dimension; }
  static uint64_t EdgeKey(int u, int v) {
    return (uint64_t(std::min(u, v)) << 32) | uint64_t(std::max(u, v));
  }
  bool Checked(int u, int v) const { return checked.count(EdgeKey(u, v)) != 0; }
  // True iff start and goal are in one connected component (checked and
  // candidate edges).
  bool Connected() const;
};

// Checks the roadmap edge u - v of `robot` with RobotMotionValid unless it
// was checked before; a failing edge is removed from the roadmap. Returns
// whether the edge is valid (false also on a backend error: see
// backend.ok()).
bool CheckRoadmapEdge(MeteredBackend& backend, int robot, int u, int v, RobotRoadmap* roadmap);

// Builds robot `robot`'s roadmap from `start` and `goal` (trusted: the
// Planner boundary checked them) with ctx's backend, generator and deadline.
// kDeadlineExceeded when the deadline passes, kInternal on a backend error.
absl::Status BuildRoadmap(const SearchContext& ctx, int robot, absl::Span<const float> start,
                          absl::Span<const float> goal, const MrDrrtParams& params,
                          RobotRoadmap* roadmap);

// The composite edge from the tuple `from` to `to` (one roadmap vertex per
// robot; to[i] == from[i] or a roadmap neighbour of it): robot i's path is
// its roadmap edge on its own grid (one state when it stays), padded by the
// backends with its last state. `paths` is refilled (one path per robot).
void CompositeEdgePaths(absl::Span<const RobotRoadmap> roadmaps, absl::Span<const int> from,
                        absl::Span<const int> to, PathSet* paths);

// The check the search runs on a composite edge: robot-robot only (the
// roadmap edges are free of the environment).
MvOptions CompositeEdgeMvOptions();

class MrDrrtPlanner : public Planner {
 public:
  explicit MrDrrtPlanner(const MrDrrtParams& params = {}) : params_(params) {}
  std::string name() const override { return "mr_drrt"; }

 private:
  // kInvalidArgument naming the first parameter out of range.
  absl::Status DoCheckParams() const override;
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx, PathSet* paths) override;

  MrDrrtParams params_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_MR_DRRT_H_
