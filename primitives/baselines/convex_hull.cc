#include "primitives/baselines/convex_hull.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"

namespace vamrmp {
namespace {

using Int128 = __int128;  // GCC and Clang on x86-64; the project builds with GCC

// Rounded coordinates are below 2^31 in magnitude (see ConvexHullGridPitch),
// so a difference is below 2^32, a cross product component below 2^65, and
// an orientation determinant (three products of 2^65 by 2^32) below 2^99.
struct IPoint {
  std::int64_t x, y, z;
};
struct IVector {
  Int128 x, y, z;
};

IVector Sub(const IPoint& a, const IPoint& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
IVector Cross(const IVector& a, const IVector& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Int128 Dot(const IVector& a, const IVector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool IsZero(const IVector& a) { return a.x == 0 && a.y == 0 && a.z == 0; }
double NormD(const IVector& a) {
  const double x = static_cast<double>(a.x), y = static_cast<double>(a.y),
               z = static_cast<double>(a.z);
  return std::sqrt(x * x + y * y + z * z);
}
std::int64_t Coord(const IPoint& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

// A triangle of the hull under construction. nbr[k] is the face across the
// edge v[k] -> v[(k + 1) % 3]; faces are never erased (only marked dead), so
// indices stay valid and the run stays deterministic.
struct Face {
  std::array<int, 3> v;
  std::array<int, 3> nbr = {-1, -1, -1};
  IVector normal;            // (v1 - v0) x (v2 - v0), outward, exact
  double inv_norm = 0;       // 1 / |normal|: turns Height into an approximate distance
  std::vector<int> outside;  // points strictly above this face
  bool alive = true;
  int visible_stamp = -1;  // == current stamp: in the visible set of this step
};

class Quickhull {
 public:
  explicit Quickhull(std::vector<IPoint> points) : p_(std::move(points)) {}

  absl::StatusOr<std::vector<std::array<int, 3>>> Run() {
    if (absl::Status s = InitialSimplex(); !s.ok()) return s;
    std::vector<int> candidates;
    for (int i = 0; i < static_cast<int>(p_.size()); ++i) {
      if (!is_vertex_[i]) candidates.push_back(i);
    }
    AssignOutside(candidates, 0);
    // Faces are appended as they are made, so one forward sweep reaches
    // every face that ever holds outside points.
    for (int fi = 0; fi < static_cast<int>(faces_.size()); ++fi) {
      if (faces_[fi].alive && !faces_[fi].outside.empty()) {
        if (absl::Status s = AddPoint(fi); !s.ok()) return s;
      }
    }
    // Postcondition, O(n F) and cheap next to the hull: nothing is above any
    // face. Quickhull guarantees it in exact arithmetic, which we have; a
    // failure is a bug.
    std::vector<std::array<int, 3>> triangles;
    for (const Face& f : faces_) {
      if (!f.alive) continue;
      for (int i = 0; i < static_cast<int>(p_.size()); ++i) {
        if (Height(f, i) > 0) {
          return absl::InternalError(
              absl::StrFormat("ConvexHull: point %d is above a final face (a bug)", i));
        }
      }
      triangles.push_back(f.v);
    }
    return triangles;
  }

 private:
  // Exact: positive iff point i is strictly above face f (outside).
  Int128 Height(const Face& f, int i) const { return Dot(f.normal, Sub(p_[i], p_[f.v[0]])); }
  // Approximate distance above f, only for choosing the farthest point.
  double Distance(const Face& f, int i) const {
    return static_cast<double>(Height(f, i)) * f.inv_norm;
  }

  // False if the triangle is degenerate (collinear vertices).
  bool SetPlane(Face& f) const {
    f.normal = Cross(Sub(p_[f.v[1]], p_[f.v[0]]), Sub(p_[f.v[2]], p_[f.v[0]]));
    if (IsZero(f.normal)) return false;
    f.inv_norm = 1 / NormD(f.normal);
    return true;
  }

  absl::Status InitialSimplex() {
    const int n = static_cast<int>(p_.size());
    if (n < 4) {
      return absl::InvalidArgumentError(
          absl::StrFormat("ConvexHull: %d points span no volume (need at least 4)", n));
    }
    // The farthest-apart pair among the six axis extremes.
    std::array<int, 6> extreme = {0, 0, 0, 0, 0, 0};  // argmin x, argmax x, argmin y, ...
    for (int i = 1; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        if (Coord(p_[i], a) < Coord(p_[extreme[2 * a]], a)) extreme[2 * a] = i;
        if (Coord(p_[i], a) > Coord(p_[extreme[2 * a + 1]], a)) extreme[2 * a + 1] = i;
      }
    }
    int i0 = 0, i1 = 0;
    Int128 best = -1;
    for (int a = 0; a < 6; ++a) {
      for (int b = a + 1; b < 6; ++b) {
        const IVector d = Sub(p_[extreme[a]], p_[extreme[b]]);
        if (Dot(d, d) > best) {
          best = Dot(d, d);
          i0 = extreme[a];
          i1 = extreme[b];
        }
      }
    }
    if (best == 0) {
      return absl::InvalidArgumentError(
          absl::StrFormat("ConvexHull: all %d points round to one point", n));
    }
    // The point farthest from the line i0-i1 (|cross|^2 up to 2^131: double).
    const IVector axis = Sub(p_[i1], p_[i0]);
    int i2 = -1;
    double best_d = 0;
    for (int i = 0; i < n; ++i) {
      const double dist = NormD(Cross(axis, Sub(p_[i], p_[i0])));
      if (dist > best_d) {
        best_d = dist;
        i2 = i;
      }
    }
    if (i2 < 0) {
      return absl::InvalidArgumentError(
          absl::StrFormat("ConvexHull: all %d points round to one line", n));
    }
    // The point farthest from the plane i0-i1-i2.
    Face base;
    base.v = {i0, i1, i2};
    if (!SetPlane(base)) return absl::InternalError("ConvexHull: degenerate initial triangle");
    int i3 = -1;
    best_d = 0;
    for (int i = 0; i < n; ++i) {
      const double dist = std::abs(static_cast<double>(Height(base, i)));
      if (dist > best_d) {
        best_d = dist;
        i3 = i;
      }
    }
    if (i3 < 0) {
      return absl::InvalidArgumentError(
          absl::StrFormat("ConvexHull: all %d points round to one plane", n));
    }
    // Orient the tetrahedron so every face has the fourth vertex below it.
    if (Height(base, i3) > 0) std::swap(i1, i2);
    const std::array<std::array<int, 3>, 4> tris = {
        {{i0, i1, i2}, {i0, i3, i1}, {i1, i3, i2}, {i2, i3, i0}}};
    std::map<std::pair<int, int>, int> edge_owner;  // directed edge -> face
    for (const auto& t : tris) {
      Face f;
      f.v = t;
      if (!SetPlane(f)) return absl::InternalError("ConvexHull: degenerate initial tetrahedron");
      faces_.push_back(std::move(f));
      for (int k = 0; k < 3; ++k) {
        edge_owner[{t[k], t[(k + 1) % 3]}] = static_cast<int>(faces_.size()) - 1;
      }
    }
    for (Face& f : faces_) {
      for (int k = 0; k < 3; ++k) {
        const auto it = edge_owner.find({f.v[(k + 1) % 3], f.v[k]});
        if (it == edge_owner.end()) return absl::InternalError("ConvexHull: open tetrahedron");
        f.nbr[k] = it->second;
      }
    }
    is_vertex_.assign(n, false);
    for (int i : {i0, i1, i2, i3}) is_vertex_[i] = true;
    return absl::OkStatus();
  }

  // Gives each point to the live face among [first_face, end) it is
  // farthest above, if it is strictly above any; drops it otherwise (it is
  // inside or on the hull: the visible faces it was above are gone, and the
  // new faces cover exactly the region they uncovered).
  void AssignOutside(const std::vector<int>& points, int first_face) {
    for (int i : points) {
      int best_face = -1;
      double best = -1;
      for (int fi = first_face; fi < static_cast<int>(faces_.size()); ++fi) {
        if (!faces_[fi].alive || Height(faces_[fi], i) <= 0) continue;
        const double dist = Distance(faces_[fi], i);
        if (best_face < 0 || dist > best) {
          best = dist;
          best_face = fi;
        }
      }
      if (best_face >= 0) faces_[best_face].outside.push_back(i);
    }
  }

  absl::Status AddPoint(int start) {
    // The farthest outside point (first in the outside list on ties).
    int apex = -1;
    double best = -1;
    for (int i : faces_[start].outside) {
      const double dist = Distance(faces_[start], i);
      if (apex < 0 || dist > best) {
        best = dist;
        apex = i;
      }
    }
    // Faces the apex is strictly above, grown from `start` across edges. For
    // a convex polytope and exact signs this set is a disc.
    ++stamp_;
    std::vector<int> visible = {start};
    faces_[start].visible_stamp = stamp_;
    for (std::size_t q = 0; q < visible.size(); ++q) {
      for (int g : faces_[visible[q]].nbr) {
        if (faces_[g].visible_stamp != stamp_ && Height(faces_[g], apex) > 0) {
          faces_[g].visible_stamp = stamp_;
          visible.push_back(g);
        }
      }
    }
    // Horizon: edges between a visible and a hidden face, directed as in the
    // visible face, so (a, b, apex) keeps the outward orientation.
    struct HorizonEdge {
      int a, b, hidden, hidden_slot;
    };
    std::vector<HorizonEdge> horizon;
    std::map<int, int> edge_from;  // a -> index in `horizon`
    for (int fi : visible) {
      const Face& f = faces_[fi];
      for (int k = 0; k < 3; ++k) {
        const int g = f.nbr[k];
        if (faces_[g].visible_stamp == stamp_) continue;
        int slot = -1;
        for (int m = 0; m < 3; ++m) {
          if (faces_[g].nbr[m] == fi) slot = m;
        }
        if (slot < 0) return absl::InternalError("ConvexHull: broken adjacency");
        if (!edge_from.emplace(f.v[k], static_cast<int>(horizon.size())).second) {
          return absl::InternalError("ConvexHull: pinched horizon (a bug)");
        }
        horizon.push_back({f.v[k], f.v[(k + 1) % 3], g, slot});
      }
    }
    if (horizon.empty()) return absl::InternalError("ConvexHull: every face visible (a bug)");
    // Walk the horizon as one loop.
    std::vector<int> loop;
    loop.reserve(horizon.size());
    for (int e = 0;;) {
      loop.push_back(e);
      const auto it = edge_from.find(horizon[e].b);
      if (it == edge_from.end()) return absl::InternalError("ConvexHull: open horizon (a bug)");
      e = it->second;
      if (e == 0) break;
      if (loop.size() > horizon.size()) {
        return absl::InternalError("ConvexHull: tangled horizon (a bug)");
      }
    }
    if (loop.size() != horizon.size()) {
      return absl::InternalError("ConvexHull: horizon in several loops (a bug)");
    }
    // Retire the visible faces, keeping their outside points for reassignment.
    std::vector<int> orphans;
    for (int fi : visible) {
      Face& f = faces_[fi];
      f.alive = false;
      for (int i : f.outside) {
        if (i != apex) orphans.push_back(i);
      }
      f.outside.clear();
      f.outside.shrink_to_fit();
    }
    // The cone from the horizon to the apex. The apex is strictly above the
    // visible face through each horizon edge, so never on its line: no
    // cone face is degenerate.
    const int first_new = static_cast<int>(faces_.size());
    const int m = static_cast<int>(loop.size());
    for (int j = 0; j < m; ++j) {
      const HorizonEdge& e = horizon[loop[j]];
      Face f;
      f.v = {e.a, e.b, apex};
      if (!SetPlane(f)) return absl::InternalError("ConvexHull: degenerate cone face (a bug)");
      f.nbr = {e.hidden, first_new + (j + 1) % m, first_new + (j + m - 1) % m};
      faces_[e.hidden].nbr[e.hidden_slot] = first_new + j;
      faces_.push_back(std::move(f));
    }
    is_vertex_[apex] = true;
    AssignOutside(orphans, first_new);
    return absl::OkStatus();
  }

  std::vector<IPoint> p_;
  std::vector<Face> faces_;
  std::vector<bool> is_vertex_;
  int stamp_ = 0;
};

}  // namespace

double ConvexHullGridPitch(double max_abs_coordinate) {
  int exponent = 0;
  std::frexp(max_abs_coordinate, &exponent);  // max_abs_coordinate < 2^exponent
  return std::ldexp(1.0, exponent - 31);
}

absl::StatusOr<TriangleMesh> ConvexHull(absl::Span<const Point3d> points) {
  double scale = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point3d& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("ConvexHull: point %d is not finite: (%g, %g, %g)", i, p.x, p.y, p.z));
    }
    scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  }
  // All zero (or no points): any positive pitch; the simplex check reports it.
  const double pitch = scale > 0 ? ConvexHullGridPitch(scale) : 1;
  std::vector<IPoint> rounded;
  rounded.reserve(points.size());
  for (const Point3d& p : points) {
    // Exact division by a power of two, then round to nearest: |q| <= 2^31.
    rounded.push_back(
        {std::llround(p.x / pitch), std::llround(p.y / pitch), std::llround(p.z / pitch)});
  }
  absl::StatusOr<std::vector<std::array<int, 3>>> triangles = Quickhull(rounded).Run();
  if (!triangles.ok()) return triangles.status();

  std::vector<int> index(points.size(), -1);
  for (const auto& t : *triangles) {
    for (int v : t) index[v] = 0;
  }
  TriangleMesh mesh;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (index[i] < 0) continue;
    index[i] = static_cast<int>(mesh.vertices.size());
    // Exact: a 32-bit integer times a power of two.
    mesh.vertices.push_back({static_cast<double>(rounded[i].x) * pitch,
                             static_cast<double>(rounded[i].y) * pitch,
                             static_cast<double>(rounded[i].z) * pitch});
  }
  for (const auto& [a, b, c] : *triangles) mesh.triangles.push_back({index[a], index[b], index[c]});
  return mesh;
}

}  // namespace vamrmp
