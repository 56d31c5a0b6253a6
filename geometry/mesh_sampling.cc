#include "geometry/mesh_sampling.h"

#include <algorithm>
#include <cmath>

namespace vamrmp {
namespace {

constexpr double kPiD = 3.14159265358979323846;

struct V3 {
  double x, y, z;
};
V3 Sub(const Point3d& a, const Point3d& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double Dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 Cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double Norm(const V3& a) { return std::sqrt(Dot(a, a)); }

// Squared distance from p to the closest point of triangle (a, b, c), by the
// region of the triangle's plane p projects into (a vertex, an edge or the
// face).
double SquaredDistanceToTriangle(const Point3d& p, const Point3d& a, const Point3d& b,
                                 const Point3d& c) {
  const V3 ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  auto at = [&](double v, double w) {  // a + v ab + w ac, squared distance to p
    const V3 q = {a.x + v * ab.x + w * ac.x - p.x, a.y + v * ab.y + w * ac.y - p.y,
                  a.z + v * ab.z + w * ac.z - p.z};
    return Dot(q, q);
  };
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return Dot(ap, ap);  // vertex a
  const V3 bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return Dot(bp, bp);  // vertex b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);  // edge ab
  const V3 cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return Dot(cp, cp);  // vertex c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));  // edge ac
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {  // edge bc
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double denom = va + vb + vc;
  if (!(denom > 0)) {  // degenerate triangle: the nearest of its edges' ends
    return std::min({Dot(ap, ap), Dot(bp, bp), Dot(cp, cp)});
  }
  return at(vb / denom, vc / denom);  // the face
}

}  // namespace

std::vector<Point3d> SampleSurface(const TriangleMesh& mesh, std::size_t n, uint64_t seed) {
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Point3d nt = TriangleNormal(mesh, t);
    total += 0.5 * std::sqrt(nt.x * nt.x + nt.y * nt.y + nt.z * nt.z);
    cumulative.push_back(total);
  }
  std::vector<Point3d> out;
  if (!(total > 0)) return out;
  out.reserve(n);
  std::mt19937_64 rng(seed);
  for (std::size_t k = 0; k < n; ++k) {
    const double pick = Uniform01(rng) * total;
    const std::size_t t = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        cumulative.size() - 1);
    // Uniform in the triangle: fold the unit square's upper half back.
    double u = Uniform01(rng), v = Uniform01(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const auto& [ia, ib, ic] = mesh.triangles[t];
    const Point3d& a = mesh.vertices[ia];
    const Point3d& b = mesh.vertices[ib];
    const Point3d& c = mesh.vertices[ic];
    out.push_back({a.x + u * (b.x - a.x) + v * (c.x - a.x), a.y + u * (b.y - a.y) + v * (c.y - a.y),
                   a.z + u * (b.z - a.z) + v * (c.z - a.z)});
  }
  return out;
}

double WindingNumber(const TriangleMesh& mesh, const Point3d& p) {
  // The solid angle of each triangle seen from p (Van Oosterom and
  // Strackee's formula), summed.
  double omega = 0;
  for (const auto& [ia, ib, ic] : mesh.triangles) {
    const V3 a = Sub(mesh.vertices[ia], p), b = Sub(mesh.vertices[ib], p),
             c = Sub(mesh.vertices[ic], p);
    const double la = Norm(a), lb = Norm(b), lc = Norm(c);
    const double num = Dot(a, Cross(b, c));
    const double den = la * lb * lc + Dot(a, b) * lc + Dot(b, c) * la + Dot(c, a) * lb;
    omega += 2 * std::atan2(num, den);
  }
  return omega / (4 * kPiD);
}

bool MeshContains(const TriangleMesh& mesh, const std::array<Point3d, 2>& box, const Point3d& p) {
  if (p.x < box[0].x || p.y < box[0].y || p.z < box[0].z || p.x > box[1].x || p.y > box[1].y ||
      p.z > box[1].z) {
    return false;
  }
  return WindingNumber(mesh, p) >= 0.5;
}

double DistanceToSurface(const TriangleMesh& mesh, const Point3d& p) {
  double best = INFINITY;
  for (const auto& [a, b, c] : mesh.triangles) {
    best = std::min(best,
                    SquaredDistanceToTriangle(p, mesh.vertices[a], mesh.vertices[b], mesh.vertices[c]));
  }
  return std::sqrt(best);
}

TriangleMesh TransformMesh(const TriangleMesh& mesh, const double R[3][3], const double t[3]) {
  TriangleMesh out = mesh;
  for (Point3d& v : out.vertices) {
    const Point3d w = v;
    v = {R[0][0] * w.x + R[0][1] * w.y + R[0][2] * w.z + t[0],
         R[1][0] * w.x + R[1][1] * w.y + R[1][2] * w.z + t[1],
         R[2][0] * w.x + R[2][1] * w.y + R[2][2] * w.z + t[2]};
  }
  return out;
}

void AppendMesh(const TriangleMesh& b, TriangleMesh* a) {
  const int offset = static_cast<int>(a->vertices.size());
  a->vertices.insert(a->vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& [i, j, k] : b.triangles) a->triangles.push_back({i + offset, j + offset, k + offset});
}

}  // namespace vamrmp
