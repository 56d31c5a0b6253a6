// The Panda Cage scene (geometry/scene_layouts.h) in the types robots/
// tests and benchmarks use: its cylinders as an Environment and its bases
// as Mounts. No geometry of its own: the scene exists once.
//
//   const vamrmp::Environment cage_W = vamrmp::test_scenes::CageCylinders();
//   const vamrmp::Mount m = vamrmp::test_scenes::CageMount(0, /*ceiling=*/false);
#ifndef VAMRMP_ROBOTS_INTERNAL_TEST_SCENES_H_
#define VAMRMP_ROBOTS_INTERNAL_TEST_SCENES_H_

#include <cstdlib>

#include "absl/status/statusor.h"
#include "geometry/environment.h"
#include "geometry/scene_layouts.h"
#include "robots/mount.h"

namespace vamrmp {
namespace test_scenes {

// The cage's 4 posts and 8 rails, in the world frame.
inline Environment CageCylinders() { return CageObstacles(); }

// Side 0..3 = +x, +y, -x, -y; the base on the side's midline, facing the centre.
inline Mount CageMount(int side, bool ceiling) {
  absl::StatusOr<Mount> m = Mount::FromPose(CageSideMount(side, 0.0f, ceiling));
  if (!m.ok()) std::abort();  // the scene's bases are proper rotations
  return *m;
}

}  // namespace test_scenes
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_TEST_SCENES_H_
