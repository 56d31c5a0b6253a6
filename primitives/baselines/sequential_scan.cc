#include "primitives/baselines/sequential_scan.h"

namespace vamrmp {

bool SequentialScanBackend::DoMotionValidation(const PathSet& paths, const MvOptions& o,
                                               Effort* effort) {
  const std::size_t n = paths.size(), t_max = MaxTimesteps(paths);
  uint64_t executed = 0;
  bool valid = true;
  for (std::size_t t = 0; t < t_max && (valid || !o.early_termination); ++t) {
    for (std::size_t i = 0; i < n; ++i) SetState(i, paths[i].StateAt(t));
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

bool SequentialScanBackend::DoRobotMotionValid(int robot, const RobotPath& path, Effort* effort) {
  uint64_t executed = 0;
  bool valid = true;
  for (std::size_t t = 0; t < path.size() && valid; ++t) {
    SetState(robot, path.StateAt(t));
    ++executed;
    valid = !EnvironmentOrSelf(robot);
  }
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += path.size();
  }
  return valid;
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
