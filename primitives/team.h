// A team of robots sharing a workspace: models, mounts and the static
// environment, with the environment pre-expressed in every robot's base frame
// (computed once here, as Alg. 1 of the paper assumes), without the
// obstacles the robot cannot reach.
//
//   absl::StatusOr<std::shared_ptr<const Team>> team = Team::Create(
//       {{PandaModel(), Mount::Floor({0.6f, 0, 0}, kPi)}, {PandaModel(), Mount::Floor({-0.6f, 0, 0})}},
//       CageObstacles());
//   const Environment& env_B = (*team)->environment_in_base(1);
#ifndef VAMRMP_PRIMITIVES_TEAM_H_
#define VAMRMP_PRIMITIVES_TEAM_H_

#include <cstddef>
#include <memory>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/environment.h"
#include "robots/mount.h"
#include "robots/robot_model.h"

namespace vamrmp {

struct TeamMember {
  RobotModel model;
  Mount mount;
};

class Team {
 public:
  // Fails on an empty team. Shared because backends, planners and
  // experiments keep it alive together and never change it.
  static absl::StatusOr<std::shared_ptr<const Team>> Create(std::vector<TeamMember> robots,
                                                            Environment world);

  std::size_t size() const { return robots_.size(); }
  const RobotModel& model(std::size_t i) const { return robots_[i].model; }
  const Mount& mount(std::size_t i) const { return robots_[i].mount; }
  const Environment& world() const { return world_; }
  // The obstacles robot i can reach (Environment::Near of its
  // RobotModel::reach()), in its base frame; world() has them all.
  const Environment& environment_in_base(std::size_t i) const { return in_base_[i]; }
  // Degrees of freedom of every robot, in team order.
  const std::vector<int>& dimensions() const { return dimensions_; }
  // Total degrees of freedom of the composite configuration.
  int composite_dimension() const { return composite_dimension_; }

  // OK iff q holds one configuration per robot, each valid for its model
  // (dimension, finite, within the joint bounds); the error names the robot.
  absl::Status CheckComposite(absl::Span<const std::vector<float>> q) const;

 private:
  Team(std::vector<TeamMember> robots, Environment world);

  std::vector<TeamMember> robots_;
  Environment world_;
  std::vector<Environment> in_base_;
  std::vector<int> dimensions_;
  int composite_dimension_ = 0;
};

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_TEAM_H_
