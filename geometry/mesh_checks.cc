#include "geometry/mesh_checks.h"

#include <cmath>
#include <map>
#include <utility>

#include "absl/strings/str_format.h"

namespace vamrmp {

std::vector<FacePlane> FacePlanes(const TriangleMesh& mesh) {
  std::vector<FacePlane> planes;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Point3d n = TriangleNormal(mesh, t);
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    FacePlane plane{{n.x / len, n.y / len, n.z / len}, 0};
    const Point3d& p = mesh.vertices[mesh.triangles[t][0]];
    plane.d = plane.n.x * p.x + plane.n.y * p.y + plane.n.z * p.z;
    planes.push_back(plane);
  }
  return planes;
}

double SignedDistance(const FacePlane& plane, const Point3d& p) {
  return plane.n.x * p.x + plane.n.y * p.y + plane.n.z * p.z - plane.d;
}

absl::Status CheckClosedOriented(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<bool> used(n, false);
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& v = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (v[k] < 0 || v[k] >= n)
        return absl::InternalError(absl::StrFormat("triangle %d: bad index", t));
      used[v[k]] = true;
    }
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) {
      return absl::InternalError(absl::StrFormat("triangle %d repeats a vertex", t));
    }
    for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
  }
  for (int i = 0; i < n; ++i) {
    if (!used[i]) return absl::InternalError(absl::StrFormat("vertex %d unused", i));
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) {
      return absl::InternalError(
          absl::StrFormat("directed edge %d->%d occurs %d times", edge.first, edge.second, count));
    }
    const auto it = directed.find({edge.second, edge.first});
    if (it == directed.end()) {
      return absl::InternalError(absl::StrFormat(
          "edge %d->%d has no opposite (open or misoriented)", edge.first, edge.second));
    }
  }
  const long long v = n, e = static_cast<long long>(directed.size()) / 2,
                  f = static_cast<long long>(mesh.triangles.size());
  if (v - e + f != 2) {
    return absl::InternalError(absl::StrFormat("V - E + F = %d - %d + %d != 2", v, e, f));
  }
  if (!(SignedVolume(mesh) > 0)) {
    return absl::InternalError(absl::StrFormat("signed volume %g <= 0", SignedVolume(mesh)));
  }
  return absl::OkStatus();
}

TriangleMesh BoxMesh(const Point3d& h) {
  TriangleMesh m;
  // Corner k has sign bit 2, 1, 0 of k on x, y, z.
  for (int k = 0; k < 8; ++k) {
    m.vertices.push_back({(k & 4) ? h.x : -h.x, (k & 2) ? h.y : -h.y, (k & 1) ? h.z : -h.z});
  }
  // Each face as a counter-clockwise quad seen from outside.
  const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh CapsuleMesh(double radius, double half_length, int segments, int bands) {
  constexpr double kPiD = 3.14159265358979323846;
  TriangleMesh m;
  // Rings from the bottom pole up: latitude angles of the lower cap, the
  // cylinder's rings, the upper cap's.
  struct Ring {
    double z, r;
  };
  std::vector<Ring> rings;
  const int lat = segments / 4;
  for (int k = 1; k < lat; ++k) {  // lower cap, from the pole up
    const double a = -kPiD / 2 + kPiD / 2 * k / lat;
    rings.push_back({-half_length + radius * std::sin(a), radius * std::cos(a)});
  }
  for (int k = 0; k <= bands; ++k) rings.push_back({-half_length + 2 * half_length * k / bands, radius});
  for (int k = 1; k < lat; ++k) {
    const double a = kPiD / 2 * k / lat;
    rings.push_back({half_length + radius * std::sin(a), radius * std::cos(a)});
  }
  m.vertices.push_back({0, 0, -half_length - radius});  // bottom pole: vertex 0
  for (const Ring& ring : rings) {
    for (int s = 0; s < segments; ++s) {
      const double t = 2 * kPiD * s / segments;
      m.vertices.push_back({ring.r * std::cos(t), ring.r * std::sin(t), ring.z});
    }
  }
  const int top = static_cast<int>(m.vertices.size());
  m.vertices.push_back({0, 0, half_length + radius});
  auto at = [&](int ring, int s) { return 1 + ring * segments + (s % segments); };
  const int n = static_cast<int>(rings.size());
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, at(0, s + 1), at(0, s)});
    for (int r = 0; r + 1 < n; ++r) {
      m.triangles.push_back({at(r, s), at(r, s + 1), at(r + 1, s + 1)});
      m.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r + 1, s)});
    }
    m.triangles.push_back({top, at(n - 1, s), at(n - 1, s + 1)});
  }
  return m;
}

}  // namespace vamrmp
