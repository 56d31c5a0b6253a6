// Models for robots/ tests and benchmarks: every arm we ship (VAMP's
// 59-sphere Panda, our 50-sphere Panda, the UR5), a small test arm with
// every joint kind (robots/testdata/arm.urdf) and one with many groups
// (robots/testdata/many_spheres.urdf), plus the point robots.
//
//   for (const vamrmp::RobotModel& m : vamrmp::test_models::Arms()) { ... }
#ifndef VAMRMP_ROBOTS_INTERNAL_TEST_MODELS_H_
#define VAMRMP_ROBOTS_INTERNAL_TEST_MODELS_H_

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "robots/panda.h"
#include "robots/point_robots.h"
#include "robots/robot_loader.h"
#include "robots/robot_model.h"
#include "robots/ur5.h"

namespace vamrmp {
namespace test_models {

inline RobotModel OrDie(absl::StatusOr<RobotModel> m) {
  if (!m.ok()) {
    std::fprintf(stderr, "test model: %s\n", std::string(m.status().message()).c_str());
    std::abort();
  }
  return *std::move(m);
}

// Needs robots/testdata in the test's data (the test_models target has it).
inline RobotModel TestArm() {
  RobotFiles f;
  f.urdf = "robots/testdata/arm.urdf";
  f.srdf = "robots/testdata/arm.srdf";
  f.group = "arm";
  return OrDie(LoadRobotModel(f));
}

// A column and a boom of 35 spheres each, one group per sphere: 71 groups
// and 1225 self-collision group pairs, more than the collision kernels list
// at a time (robots/testdata/many_spheres.urdf).
inline RobotModel ManySpheresArm() {
  RobotFiles f;
  f.urdf = "robots/testdata/many_spheres.urdf";
  f.max_group_spheres = 1;
  return OrDie(LoadRobotModel(f));
}

// The default Panda with its links' spheres in groups of at most 2 and 6
// (RobotFiles::max_group_spheres): several groups per link, for the culling
// tests.
inline std::vector<RobotModel> Arms() {
  return {PandaModel(),
          OrDie(LoadPanda(PandaSpheres::kOwn50)),
          Ur5Model(),
          TestArm(),
          OrDie(LoadPanda(PandaSpheres::kVamp59, 2)),
          OrDie(LoadPanda(PandaSpheres::kVamp59, 6)),
          ManySpheresArm()};
}

inline std::vector<RobotModel> PointRobots() {
  return {OrDie(MobileSphereModel(0.25f)), OrDie(FlyingSphereModel(0.06f))};
}

}  // namespace test_models
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_TEST_MODELS_H_
