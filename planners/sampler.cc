#include "planners/sampler.h"

#include <utility>

namespace vamrmp {

ConfigurationSampler::ConfigurationSampler(std::vector<float> lower, std::vector<float> upper)
    : lower_(std::move(lower)), upper_(std::move(upper)) {}

ConfigurationSampler ConfigurationSampler::ForRobot(const RobotModel& model) {
  return ConfigurationSampler(model.description().lower, model.description().upper);
}

ConfigurationSampler ConfigurationSampler::ForRobots(const Team& team,
                                                     absl::Span<const int> robots) {
  std::vector<float> lower, upper;
  for (const int i : robots) {
    const RobotDescription& d = team.model(i).description();
    lower.insert(lower.end(), d.lower.begin(), d.lower.end());
    upper.insert(upper.end(), d.upper.begin(), d.upper.end());
  }
  return ConfigurationSampler(std::move(lower), std::move(upper));
}

ConfigurationSampler ConfigurationSampler::ForTeam(const Team& team) {
  std::vector<int> all(team.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return ForRobots(team, all);
}

bool ConfigurationSampler::Contains(const float* q) const {
  for (std::size_t j = 0; j < lower_.size(); ++j) {
    if (!(q[j] >= lower_[j] && q[j] <= upper_[j])) return false;
  }
  return true;
}

}  // namespace vamrmp
