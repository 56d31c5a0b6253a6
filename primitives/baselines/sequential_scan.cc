#include "primitives/baselines/sequential_scan.h"

#include "primitives/composite_motion.h"

namespace vamrmp {

SequentialScanBackend::SequentialScanBackend(std::shared_ptr<const Team> team)
    : ValidationBackend(std::move(team)) {
  std::size_t offset = 0;
  for (const int d : this->team().dimensions()) {
    offset_.push_back(offset);
    offset += static_cast<std::size_t>(d);
  }
  motion_states_.resize(offset);
}

const float* SequentialScanBackend::MotionState(std::size_t i, const float* a, const float* b,
                                                std::size_t t, int timesteps) {
  float* q = motion_states_.data() + offset_[i];
  MotionStateAt(a, b, team().dimensions()[i], t, timesteps, q);
  return q;
}

template <class StateAt>
bool SequentialScanBackend::Validate(std::size_t t_max, const StateAt& state_at,
                                     const MvOptions& o, Effort* effort) {
  const std::size_t n = team().size();
  uint64_t executed = 0;
  bool valid = true;
  for (std::size_t t = 0; t < t_max && (valid || !o.early_termination); ++t) {
    for (std::size_t i = 0; i < n; ++i) SetState(i, state_at(i, t));
    if (o.check_environment) {
      for (std::size_t i = 0; i < n && (valid || !o.early_termination); ++i) {
        ++executed;
        if (EnvironmentOrSelf(i)) valid = false;
      }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n && (valid || !o.early_termination); ++j) {
        ++executed;
        if (Pair(i, j)) valid = false;
      }
    }
  }
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += t_max * ((o.check_environment ? n : 0) + n * (n - 1) / 2);
  }
  return valid;
}

bool SequentialScanBackend::DoMotionValidation(const PathSet& paths, const MvOptions& o,
                                               Effort* effort) {
  return Validate(
      MaxTimesteps(paths), [&](std::size_t i, std::size_t t) { return paths[i].StateAt(t); }, o,
      effort);
}

bool SequentialScanBackend::DoMotionValidationFromEndpoints(const float* q_a, const float* q_b,
                                                            int timesteps, const MvOptions& o,
                                                            Effort* effort) {
  return Validate(
      static_cast<std::size_t>(timesteps) + 1,
      [&](std::size_t i, std::size_t t) {
        return MotionState(i, q_a + offset_[i], q_b + offset_[i], t, timesteps);
      },
      o, effort);
}

std::optional<Conflict> SequentialScanBackend::DoFindFirstConflict(const PathSet& paths,
                                                                   Effort* effort) {
  const std::size_t n = paths.size(), t_max = MaxTimesteps(paths);
  uint64_t executed = 0;
  std::optional<Conflict> found;
  for (std::size_t t = 0; t < t_max && !found; ++t) {
    for (std::size_t i = 0; i < n; ++i) SetState(i, paths[i].StateAt(t));
    for (std::size_t i = 0; i + 1 < n && !found; ++i) {
      for (std::size_t j = i + 1; j < n && !found; ++j) {
        ++executed;
        if (Pair(i, j)) found = Conflict{t, static_cast<int>(i), static_cast<int>(j)};
      }
    }
  }
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += t_max * (n * (n - 1) / 2);
  }
  return found;
}

template <class StateAt>
bool SequentialScanBackend::ValidateRobot(int robot, std::size_t t_max, const StateAt& state_at,
                                          Effort* effort) {
  uint64_t executed = 0;
  bool valid = true;
  for (std::size_t t = 0; t < t_max && valid; ++t) {
    SetState(robot, state_at(t));
    ++executed;
    valid = !EnvironmentOrSelf(robot);
  }
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += t_max;
  }
  return valid;
}

bool SequentialScanBackend::DoRobotMotionValid(int robot, const RobotPath& path, Effort* effort) {
  return ValidateRobot(
      robot, path.size(), [&](std::size_t t) { return path.StateAt(t); }, effort);
}

bool SequentialScanBackend::DoRobotMotionValidFromEndpoints(int robot, const float* q_a,
                                                            const float* q_b, int timesteps,
                                                            Effort* effort) {
  return ValidateRobot(
      robot, static_cast<std::size_t>(timesteps) + 1,
      [&](std::size_t t) { return MotionState(robot, q_a, q_b, t, timesteps); }, effort);
}

bool SequentialScanBackend::DoPrioritizedMotionValid(
    int robot, const RobotPath& segment, std::size_t t0, absl::Span<const int> others,
    absl::Span<const RobotPath* const> others_paths, bool check_environment, Effort* effort) {
  uint64_t executed = 0;
  bool valid = true;
  for (std::size_t t = 0; t < segment.size() && valid; ++t) {
    SetState(robot, segment.StateAt(t));
    if (check_environment) {
      ++executed;
      if (EnvironmentOrSelf(robot)) {
        valid = false;
        break;
      }
    }
    for (std::size_t k = 0; k < others.size() && valid; ++k) {
      const int j = others[k];
      SetState(j, others_paths[k]->StateAt(t0 + t));
      ++executed;
      valid = !(robot < j ? Pair(robot, j) : Pair(j, robot));
    }
  }
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += segment.size() * ((check_environment ? 1 : 0) + others.size());
  }
  return valid;
}

}  // namespace vamrmp
