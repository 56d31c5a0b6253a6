// The validation primitives as planners and experiments see them, behind one
// interface with three implementations chosen by name:
//   "vamrmp"  SIMD spheres, rake/linear batches (primitives/motion_validation.h)
//   "ss"      sequential spheres: the same sphere model, scalar, one timestep
//             at a time, stops at the first collision (baselines/sequential_sphere.h)
//   "fcl"     FCL 0.7 on triangle meshes, one timestep at a time (baselines/fcl_backend.h)
//
//   std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", team);
//   absl::StatusOr<bool> ok = mv->MotionValidation(paths);                // Alg. 1
//   absl::StatusOr<std::optional<Conflict>> c = mv->FindFirstConflict(paths);  // Alg. 2
//   absl::StatusOr<bool> edge = mv->MotionValidation(q_a, q_b);  // straight motion, no paths
//
// Paths are RobotPath objects on the 1/128 time grid (primitives/path.h),
// one per robot in team order, padded with their last state. A call checks
// the structure of its input (team size, dimensions, empty paths) and
// returns kInvalidArgument naming the robot; the states themselves are
// trusted (RobotPath::FromStates and DiscretiseCompositeMotion validate user
// input), so the hot path scans no floats twice. A straight motion given by
// its endpoints is checked whole at the boundary (a few floats).
//
// A backend keeps scratch buffers: it is not thread-safe; use one per thread.
#ifndef VAMRMP_PRIMITIVES_VALIDATION_BACKEND_H_
#define VAMRMP_PRIMITIVES_VALIDATION_BACKEND_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "primitives/packing.h"
#include "primitives/path.h"
#include "primitives/team.h"

namespace vamrmp {

// Combined: per batch, robot-obstacle (incl. self) checks of every robot,
// then robot-robot. Hierarchical: every robot-obstacle check of the whole
// motion first, then every robot-robot check (Alg. 1).
enum class MvOrder { kCombined, kHierarchical };

const char* MvOrderName(MvOrder order);

struct MvOptions {
  MvOrder order = MvOrder::kCombined;
  Packing packing = Packing::kRake;
  // Robot-obstacle and self-collision checks (false: robot-robot only, as
  // for MR-dRRT's composite edges).
  bool check_environment = true;
  // false = exhaustive: every relation at every timestep is evaluated even
  // after a collision is found (the answer is the same).
  bool early_termination = true;
};

// (timestep, relation) checks: a relation is "robot i vs environment and
// itself" or "robot pair (i, j)". `available` is what the call could check,
// `executed` what it did. Padding lanes are not counted.
struct Effort {
  uint64_t executed = 0;
  uint64_t available = 0;

  void Add(const Effort& e) {
    executed += e.executed;
    available += e.available;
  }
  double Fraction() const { return available == 0 ? 0.0 : double(executed) / double(available); }
};

// The earliest robot-robot collision: timestep t, robots i < j. Ties at the
// same t go to the lowest (i, j) in lexicographic order.
struct Conflict {
  std::size_t t = 0;
  int robot_i = 0;
  int robot_j = 0;

  friend bool operator==(const Conflict& a, const Conflict& b) {
    return a.t == b.t && a.robot_i == b.robot_i && a.robot_j == b.robot_j;
  }
  friend bool operator!=(const Conflict& a, const Conflict& b) { return !(a == b); }
};

std::string ToString(const Conflict& c);

class ValidationBackend {
 public:
  virtual ~ValidationBackend() = default;
  ValidationBackend(const ValidationBackend&) = delete;
  ValidationBackend& operator=(const ValidationBackend&) = delete;

  // "vamrmp", "ss" or "fcl".
  virtual std::string name() const = 0;
  const Team& team() const { return *team_; }
  const std::shared_ptr<const Team>& shared_team() const { return team_; }

  // Alg. 1: true iff no robot collides with the environment or itself
  // (when options.check_environment) and no two robots collide, at any
  // timestep of the padded paths.
  absl::StatusOr<bool> MotionValidation(const PathSet& paths, const MvOptions& options = {},
                                        Effort* effort = nullptr);

