#include "primitives/testing/brute_force.h"

#include "geometry/collision_scalar.h"
#include "geometry/environment.h"
#include "geometry/overlap.h"
#include "robots/scalar_kinematics.h"

namespace vamrmp {
namespace testing_internal {

RobotSpheres SpheresAt(const Team& team, std::size_t i, const float* q) {
  const RobotModel& m = team.model(i);
  const RobotLayout& L = m.layout();
  std::vector<Vector3> centres(m.num_spheres()), groups(m.num_groups());
  RobotSpheresScalar(m, q, centres.data(), groups.data());
  RobotSpheres s;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    s.base.push_back({centres[k], L.sphere_radius[k]});
    s.world.push_back({team.mount(i).ToWorld(centres[k]), L.sphere_radius[k]});
  }
  return s;
}

namespace {
// Every obstacle of the world (not Team's reachable ones), in robot i's base
// frame as the kernels see them (the same floats, so the same answers).
Environment WorldInBase(const Team& team, std::size_t i) {
  return team.world().InFrame(team.mount(i).X_WB().Inverse());
}

bool EnvironmentOrSelfCollides(const RobotLayout& L, const Environment& env_B,
                               const RobotSpheres& s) {
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
    for (uint32_t x = L.group_begin[a]; x < L.group_begin[a + 1]; ++x) {
      for (uint32_t y = L.group_begin[b]; y < L.group_begin[b + 1]; ++y) {
        if (SphereSphereOverlap(s.base[x], s.base[y])) return true;
      }
    }
  }
  const EnvironmentView env = env_B.view();
  for (const Sphere& sphere : s.base) {
    if (SphereOverlapsEnvironmentScalar(sphere, env)) return true;
  }
  return false;
}
}  // namespace

bool EnvironmentOrSelfCollides(const Team& team, std::size_t i, const RobotSpheres& s) {
  return EnvironmentOrSelfCollides(team.model(i).layout(), WorldInBase(team, i), s);
}

bool RobotsCollide(const RobotSpheres& a, const RobotSpheres& b) {
  for (const Sphere& x : a.world) {
    for (const Sphere& y : b.world) {
      if (SphereSphereOverlap(x, y)) return true;
    }
  }
  return false;
}

BruteForceResult BruteForce(const Team& team, const PathSet& paths) {
  BruteForceResult r;
  const std::size_t n = paths.size();
  std::vector<Environment> env_B;  // once per robot, not per timestep
  for (std::size_t i = 0; i < n; ++i) env_B.push_back(WorldInBase(team, i));
  for (std::size_t t = 0; t < MaxTimesteps(paths); ++t) {
    std::vector<RobotSpheres> s;
    for (std::size_t i = 0; i < n; ++i) s.push_back(SpheresAt(team, i, paths[i].StateAt(t)));
    for (std::size_t i = 0; i < n; ++i) {
      if (EnvironmentOrSelfCollides(team.model(i).layout(), env_B[i], s[i])) {
        r.environment_free = false;
      }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (!RobotsCollide(s[i], s[j])) continue;
        r.robots_free = false;
        if (!r.first_conflict) r.first_conflict = Conflict{t, int(i), int(j)};
      }
    }
  }
  return r;
}

}  // namespace testing_internal
}  // namespace vamrmp
