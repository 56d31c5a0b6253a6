// The timestep-by-timestep scan both baselines share ("ss" and "fcl"): every
// relation of timestep 0, then of timestep 1, ..., stopping at the first
// collision unless the options ask for an exhaustive scan. A baseline says
// only how to place a robot and how to test a relation.
//
//   class MyBaseline final : public SequentialScanBackend {
//     void SetState(std::size_t i, const float* q) override;   // lazily is fine
//     bool EnvironmentOrSelf(std::size_t i) override;
//     bool Pair(std::size_t i, std::size_t j) override;         // i < j
//   };
#ifndef VAMRMP_PRIMITIVES_BASELINES_SEQUENTIAL_SCAN_H_
#define VAMRMP_PRIMITIVES_BASELINES_SEQUENTIAL_SCAN_H_

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

class SequentialScanBackend : public ValidationBackend {
 protected:
  explicit SequentialScanBackend(std::shared_ptr<const Team> team);

  // Robot i is at configuration q (dimension of its model) for the checks
  // that follow, until the next SetState(i, ...). q stays valid until then.
  virtual void SetState(std::size_t i, const float* q) = 0;
  // Robot i, at its current state, against the environment or itself.
  virtual bool EnvironmentOrSelf(std::size_t i) = 0;
  // Robots i < j, at their current states, against each other.
  virtual bool Pair(std::size_t i, std::size_t j) = 0;

 private:
  bool DoMotionValidation(const PathSet& paths, const MvOptions& options,
                          Effort* effort) final;
  bool DoMotionValidationFromEndpoints(const float* q_a, const float* q_b, int timesteps,
                                       const MvOptions& options, Effort* effort) final;
  std::optional<Conflict> DoFindFirstConflict(const PathSet& paths, Effort* effort) final;
  bool DoRobotMotionValid(int robot, const RobotPath& path, Effort* effort) final;
  bool DoRobotMotionValidFromEndpoints(int robot, const float* q_a, const float* q_b,
                                       int timesteps, Effort* effort) final;
  bool DoPrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                                absl::Span<const int> others,
                                absl::Span<const RobotPath* const> others_paths,
                                bool check_environment, Effort* effort) final;

  // The scans, over any source of states: state_at(i, t) points at robot
  // i's configuration at timestep t, valid until the next call for robot i.
  template <class StateAt>
  bool Validate(std::size_t t_max, const StateAt& state_at, const MvOptions& options,
                Effort* effort);
  template <class StateAt>
  bool ValidateRobot(int robot, std::size_t t_max, const StateAt& state_at, Effort* effort);

  // Robot i's state along a straight motion, written into its slot of
  // `motion_states_` (the composite offset_[i]).
  const float* MotionState(std::size_t i, const float* q_a, const float* q_b, std::size_t t,
                           int timesteps);

  std::vector<std::size_t> offset_;
  std::vector<float> motion_states_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_SEQUENTIAL_SCAN_H_