  // Alg. 1 on the composite straight-line motion q_a -> q_b: composite
  // configurations (the robots' configurations concatenated in team order)
  // on path.h's grid. Each batch's states are generated as it is checked, so
  // a motion that fails in its first batch costs one batch. Answer and
  // effort are those of MotionValidation(DiscretiseCompositeMotion(q_a, q_b)),
  // bit for bit. kInvalidArgument on a wrong size or a non-finite value,
  // kOutOfRange on a value outside a joint's bounds, naming robot and joint.
  absl::StatusOr<bool> MotionValidation(absl::Span<const float> q_a, absl::Span<const float> q_b,
                                        const MvOptions& options = {}, Effort* effort = nullptr);

  // Alg. 2: the earliest robot-robot collision, or nullopt. No robot-obstacle
  // checks: the paths are assumed free of them.
  absl::StatusOr<std::optional<Conflict>> FindFirstConflict(const PathSet& paths,
                                                            Effort* effort = nullptr);

  // One robot at one configuration: free of the environment and itself.
  absl::StatusOr<bool> StateValid(int robot, absl::Span<const float> q);

  // One robot along its own path (rake over its timesteps): environment and
  // self only, as single-robot planners need.
  absl::StatusOr<bool> RobotMotionValid(int robot, const RobotPath& path, Effort* effort = nullptr);
  // The same along the straight motion q_a -> q_b of that robot alone
  // (MotionTimesteps(q_a, q_b) timesteps), states generated per batch as
  // above; errors as for the composite form.
  absl::StatusOr<bool> RobotMotionValid(int robot, absl::Span<const float> q_a,
                                        absl::Span<const float> q_b, Effort* effort = nullptr);

  // Prioritized MV: `robot` follows `segment`, whose state k is at timestep
  // t0 + k, against the paths of the higher-priority robots `others` (robot
  // ids, each with its path others_paths[k], from timestep 0, padded with
  // its last state), plus the environment and itself when check_environment.
  absl::StatusOr<bool> PrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                                              absl::Span<const int> others,
                                              absl::Span<const RobotPath* const> others_paths,
                                              bool check_environment = true,
                                              Effort* effort = nullptr);

  // A backend of the same kind and settings for another team, e.g. a
  // sub-team of this one's robots (ARC plans its local subproblems on
  // sub-teams). kInvalidArgument for no team; kUnimplemented for a backend
  // that cannot make one.
  absl::StatusOr<std::unique_ptr<ValidationBackend>> ForTeam(
      std::shared_ptr<const Team> team) const;

 protected:
  explicit ValidationBackend(std::shared_ptr<const Team> team);

  // The implementations; inputs already checked.
  virtual bool DoMotionValidation(const PathSet& paths, const MvOptions& options,
                                  Effort* effort) = 0;
  // q_a, q_b: composite configurations; timesteps = CompositeMotionTimesteps.
  virtual bool DoMotionValidationFromEndpoints(const float* q_a, const float* q_b, int timesteps,
                                               const MvOptions& options, Effort* effort) = 0;
  virtual std::optional<Conflict> DoFindFirstConflict(const PathSet& paths, Effort* effort) = 0;
  virtual bool DoRobotMotionValid(int robot, const RobotPath& path, Effort* effort) = 0;
  // q_a, q_b: the robot's configurations; timesteps = MotionTimesteps(q_a, q_b).
  virtual bool DoRobotMotionValidFromEndpoints(int robot, const float* q_a, const float* q_b,
                                               int timesteps, Effort* effort) = 0;
  virtual bool DoPrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                                        absl::Span<const int> others,
                                        absl::Span<const RobotPath* const> others_paths,
                                        bool check_environment, Effort* effort) = 0;
  // kUnimplemented by default.
  virtual absl::StatusOr<std::unique_ptr<ValidationBackend>> DoForTeam(
      std::shared_ptr<const Team> team) const;

 private:
  absl::Status CheckRobot(int robot) const;
  // Robot `robot`'s configuration q, the `which` ("start" or "goal") of a motion.
  absl::Status CheckEndpoint(int robot, absl::Span<const float> q, const char* which) const;

  std::shared_ptr<const Team> team_;
  // The team's joint bounds, concatenated: one tight loop checks a composite
  // endpoint (the detailed per-robot check only builds the error message).
  std::vector<float> composite_lower_, composite_upper_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_VALIDATION_BACKEND_H_
