#include "primitives/baselines/sphere_hull_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "primitives/baselines/convex_hull.h"

namespace vamrmp {
namespace {

Point3d Normalized(const Point3d& p) {
  const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
  return {p.x / len, p.y / len, p.z / len};
}

// The unit geodesic sphere: vertices on the unit sphere, triangles covering
// it (outward). Only the vertices become samples; the triangles give
// cos(theta_max).
TriangleMesh GeodesicSphere(int resolution) {
  constexpr double kPhi = 1.61803398874989484820;  // the golden ratio
  TriangleMesh mesh;
  for (const auto& [x, y, z] : std::vector<std::array<double, 3>>{{-1, kPhi, 0},
                                                                  {1, kPhi, 0},
                                                                  {-1, -kPhi, 0},
                                                                  {1, -kPhi, 0},
                                                                  {0, -1, kPhi},
                                                                  {0, 1, kPhi},
                                                                  {0, -1, -kPhi},
                                                                  {0, 1, -kPhi},
                                                                  {kPhi, 0, -1},
                                                                  {kPhi, 0, 1},
                                                                  {-kPhi, 0, -1},
                                                                  {-kPhi, 0, 1}}) {
    mesh.vertices.push_back(Normalized({x, y, z}));
  }
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < resolution; ++level) {
    std::map<std::pair<int, int>, int> midpoint;  // ordered map: deterministic
    const auto mid = [&](int a, int b) {
      const std::pair<int, int> key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const Point3d& p = mesh.vertices[a];
      const Point3d& q = mesh.vertices[b];
      mesh.vertices.push_back(Normalized({p.x + q.x, p.y + q.y, p.z + q.z}));
      const int index = static_cast<int>(mesh.vertices.size()) - 1;
      midpoint.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(4 * mesh.triangles.size());
    for (const auto& [a, b, c] : mesh.triangles) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  return mesh;
}

// Smallest origin-to-plane distance over the triangles. Every ray from the
// origin crosses some triangle, at a distance >= that triangle's plane
// distance, and the triangle lies in the hull of the vertices: so the hull
// contains the ball of this radius.
double MinPlaneDistance(const TriangleMesh& mesh) {
  double min_distance = 1;
  for (const auto& [a, b, c] : mesh.triangles) {
    const Point3d& p = mesh.vertices[a];
    const Point3d& q = mesh.vertices[b];
    const Point3d& s = mesh.vertices[c];
    const Point3d u = {q.x - p.x, q.y - p.y, q.z - p.z};
    const Point3d v = {s.x - p.x, s.y - p.y, s.z - p.z};
    const Point3d n =
        Normalized({u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x});
    min_distance = std::min(min_distance, std::abs(n.x * p.x + n.y * p.y + n.z * p.z));
  }
  return min_distance;
}

bool ValidResolution(int resolution) {
  return resolution >= 0 && resolution <= kMaxSphereHullResolution;
}

}  // namespace

int SphereHullSamplesPerSphere(int resolution) {
  if (!ValidResolution(resolution)) std::abort();  // precondition, documented
  return 10 * (1 << (2 * resolution)) + 2;
}

double SphereHullCosThetaMax(int resolution) {
  if (!ValidResolution(resolution)) std::abort();  // precondition, documented
  // Shaved by a relative 1e-12 so the double rounding of the triangle
  // planes above cannot make the ball we rely on a hair too big.
  return MinPlaneDistance(GeodesicSphere(resolution)) * (1 - 1e-12);
}

absl::StatusOr<TriangleMesh> SphereHullMesh(absl::Span<const Sphere> spheres, int resolution) {
  if (spheres.empty()) {
    return absl::InvalidArgumentError("SphereHullMesh: no spheres (a hull needs at least one)");
  }
  if (!ValidResolution(resolution)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "SphereHullMesh: resolution %d is outside [0, %d]", resolution, kMaxSphereHullResolution));
  }
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    if (absl::Status s = Validate(spheres[i]); !s.ok()) {
      return absl::InvalidArgumentError(
          absl::StrFormat("SphereHullMesh: sphere %d: %s", i, s.message()));
    }
    if (!(spheres[i].radius > 0)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "SphereHullMesh: sphere %d has radius %g; it must be positive", i, spheres[i].radius));
    }
  }

  const TriangleMesh unit = GeodesicSphere(resolution);
  const double inflation = 1 / SphereHullCosThetaMax(resolution);

  // ConvexHull rounds the samples to a grid; the margin outgrows that
  // rounding. With S bounding |coordinate| + 2 * inflation * r, the samples
  // stay below S + inflation * margin < 2 S, so the hull's pitch is at most
  // twice ConvexHullGridPitch(S) and a sample moves by at most
  // sqrt(3)/2 * 2 * pitch(S) = 1.73 pitch(S) < margin: each rounded polytope
  // still holds the ball of radius r + 2 pitch(S) around its centre.
  double scale = 0;
  for (const Sphere& s : spheres) {
    const double reach = 2 * inflation * s.radius;
    scale = std::max({scale, std::abs(s.center.x) + reach, std::abs(s.center.y) + reach,
                      std::abs(s.center.z) + reach});
  }
  const double margin = 4 * ConvexHullGridPitch(scale);

  std::vector<Point3d> samples;
  samples.reserve(spheres.size() * unit.vertices.size());
  for (const Sphere& s : spheres) {
    const double radius = (s.radius + margin) * inflation;
    for (const Point3d& u : unit.vertices) {
      samples.push_back(
          {s.center.x + radius * u.x, s.center.y + radius * u.y, s.center.z + radius * u.z});
    }
  }
  absl::StatusOr<TriangleMesh> hull = ConvexHull(samples);
  if (!hull.ok()) {
    // Every sphere has positive radius, so the samples always span a volume.
    return absl::InternalError(absl::StrFormat("SphereHullMesh: %s", hull.status().message()));
  }

  // Postcondition, cheap next to the hull: every sphere strictly below every
  // face plane (in double: its rounding, ~1e-16 of the coordinates, is far
  // below the 2 pitch ~ 1e-9 of slack).
  for (const auto& [a, b, c] : hull->triangles) {
    const Point3d& p = hull->vertices[a];
    const Point3d& q = hull->vertices[b];
    const Point3d& t = hull->vertices[c];
    const Point3d u = {q.x - p.x, q.y - p.y, q.z - p.z};
    const Point3d v = {t.x - p.x, t.y - p.y, t.z - p.z};
    const Point3d n =
        Normalized({u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x});
    const double d = n.x * p.x + n.y * p.y + n.z * p.z;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const Sphere& s = spheres[i];
      const double excess = n.x * s.center.x + n.y * s.center.y + n.z * s.center.z +
                            static_cast<double>(s.radius) - d;
      if (!(excess <= 0)) {
        return absl::InternalError(absl::StrFormat(
            "SphereHullMesh: sphere %d pokes %g out of a hull face (a bug)", i, excess));
      }
    }
  }
  return hull;
}

}  // namespace vamrmp
