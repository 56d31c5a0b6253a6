#include "primitives/validation_backend.h"

#include "absl/strings/str_format.h"

namespace vamrmp {

const char* MvOrderName(MvOrder order) {
  return order == MvOrder::kCombined ? "combined" : "hierarchical";
}

std::string ToString(const Conflict& c) {
  return absl::StrFormat("robots %d and %d at timestep %d", c.robot_i, c.robot_j, c.t);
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
  std::unique_ptr<ValidationBackend> made = DoForTeam(std::move(team));
  if (made == nullptr) {
    return absl::UnimplementedError(
        absl::StrFormat("the '%s' backend cannot make a backend for another team", name()));
  }
  return made;
}

std::unique_ptr<ValidationBackend> ValidationBackend::DoForTeam(
    std::shared_ptr<const Team> /*team*/) const {
  return nullptr;
}

}  // namespace vamrmp
