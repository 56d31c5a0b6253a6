#include "geometry/scene_layouts.h"

#include <cstdlib>
#include <utility>

#include "absl/strings/str_format.h"

namespace vamrmp {
namespace {

// Evenly spaced values over [-half_span, half_span]; one value sits at 0.
std::vector<float> Linspace(float half_span, int n) {
  std::vector<float> v(n);
  for (int i = 0; i < n; ++i) v[i] = n == 1 ? 0.0f : -half_span + 2 * half_span * i / (n - 1);
  return v;
}

// A base at (x, y, z) looking along the horizontal direction of
// `quarter_turns` x 90 degrees; hanging (base z down) on the ceiling. The
// rotations' entries are exactly 0 and +-1 (Rotation3::QuarterTurnsZ), so
// the scenes' axis-aligned obstacles stay axis-aligned in every base frame.
Pose Mount(float x, float y, float z, int quarter_turns, bool ceiling) {
  const Rotation3 yaw = Rotation3::QuarterTurnsZ(quarter_turns);
  return Pose(ceiling ? yaw * Rotation3::HalfTurnX() : yaw, {x, y, z});
}

}  // namespace

Pose CageSideMount(int side, float along, bool ceiling) {
  side = ((side % 4) + 4) % 4;
  // The outward normal n, `side` quarter turns from +x (exact entries).
  const Rotation3 normal = Rotation3::QuarterTurnsZ(side);
  const float c = normal.r[0][0], s = normal.r[1][0];
  // Position: d * n + along * t, with t the side's tangent (n rotated +90).
  const float x = kCageMountDistance * c - along * s;
  const float y = kCageMountDistance * s + along * c;
  return Mount(x, y, ceiling ? kCageCeilingHeight : 0.0f, side + 2, ceiling);  // faces -n
}

AxisAlignedBox CageInterior() {
  return {{-kCageHalfWidth, -kCageHalfWidth, kCageBottom},
          {kCageHalfWidth, kCageHalfWidth, kCageTop}};
}

std::vector<Cylinder> CageCylinders() {
  std::vector<Cylinder> cylinders;
  const float c = kCageHalfWidth + kCagePostRadius;  // post axes just outside the interior
  const float corners[4][2] = {{c, c}, {-c, c}, {-c, -c}, {c, -c}};
  for (const auto& k : corners) {
    cylinders.push_back({{k[0], k[1], 0.0f}, {k[0], k[1], kCagePostHeight}, kCagePostRadius});
  }
  for (const float z : {kCageBottom, kCageTop}) {
    for (int i = 0; i < 4; ++i) {
      const auto& a = corners[i];
      const auto& b = corners[(i + 1) % 4];
      cylinders.push_back({{a[0], a[1], z}, {b[0], b[1], z}, kCageRailRadius});
    }
  }
  return cylinders;
}

Environment CageObstacles() {
  Environment env;
  for (const Cylinder& c : CageCylinders()) {
    if (!env.AddCylinder(c).ok()) std::abort();  // constants: cannot fail
  }
  return env;
}

absl::StatusOr<std::vector<Pose>> CageMounts(int num_robots) {
  std::vector<Pose> mounts;
  switch (num_robots) {
    case 4:
      mounts = {CageSideMount(0, 0, false), CageSideMount(2, 0, false), CageSideMount(1, 0, true),
                CageSideMount(3, 0, true)};
      break;
    case 8:
      for (const bool ceiling : {false, true}) {
        for (int side = 0; side < 4; ++side) mounts.push_back(CageSideMount(side, 0, ceiling));
      }
      break;
    case 16:
      for (const bool ceiling : {false, true}) {
        for (int side = 0; side < 4; ++side) {
          for (const float along : {-kCageSideOffset, kCageSideOffset}) {
            mounts.push_back(CageSideMount(side, along, ceiling));
          }
        }
      }
      break;
    default:
      return absl::InvalidArgumentError(
          absl::StrFormat("the cage scenario has 4, 8 or 16 Pandas, not %d", num_robots));
  }
  return mounts;
}

absl::StatusOr<std::vector<PlanarStartGoal>> CrossStartsAndGoals(int num_robots) {
  if (num_robots < 2 || num_robots > 32 || num_robots % 2 != 0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the cross scenario has an even number of robots from 2 to 32, not %d", num_robots));
  }
  const int per_row = num_robots / 2;
  constexpr float kDefaultHalfSpan = 3.0f;
  constexpr float kMinSpacing = 0.6f;  // > 2 * 0.25 m: neighbours start apart
  float half_span = kDefaultHalfSpan;
  if (per_row > 1 && 2 * half_span / (per_row - 1) < kMinSpacing) {
    half_span = kMinSpacing * (per_row - 1) / 2;
  }
  std::vector<PlanarStartGoal> robots;
  const std::vector<float> xs = Linspace(half_span, per_row);
  for (const float y : {-kCrossRowY, kCrossRowY}) {
    for (const float x : xs) robots.push_back({x, y, x, -y});
  }
  return robots;
}

AxisAlignedBox HeteroCorridor() { return {{-2.0f, -0.35f, 0.2f}, {2.0f, 0.35f, 1.0f}}; }
AxisAlignedBox HeteroSphereBounds() { return HeteroCorridor(); }

absl::StatusOr<std::vector<Pose>> HeteroPandaMounts(int num_pandas) {
  if (num_pandas < 2 || num_pandas % 2 != 0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the hetero scenario has an even number (>= 2) of Pandas, not %d", num_pandas));
  }
  std::vector<Pose> mounts;
  for (const float x : Linspace(kHeteroRowHalfSpan, num_pandas / 2)) {
    mounts.push_back(Mount(x, kHeteroRowY, 0.0f, -1, false));  // faces -y
  }
  for (const float x : Linspace(kHeteroRowHalfSpan, num_pandas / 2)) {
    mounts.push_back(Mount(x, -kHeteroRowY, 0.0f, 1, false));  // faces +y
  }
  return mounts;
}

absl::StatusOr<std::vector<SpatialStartGoal>> HeteroSphereStartsAndGoals(int num_spheres) {
  if (num_spheres < 4 || num_spheres % 4 != 0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the hetero scenario has a multiple of 4 flying spheres, not %d", num_spheres));
  }
  // Each group fills layers of a 2 x 2 grid in (y, z), 0.25 m apart in x,
  // starting 0.2 m inside the corridor's end.
  constexpr float kEndX = 1.8f, kLayerStep = 0.25f;
  const float grid[4][2] = {{-0.15f, 0.4f}, {0.15f, 0.4f}, {-0.15f, 0.8f}, {0.15f, 0.8f}};
  std::vector<SpatialStartGoal> spheres;
  for (const float side : {-1.0f, 1.0f}) {
    for (int k = 0; k < num_spheres / 2; ++k) {
      const float x = side * (kEndX - kLayerStep * (k / 4));
      const Vector3 start{x, grid[k % 4][0], grid[k % 4][1]};
      spheres.push_back({start, {-x, start.y, start.z}});
    }
  }
  return spheres;
}

}  // namespace vamrmp
