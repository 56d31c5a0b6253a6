#include "geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>

namespace vamrmp {

Point3d TriangleNormal(const TriangleMesh& mesh, std::size_t t) {
  const auto& [a, b, c] = mesh.triangles[t];
  const Point3d& p = mesh.vertices[a];
  const Point3d& q = mesh.vertices[b];
  const Point3d& s = mesh.vertices[c];
  const double ux = q.x - p.x, uy = q.y - p.y, uz = q.z - p.z;
  const double vx = s.x - p.x, vy = s.y - p.y, vz = s.z - p.z;
  return {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
}

double SurfaceArea(const TriangleMesh& mesh) {
  double area = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Point3d n = TriangleNormal(mesh, t);
    area += 0.5 * std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  }
  return area;
}

double SignedVolume(const TriangleMesh& mesh) {
  // Each triangle with the origin spans a tetrahedron of signed volume
  // p . (q x s) / 6; they sum to the enclosed volume.
  double six_volume = 0;
  for (const auto& [a, b, c] : mesh.triangles) {
    const Point3d& p = mesh.vertices[a];
    const Point3d& q = mesh.vertices[b];
    const Point3d& s = mesh.vertices[c];
    six_volume += p.x * (q.y * s.z - q.z * s.y) - p.y * (q.x * s.z - q.z * s.x) +
                  p.z * (q.x * s.y - q.y * s.x);
  }
  return six_volume / 6;
}

std::array<Point3d, 2> BoundingBox(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return {};
  Point3d lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const Point3d& v : mesh.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  return {lo, hi};
}

}  // namespace vamrmp
