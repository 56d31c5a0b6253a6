// Scenes for robots/ tests and benchmarks: the Panda Cage of DESIGN.md
// section 7 (the experiments package owns the real scenario builders).
//
//   const vamrmp::Environment cage_W = vamrmp::test_scenes::CageCylinders();
//   const vamrmp::Mount m = vamrmp::test_scenes::CageMount(0, /*ceiling=*/false);
#ifndef VAMRMP_ROBOTS_INTERNAL_TEST_SCENES_H_
#define VAMRMP_ROBOTS_INTERNAL_TEST_SCENES_H_

#include <cstdlib>

#include "geometry/environment.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"
#include "robots/mount.h"

namespace vamrmp {
namespace test_scenes {

inline constexpr float kCageHalf = 0.45f;
inline constexpr float kCageTop = 1.8f;

// 4 corner posts (radius 0.025, z 0..1.8) and 8 edge rails (radius 0.02) at
// z = 0.2 and z = 1.6, in the world frame.
inline Environment CageCylinders() {
  Environment env;
  const float h = kCageHalf;
  const float corners[4][2] = {{h, h}, {-h, h}, {-h, -h}, {h, -h}};
  bool ok = true;
  for (const auto& c : corners) {
    ok &= env.AddCylinder({{c[0], c[1], 0.0f}, {c[0], c[1], kCageTop}, 0.025f}).ok();
  }
  for (const float z : {0.2f, 1.6f}) {
    for (int i = 0; i < 4; ++i) {
      const auto& a = corners[i];
      const auto& b = corners[(i + 1) % 4];
      ok &= env.AddCylinder({{a[0], a[1], z}, {b[0], b[1], z}, 0.02f}).ok();
    }
  }
  if (!ok) std::abort();  // constant, valid shapes
  return env;
}

// Side 0..3 = +x, +y, -x, -y; base 0.6 m from the centre, facing it.
inline Mount CageMount(int side, bool ceiling) {
  const float yaw = kPi + side * (kPi / 2);
  const float dx[4] = {0.6f, 0.0f, -0.6f, 0.0f}, dy[4] = {0.0f, 0.6f, 0.0f, -0.6f};
  const Vector3 p{dx[side], dy[side], ceiling ? kCageTop : 0.0f};
  return ceiling ? Mount::Ceiling(p, yaw) : Mount::Floor(p, yaw);
}

}  // namespace test_scenes
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_TEST_SCENES_H_
