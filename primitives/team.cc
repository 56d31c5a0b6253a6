#include "primitives/team.h"

#include <utility>

#include "absl/strings/str_format.h"

namespace vamrmp {

absl::StatusOr<std::shared_ptr<const Team>> Team::Create(std::vector<TeamMember> robots,
                                                         Environment world) {
  if (robots.empty()) return absl::InvalidArgumentError("a team needs at least one robot");
  return std::shared_ptr<const Team>(new Team(std::move(robots), std::move(world)));
}

Team::Team(std::vector<TeamMember> robots, Environment world)
    : robots_(std::move(robots)), world_(std::move(world)) {
  in_base_.reserve(robots_.size());
  for (const TeamMember& r : robots_) {
    // Mounts are rigid by construction (robots/mount.h), so InFrame cannot
    // fail. Obstacles out of the robot's reach can never touch it: dropped,
    // so the checks do not visit them (the answers stay the same).
    in_base_.push_back(world_.InFrame(r.mount.X_WB().Inverse()).Near(r.model.reach()));
    dimensions_.push_back(static_cast<int>(r.model.dof()));
    composite_dimension_ += dimensions_.back();
  }
}

absl::Status Team::CheckComposite(absl::Span<const std::vector<float>> q) const {
  if (q.size() != size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "composite configuration has %d robot configurations, the team has %d robots", q.size(),
        size()));
  }
  for (std::size_t i = 0; i < size(); ++i) {
    if (absl::Status s = model(i).CheckConfiguration(q[i]); !s.ok()) {
      return absl::InvalidArgumentError(
          absl::StrFormat("robot %d (%s): %s", i, model(i).name(), s.message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace vamrmp
