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

}  // namespace vamrmp
