// The box-bounded configuration space of one robot, or of several robots
// concatenated (a composite C-space), and its uniform sampler: the one way
// planners draw random configurations.
//
//   const ConfigurationSampler space = ConfigurationSampler::ForRobots(team, {0, 2});
//   std::vector<float> q(space.dimension());
//   space.Sample(ctx.rng(), q.data());   // robot 0's joints, then robot 2's
//
// Draws are Rng::Uniform per coordinate in order, so a seed gives the same
// configurations on every machine.
#ifndef VAMRMP_PLANNERS_SAMPLER_H_
#define VAMRMP_PLANNERS_SAMPLER_H_

#include <vector>

#include "absl/types/span.h"
#include "planners/random.h"
#include "primitives/team.h"
#include "robots/robot_model.h"

namespace vamrmp {

class ConfigurationSampler {
 public:
  // Requires lower.size() == upper.size() and lower[j] <= upper[j] (joint
  // bounds of RobotModels are checked when the model is made).
  ConfigurationSampler(std::vector<float> lower, std::vector<float> upper);
  // One robot's joint bounds.
  static ConfigurationSampler ForRobot(const RobotModel& model);
  // The robots' bounds concatenated in the given order (composite C-space of
  // a subset of the team); robots must be valid indices.
  static ConfigurationSampler ForRobots(const Team& team, absl::Span<const int> robots);
  // The whole team in team order.
  static ConfigurationSampler ForTeam(const Team& team);

  int dimension() const { return static_cast<int>(lower_.size()); }
  const std::vector<float>& lower() const { return lower_; }
  const std::vector<float>& upper() const { return upper_; }

  // q[j] = rng.Uniform(lower[j], upper[j]), j = 0, 1, ... (dimension() floats).
  void Sample(Rng& rng, float* q) const {
    for (std::size_t j = 0; j < lower_.size(); ++j) q[j] = rng.Uniform(lower_[j], upper_[j]);
  }
  // Every coordinate within its bounds.
  bool Contains(const float* q) const;

 private:
  std::vector<float> lower_, upper_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_SAMPLER_H_
