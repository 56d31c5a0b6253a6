// MR-dRRT (paper Sec. III-C; Solovey, Salzman and Halperin's discrete RRT):
// one PRM roadmap per robot, built with the single-robot primitives
// (StateValid, RobotMotionValid with rake), then an RRT over the implicit
// tensor product of the roadmaps, whose composite edges are validated with
// MotionValidation skipping the robot-obstacle checks the roadmaps already
// did, and a connect-to-goal step validated with the full MotionValidation.
//
//   MrDrrtPlanner planner({.roadmap_size = 400, .k = 10});
//   PlanResult r = planner.Plan({team, start, goal}, {.seed = 3, .time_limit_seconds = 10}, *mv);
//   // r.stats: the roadmap and search phases' wall times are in phase_seconds
//
// Search (one round = n_it expansions, then one connection attempt):
//  - a tree vertex is one roadmap vertex per robot; the root is the start;
//  - expand: sample a composite configuration (the goal with probability
//    goal_bias), take the tree vertex nearest to it (Euclidean distance in
//    the composite C-space), and let every robot's direction oracle pick the
//    roadmap neighbour whose direction makes the smallest angle with the
//    direction to that robot's sample, or stay put when that move would
//    take it farther from the sample; a new vertex is validated (MV,
//    check_environment = false) and added with its edge;
//  - connect: the tree vertex nearest to the composite goal tries the
//    straight composite motion to it (MV, check_environment = true).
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
#include "planners/random.h"
#include "primitives/path.h"

namespace vamrmp {

struct MrDrrtParams {
  // Valid vertices per robot roadmap (start and goal included).
  int roadmap_size = 100;
  // Each vertex is connected to its k nearest vertices (edges validated).
  int k = 10;
  // Expansions per round, between two connect-to-goal attempts.
  int n_it = 8;
  // Probability that an expansion aims at the goal instead of a uniform
  // sample: a robot whose roadmap neighbour leads towards its goal takes it.
  double goal_bias = 0.05;
  // Probability that a stuck descent (its next composite step collides or
  // does not improve) continues from a detour: one or two random robots
  // step towards a uniform sample, then the descent resumes from there.
  double detour = 1.0;
  // When start and goal of a robot end up in different components, the
  // roadmap grows by roadmap_size / 4 samples at a time up to this multiple
  // of roadmap_size.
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
// Planner boundary checked them). kDeadlineExceeded when the deadline passes,
// kInternal on a backend error.
absl::Status BuildRoadmap(MeteredBackend& backend, int robot, absl::Span<const float> start,
                          absl::Span<const float> goal, const MrDrrtParams& params,
                          const Deadline& deadline, Rng& rng, RobotRoadmap* roadmap);

// The composite edge from the tuple `from` to `to` (one roadmap vertex per
// robot; to[i] == from[i] or a roadmap neighbour of it): robot i's path is
// its roadmap edge on its own grid (one state when it stays), padded by the
// backends with its last state. `paths` is resized to the team.
void CompositeEdgePaths(absl::Span<const RobotRoadmap> roadmaps, absl::Span<const int> from,
                        absl::Span<const int> to, PathSet* paths);

// The check the search runs on a composite edge: robot-robot only (the
// roadmap edges are free of the environment).
MvOptions CompositeEdgeMvOptions();

class MrDrrtPlanner : public Planner {
 public:
  explicit MrDrrtPlanner(const MrDrrtParams& params = {}) : params_(params) {}
  std::string name() const override { return "mr_drrt"; }
  PlanResult Plan(const PlanningProblem& problem, const PlannerOptions& options,
                  ValidationBackend& backend) override;

 private:
  MrDrrtParams params_;
};

// kInvalidArgument naming the first parameter out of range.
absl::Status ValidateMrDrrtParams(const MrDrrtParams& params);

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_MR_DRRT_H_
