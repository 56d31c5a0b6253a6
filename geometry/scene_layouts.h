// The one description of where the robots and obstacles of the paper's
// three scenes are (Panda Cage, Mobile Cross, Heterogeneous; see
// docs/architecture.md): geometry only, no robot models, so tests and
// benchmarks at every layer use these same scenes. experiments/scenarios.h
// builds full problems (models, bounds, start/goal samplers) on top.
//
//   const Environment cage = CageObstacles();
//   const std::vector<Pose> mounts = *CageMounts(8);  // floor and ceiling, facing the centre
//   const Pose X_WB = CageSideMount(0, 0.0f, /*ceiling=*/false);  // the +x floor base
#ifndef VAMRMP_GEOMETRY_SCENE_LAYOUTS_H_
#define VAMRMP_GEOMETRY_SCENE_LAYOUTS_H_

#include <vector>

#include "absl/status/statusor.h"
#include "geometry/environment.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace vamrmp {

// An axis-aligned box region, e.g. where an end effector must be.
struct AxisAlignedBox {
  Vector3 lower, upper;
  bool Contains(const Vector3& p) const {
    return p.x >= lower.x && p.x <= upper.x && p.y >= lower.y && p.y <= upper.y && p.z >= lower.z &&
           p.z <= upper.z;
  }
};

// ---- Panda Cage --------------------------------------------------------------

inline constexpr float kCageHalfWidth = 0.45f;  // interior |x|, |y| <= 0.45 m
inline constexpr float kCageBottom = 0.2f;      // interior 0.2 <= z <= 1.6 m
inline constexpr float kCageTop = 1.6f;
inline constexpr float kCagePostRadius = 0.025f;
inline constexpr float kCagePostHeight = 1.8f;
inline constexpr float kCageRailRadius = 0.02f;
inline constexpr float kCageMountDistance = 0.6f;  // bases 0.6 m from the centre
inline constexpr float kCageCeilingHeight = 1.8f;
inline constexpr float kCageSideOffset = 0.25f;  // 16 robots: two per side, +-0.25 m

// The cage interior, where end effectors are sampled.
AxisAlignedBox CageInterior();

// 4 vertical corner posts and 8 horizontal rails (the square's edges at
// z = 0.2 and z = 1.6), as cylinders in the world frame: the 4 posts first,
// then the rails. The posts stand just outside the interior (axes at
// +-(0.45 + 0.025)), so the interior itself is free; the rails join the post
// axes.
std::vector<Cylinder> CageCylinders();
// The same cylinders as an Environment.
Environment CageObstacles();

// The base on side `side` (0 = +x, 1 = +y, 2 = -x, 3 = -y) of the cage,
// kCageMountDistance from the centre and `along` metres along the side,
// facing the centre; on the floor (z = 0) or hanging from the ceiling
// (z = 1.8, base z down). `side` outside 0..3 is taken modulo 4.
Pose CageSideMount(int side, float along, bool ceiling);

// Bases of a team of 4, 8 or 16 Pandas (any other size: kInvalidArgument).
// Floor mounts at z = 0, ceiling mounts at z = 1.8 hanging (base z down).
// Each base is 0.6 m from the centre along a side's inward normal and faces
// along it (yaw towards the centre line). 4: floor +x, -x and ceiling +y,
// -y. 8: floor and ceiling on every side. 16: as 8, two per side and level
// at +-0.25 m along the side.
absl::StatusOr<std::vector<Pose>> CageMounts(int num_robots);

// ---- Mobile Cross ------------------------------------------------------------

inline constexpr float kCrossRobotRadius = 0.25f;
inline constexpr float kCrossBound = 5.0f;  // C-space [-5, 5]^2
inline constexpr float kCrossRowY = 3.0f;

struct PlanarStartGoal {
  float start_x, start_y, goal_x, goal_y;
};

// Two rows of n/2 robots at y = -3 and y = +3, evenly spaced in x; robot i of
// each row goes to the place of robot i of the other row (n/2 head-on
// conflicts). The rows span x in [-3, 3] unless that leaves less
// than 0.6 m between centres (at 16 per row they would be 0.4 m apart and
// the discs of radius 0.25 would overlap); then they widen to 0.6 m spacing,
// which fits 16 per row inside the [-5, 5] bound. n must be even, 2..32.
absl::StatusOr<std::vector<PlanarStartGoal>> CrossStartsAndGoals(int num_robots);

// ---- Heterogeneous -----------------------------------------------------------

inline constexpr float kHeteroRowY = 0.7f;         // Panda rows at y = +-0.7
inline constexpr float kHeteroRowHalfSpan = 0.9f;  // evenly over x in [-0.9, 0.9]
inline constexpr float kHeteroSphereRadius = 0.06f;

// The corridor between the rows: |y| <= 0.35, 0.2 <= z <= 1.0, x within the
// flying spheres' bounds.
AxisAlignedBox HeteroCorridor();
// The flying spheres' C-space: x in [-2, 2], y in [-0.35, 0.35], z in [0.2, 1.0].
AxisAlignedBox HeteroSphereBounds();

// Floor mounts of `num_pandas` (even, >= 2) Pandas in two facing rows.
absl::StatusOr<std::vector<Pose>> HeteroPandaMounts(int num_pandas);

struct SpatialStartGoal {
  Vector3 start, goal;
};

// `num_spheres` (a multiple of 4, >= 4) flying spheres in two equal groups
// at the corridor ends (x near -2 and +2) on a grid in (y, z), each going to
// the mirror place at the other end.
absl::StatusOr<std::vector<SpatialStartGoal>> HeteroSphereStartsAndGoals(int num_spheres);

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_SCENE_LAYOUTS_H_
