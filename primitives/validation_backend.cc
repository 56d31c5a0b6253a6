#include "primitives/validation_backend.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "primitives/composite_motion.h"

namespace vamrmp {

const char* MvOrderName(MvOrder order) {
  return order == MvOrder::kCombined ? "combined" : "hierarchical";
}

std::string ToString(const Conflict& c) {
  return absl::StrFormat("robots %d and %d at timestep %d", c.robot_i, c.robot_j, c.t);
}

ValidationBackend::ValidationBackend(std::shared_ptr<const Team> team) : team_(std::move(team)) {
  for (std::size_t i = 0; i < team_->size(); ++i) {
    const RobotDescription& d = team_->model(i).description();
    composite_lower_.insert(composite_lower_.end(), d.lower.begin(), d.lower.end());
    composite_upper_.insert(composite_upper_.end(), d.upper.begin(), d.upper.end());
  }
}

absl::Status ValidationBackend::CheckRobot(int robot) const {
  if (robot < 0 || static_cast<std::size_t>(robot) >= team_->size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "robot index %d is out of range for a team of %d robots", robot, team_->size()));
  }
  return absl::OkStatus();
}

absl::StatusOr<bool> ValidationBackend::MotionValidation(const PathSet& paths,
                                                         const MvOptions& options,
                                                         Effort* effort) {
  if (absl::Status s = ValidatePathSet(paths, team_->dimensions()); !s.ok()) return s;
  return DoMotionValidation(paths, options, effort);
}

absl::Status ValidationBackend::CheckEndpoint(int robot, absl::Span<const float> q,
                                              const char* which) const {
  const RobotModel& model = team_->model(robot);
  if (absl::Status s = model.CheckConfiguration(q); !s.ok()) {
    return absl::Status(s.code(), absl::StrFormat("motion %s, robot %d: %s", which, robot,
                                                  s.message()));
  }
  return absl::OkStatus();
}

absl::StatusOr<bool> ValidationBackend::MotionValidation(absl::Span<const float> q_a,
                                                         absl::Span<const float> q_b,
                                                         const MvOptions& options,
                                                         Effort* effort) {
  const std::size_t dim = static_cast<std::size_t>(team_->composite_dimension());
  if (q_a.size() != dim || q_b.size() != dim) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "composite motion has a start of %d values and a goal of %d, the team's composite "
        "configuration has %d",
        q_a.size(), q_b.size(), dim));
  }
  // Bounds may be infinite, so finiteness is checked on its own.
  bool inside = true;
  for (std::size_t k = 0; k < dim; ++k) {
    inside &= std::isfinite(q_a[k]) && std::isfinite(q_b[k]) && q_a[k] >= composite_lower_[k] &&
              q_a[k] <= composite_upper_[k] && q_b[k] >= composite_lower_[k] &&
              q_b[k] <= composite_upper_[k];
  }
  if (!inside) {
    std::size_t offset = 0;
    for (std::size_t i = 0; i < team_->size(); ++i) {
      const std::size_t d = static_cast<std::size_t>(team_->dimensions()[i]);
      const int robot = static_cast<int>(i);
      if (absl::Status s = CheckEndpoint(robot, q_a.subspan(offset, d), "start"); !s.ok()) return s;
      if (absl::Status s = CheckEndpoint(robot, q_b.subspan(offset, d), "goal"); !s.ok()) return s;
      offset += d;
    }
  }
  const int timesteps = CompositeMotionTimesteps(team_->dimensions(), q_a.data(), q_b.data());
  return DoMotionValidationFromEndpoints(q_a.data(), q_b.data(), timesteps, options, effort);
}

absl::StatusOr<std::optional<Conflict>> ValidationBackend::FindFirstConflict(const PathSet& paths,
                                                                             Effort* effort) {
  if (absl::Status s = ValidatePathSet(paths, team_->dimensions()); !s.ok()) return s;
  return DoFindFirstConflict(paths, effort);
}

absl::StatusOr<bool> ValidationBackend::StateValid(int robot, absl::Span<const float> q) {
  if (absl::Status s = CheckRobot(robot); !s.ok()) return s;
  const RobotModel& model = team_->model(robot);
  if (absl::Status s = model.CheckConfiguration(q); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrFormat("robot %d: %s", robot, s.message()));
  }
  RobotPath path(static_cast<int>(model.dof()));
  path.Append(q.data());
  return DoRobotMotionValid(robot, path, nullptr);
}

absl::StatusOr<bool> ValidationBackend::RobotMotionValid(int robot, const RobotPath& path,
                                                         Effort* effort) {
  if (absl::Status s = CheckRobot(robot); !s.ok()) return s;
  if (path.empty()) {
    return absl::InvalidArgumentError(absl::StrFormat("path of robot %d is empty", robot));
  }
  if (path.dimension() != team_->dimensions()[robot]) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "path of robot %d has dimension %d, the robot has %d", robot, path.dimension(),
        team_->dimensions()[robot]));
  }
  return DoRobotMotionValid(robot, path, effort);
}

absl::StatusOr<bool> ValidationBackend::RobotMotionValid(int robot, absl::Span<const float> q_a,
                                                         absl::Span<const float> q_b,
                                                         Effort* effort) {
  if (absl::Status s = CheckRobot(robot); !s.ok()) return s;
  if (absl::Status s = CheckEndpoint(robot, q_a, "start"); !s.ok()) return s;
  if (absl::Status s = CheckEndpoint(robot, q_b, "goal"); !s.ok()) return s;
  return DoRobotMotionValidFromEndpoints(robot, q_a.data(), q_b.data(), MotionTimesteps(q_a, q_b),
                                         effort);
}

absl::StatusOr<bool> ValidationBackend::PrioritizedMotionValid(
    int robot, const RobotPath& segment, std::size_t t0, absl::Span<const int> others,
    absl::Span<const RobotPath* const> others_paths, bool check_environment, Effort* effort) {
  if (absl::Status s = CheckRobot(robot); !s.ok()) return s;
  if (segment.empty() || segment.dimension() != team_->dimensions()[robot]) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "segment of robot %d is empty or has dimension %d (the robot has %d)", robot,
        segment.dimension(), team_->dimensions()[robot]));
  }
  if (others.size() != others_paths.size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%d higher-priority robots but %d paths", others.size(), others_paths.size()));
  }
  for (std::size_t k = 0; k < others.size(); ++k) {
    if (absl::Status s = CheckRobot(others[k]); !s.ok()) return s;
    if (others[k] == robot) {
      return absl::InvalidArgumentError(
          absl::StrFormat("robot %d is listed among its own higher-priority robots", robot));
    }
    const RobotPath* p = others_paths[k];
    if (p == nullptr || p->empty() || p->dimension() != team_->dimensions()[others[k]]) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "path of higher-priority robot %d is missing, empty or of the wrong dimension",
          others[k]));
    }
  }
  return DoPrioritizedMotionValid(robot, segment, t0, others, others_paths, check_environment,
                                  effort);
}

absl::StatusOr<std::unique_ptr<ValidationBackend>> ValidationBackend::ForTeam(
    std::shared_ptr<const Team> team) const {
  if (team == nullptr) return absl::InvalidArgumentError("no team given");
  return DoForTeam(std::move(team));
}

absl::StatusOr<std::unique_ptr<ValidationBackend>> ValidationBackend::DoForTeam(
    std::shared_ptr<const Team> /*team*/) const {
  return absl::UnimplementedError(
      absl::StrFormat("the '%s' backend cannot make a backend for another team", name()));
}

}  // namespace vamrmp
