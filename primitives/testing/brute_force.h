// The obvious answer, for tests: every relation at every timestep, sphere
// pair by sphere pair, with no batching, culling or early exit beyond the
// first overlapping sphere pair of a relation.
//
//   const BruteForceResult r = BruteForce(team, paths);
//   EXPECT_EQ(mv->MotionValidation(paths).value(), r.valid_with_environment);
#ifndef VAMRMP_PRIMITIVES_TESTING_BRUTE_FORCE_H_
#define VAMRMP_PRIMITIVES_TESTING_BRUTE_FORCE_H_

#include <cstddef>
#include <optional>
#include <vector>

#include "primitives/path.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {
namespace testing_internal {

// Spheres of robot i at configuration q in its base frame and in the world.
struct RobotSpheres {
  std::vector<Sphere> base, world;
};
RobotSpheres SpheresAt(const Team& team, std::size_t i, const float* q);

// Robot i against the environment (in its base frame) or itself.
bool EnvironmentOrSelfCollides(const Team& team, std::size_t i, const RobotSpheres& s);
// Any sphere of a against any sphere of b (world frame).
bool RobotsCollide(const RobotSpheres& a, const RobotSpheres& b);

struct BruteForceResult {
  bool robots_free = true;       // no robot-robot collision at any timestep
  bool environment_free = true;  // no robot-obstacle or self collision
  std::optional<Conflict> first_conflict;
  bool valid(bool check_environment) const {
    return robots_free && (environment_free || !check_environment);
  }
};

BruteForceResult BruteForce(const Team& team, const PathSet& paths);

}  // namespace testing_internal
}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_TESTING_BRUTE_FORCE_H_
