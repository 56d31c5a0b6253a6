#include "robots/spherize_lib.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_replace.h"
#include "geometry/mesh_sampling.h"
#include "tinyxml2.h"

namespace vamrmp {
namespace {

// Above this many candidates the grid is coarsened (memory of the cover
// lists, and time).
constexpr std::size_t kMaxCandidates = 40000;
constexpr double kStoredResolution = 1e-6;  // the URDF's digits
// Rounds of moving each centre to its points' smallest enclosing sphere.
constexpr int kCentreRounds = 3;

double Distance(const Point3d& a, const Point3d& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

absl::Status CheckOptions(const SpherizeOptions& o) {
  if (!(o.max_miss_m > 0) || !(o.cover_fraction > 0 && o.cover_fraction <= 1) ||
      !(o.grid_m > 0) || o.cover_samples < 1 || o.refine_rounds < 0 || o.refine_samples < 1 ||
      o.max_per_link < 1 || o.excess_samples < 1) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "spherize options: max_miss %g m and grid %g m must be positive, cover_fraction %g in "
        "(0, 1], cover_samples %d, refine_samples %d, max_per_link %d and excess_samples %d at "
        "least 1, refine_rounds %d at least 0",
        o.max_miss_m, o.grid_m, o.cover_fraction, o.cover_samples, o.refine_samples,
        o.max_per_link, o.excess_samples, o.refine_rounds));
  }
  return absl::OkStatus();
}

struct Candidate {
  Point3d c;
  double depth = 0;  // distance to the surface
};

// Grid points inside the mesh with their depths.
std::vector<Candidate> Candidates(const LinkMesh& link, const SpherizeOptions& o) {
  const Point3d lo = link.box[0], hi = link.box[1];
  const double ext[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  double g = std::min(o.grid_m, std::min({ext[0], ext[1], ext[2]}) / 8);
  auto count = [&](double step) {
    double n = 1;
    for (const double e : ext) n *= std::max(1.0, std::floor(e / step));
    return n;
  };
  // The box's grid, coarsened until it fits the cap.
  while (count(g) > kMaxCandidates) g *= 1.25;
  std::vector<Candidate> out;
  int n[3];
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::floor(ext[k] / g)));
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j < n[1]; ++j) {
      for (int k = 0; k < n[2]; ++k) {
        // Cell centres, so the grid sits symmetrically in the box.
        const Point3d p{lo.x + (i + 0.5) * ext[0] / n[0], lo.y + (j + 0.5) * ext[1] / n[1],
                        lo.z + (k + 0.5) * ext[2] / n[2]};
        if (!MeshContains(link.mesh, link.box, p)) continue;
        const double d = DistanceToSurface(link.mesh, p);
        if (d > 0) out.push_back({p, d});
      }
    }
  }
  return out;
}

// k centres spread over the interior points: farthest-point seeding from
// the deepest point, then Lloyd iterations (k-means).
std::vector<Point3d> InteriorCentres(const std::vector<Candidate>& interior, int k) {
  const std::size_t n = interior.size();
  std::vector<Point3d> centres;
  std::size_t first = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (interior[i].depth > interior[first].depth) first = i;
  }
  centres.push_back(interior[first].c);
  std::vector<double> near(n, INFINITY);
  while (static_cast<int>(centres.size()) < k) {
    std::size_t far = 0;
    for (std::size_t i = 0; i < n; ++i) {
      near[i] = std::min(near[i], Distance(interior[i].c, centres.back()));
      if (near[i] > near[far]) far = i;
    }
    if (!(near[far] > 0)) break;  // fewer distinct points than k
    centres.push_back(interior[far].c);
  }
  std::vector<int> label(n, 0);
  for (int it = 0; it < 15; ++it) {
    std::vector<Point3d> sum(centres.size(), Point3d{0, 0, 0});
    std::vector<int> members(centres.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      double best = INFINITY;
      for (std::size_t c = 0; c < centres.size(); ++c) {
        const double d = Distance(interior[i].c, centres[c]);
        if (d < best) {
          best = d;
          label[i] = static_cast<int>(c);
        }
      }
      Point3d& s = sum[label[i]];
      s = {s.x + interior[i].c.x, s.y + interior[i].c.y, s.z + interior[i].c.z};
      ++members[label[i]];
    }
    for (std::size_t c = 0; c < centres.size(); ++c) {
      if (members[c] > 0) {
        centres[c] = {sum[c].x / members[c], sum[c].y / members[c], sum[c].z / members[c]};
      }
    }
  }
  return centres;
}

// Spheres at `centres` covering `points` within tol: each point goes to its
// nearest centre, each radius reaches its farthest point; then each sphere
// in turn (largest first) shrinks to what only it covers, or goes.
std::vector<Ball> Cover(const std::vector<Point3d>& points, const std::vector<Point3d>& centres,
                        double tol) {
  const std::size_t P = points.size();
  std::vector<Ball> chosen;
  for (const Point3d& c : centres) chosen.push_back({c, 0});
  // Rounds of: each point to its nearest centre, then each centre to the
  // centre of the smallest sphere around its points (Badoiu-Clarkson
  // iterations), which is what its radius has to reach.
  std::vector<std::size_t> owner(P, 0);
  for (int round = 0; round <= kCentreRounds; ++round) {
    for (std::size_t p = 0; p < P; ++p) {
      double d_best = INFINITY;
      for (std::size_t c = 0; c < chosen.size(); ++c) {
        const double d = Distance(points[p], chosen[c].center);
        if (d < d_best) {
          d_best = d;
          owner[p] = c;
        }
      }
    }
    std::vector<std::vector<std::size_t>> members(chosen.size());
    for (std::size_t p = 0; p < P; ++p) members[owner[p]].push_back(p);
    for (std::size_t c = 0; c < chosen.size(); ++c) {
      Ball& b = chosen[c];
      auto reach = [&](const Point3d& at, std::size_t* far) {
        double r = 0;
        for (const std::size_t p : members[c]) {
          const double d = Distance(points[p], at);
          if (d >= r) {
            r = d;
            *far = p;
          }
        }
        return r;
      };
      if (members[c].empty()) {
        b.radius = 0;
        continue;
      }
      std::size_t far = members[c][0];
      Point3d at = b.center;
      double best = reach(at, &far);
      Point3d best_at = at;
      if (round < kCentreRounds) {
        for (int it = 1; it <= 200; ++it) {
          const Point3d& f = points[far];
          const double step = 1.0 / (it + 1);
          at = {at.x + (f.x - at.x) * step, at.y + (f.y - at.y) * step, at.z + (f.z - at.z) * step};
          const double r = reach(at, &far);
          if (r < best) {
            best = r;
            best_at = at;
          }
        }
      }
      b = {best_at, best};
    }
  }
  std::vector<int> count(P, 0);
  for (const Ball& b : chosen) {
    for (std::size_t p = 0; p < P; ++p) {
      if (b.radius > 0 && Distance(points[p], b.center) <= b.radius + tol) ++count[p];
    }
  }
  std::vector<std::size_t> order(chosen.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return chosen[a].radius > chosen[b].radius;
  });
  std::vector<bool> keep(chosen.size(), true);
  for (const std::size_t k : order) {
    Ball& b = chosen[k];
    if (!(b.radius > 0)) {
      keep[k] = false;
      continue;
    }
    double need = -INFINITY;
    for (std::size_t p = 0; p < P; ++p) {
      const double d = Distance(points[p], b.center);
      if (d <= b.radius + tol && count[p] == 1) need = std::max(need, d - tol);
    }
    const double r = need == -INFINITY ? 0.0 : std::max(need, kStoredResolution);
    for (std::size_t p = 0; p < P; ++p) {
      const double d = Distance(points[p], b.center);
      const bool before = d <= b.radius + tol;
      const bool after = r > 0 && d <= r + tol;
      if (before && !after) --count[p];
    }
    if (r == 0) {
      keep[k] = false;
    } else {
      b.radius = std::min(b.radius, r);
    }
  }
  std::vector<Ball> out;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    if (keep[k]) out.push_back(chosen[k]);
  }
  return out;
}

double Round(double v) { return std::round(v / kStoredResolution) * kStoredResolution; }

}  // namespace

absl::StatusOr<LinkSpheres> SpherizeLink(const LinkMesh& link, int spheres,
                                         const SpherizeOptions& o) {
  if (absl::Status s = CheckOptions(o); !s.ok()) return s;
  if (spheres < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("link '", link.name, "': ", spheres, " spheres asked for"));
  }
  const std::vector<Candidate> interior = Candidates(link, o);
  if (interior.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "link '", link.name, "': no grid point inside its mesh (open or flat mesh?)"));
  }
  const double tol = o.cover_fraction * o.max_miss_m;
  std::vector<Point3d> points = link.mesh.vertices;
  const std::vector<Point3d> samples =
      SampleSurface(link.mesh, static_cast<std::size_t>(o.cover_samples), o.seed);
  points.insert(points.end(), samples.begin(), samples.end());
  std::vector<Ball> balls = Cover(points, InteriorCentres(interior, spheres), tol);
  // Fresh samples missed by more than the cover tolerance: the sphere that
  // misses each least grows to it (growing never uncovers anything).
  for (int round = 0; round < o.refine_rounds; ++round) {
    const std::vector<Point3d> fresh = SampleSurface(
        link.mesh, static_cast<std::size_t>(o.refine_samples), o.seed + 1000003 * (round + 1));
    std::size_t grown = 0;
    for (const Point3d& p : fresh) {
      std::size_t best = 0;
      double miss = INFINITY;
      for (std::size_t k = 0; k < balls.size(); ++k) {
        const double m = Distance(p, balls[k].center) - balls[k].radius;
        if (m < miss) {
          miss = m;
          best = k;
        }
      }
      if (miss > tol) {
        balls[best].radius = Distance(p, balls[best].center);
        ++grown;
      }
    }
    if (grown == 0) break;
  }
  LinkSpheres out;
  out.link = link.name;
  for (const Ball& b : balls) {
    // Stored to 1 um: the centre moves by at most sqrt(3)/2 um, so the
    // radius grows by 1 um and is rounded up.
    out.spheres.push_back(
        {{Round(b.center.x), Round(b.center.y), Round(b.center.z)},
         std::ceil((b.radius + kStoredResolution) / kStoredResolution) * kStoredResolution});
  }
  return out;
}

absl::StatusOr<std::vector<SpherizeTrial>> SpherizeCounts(const LinkMesh& link,
                                                          const SpherizeOptions& o) {
  std::vector<SpherizeTrial> out;
  CoverageOptions measure;
  measure.surface_samples = 1;  // only the excess is used here
  measure.volume_samples = o.excess_samples;
  measure.seed = o.seed + 77;
  for (int k = 1; k <= o.max_per_link; ++k) {
    absl::StatusOr<LinkSpheres> s = SpherizeLink(link, k, o);
    if (!s.ok()) return s.status();
    absl::StatusOr<LinkCoverage> c = MeasureLinkCoverage(link, s->spheres, measure);
    if (!c.ok()) return c.status();
    SpherizeTrial t;
    t.spheres = *std::move(s);
    t.union_volume = c->sphere_volume_m3;
    t.outside_volume = c->excess_share * c->sphere_volume_m3;
    out.push_back(std::move(t));
  }
  return out;
}

absl::StatusOr<std::vector<LinkSpheres>> AllocateSpheres(
    const std::vector<std::vector<SpherizeTrial>>& trials, int total) {
  const std::size_t L = trials.size();
  if (total < static_cast<int>(L)) {
    return absl::InvalidArgumentError(
        absl::StrCat(total, " spheres cannot cover ", L, " links (one each at least)"));
  }
  // Start from each link's best single trial, then spend the budget where
  // the volume outside the meshes falls most per sphere added.
  std::vector<std::size_t> pick(L, 0);
  auto used = [&] {
    int n = 0;
    for (std::size_t l = 0; l < L; ++l) n += trials[l][pick[l]].spheres.spheres.size();
    return n;
  };
  while (true) {
    double best_rate = 0;
    std::size_t best_l = L, best_k = 0;
    const int now = used();
    for (std::size_t l = 0; l < L; ++l) {
      const SpherizeTrial& cur = trials[l][pick[l]];
      for (std::size_t k = pick[l] + 1; k < trials[l].size(); ++k) {
        const int extra = static_cast<int>(trials[l][k].spheres.spheres.size()) -
                          static_cast<int>(cur.spheres.spheres.size());
        if (extra <= 0 || now + extra > total) continue;
        const double rate = (cur.outside_volume - trials[l][k].outside_volume) / extra;
        if (rate > best_rate) {
          best_rate = rate;
          best_l = l;
          best_k = k;
        }
      }
    }
    if (best_l == L) break;
    pick[best_l] = best_k;
  }
  std::vector<LinkSpheres> out;
  for (std::size_t l = 0; l < L; ++l) out.push_back(trials[l][pick[l]].spheres);
  return out;
}

absl::Status WriteSpherizedUrdf(const std::string& source_urdf,
                                const std::vector<LinkSpheres>& spheres,
                                const std::string& output, const std::string& comment) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(source_urdf.c_str()) != tinyxml2::XML_SUCCESS) {
    return absl::InvalidArgumentError(absl::StrCat(
        "cannot read the URDF ", source_urdf, ": ", doc.ErrorStr() ? doc.ErrorStr() : ""));
  }
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(source_urdf, ": no <robot> element"));
  }
  // Comments of the source describe its meshes: replaced by ours.
  for (tinyxml2::XMLNode* n = doc.FirstChild(); n != nullptr;) {
    tinyxml2::XMLNode* next = n->NextSibling();
    if (n->ToComment() != nullptr) doc.DeleteChild(n);
    n = next;
  }
  for (tinyxml2::XMLNode* n = robot->FirstChild(); n != nullptr;) {
    tinyxml2::XMLNode* next = n->NextSibling();
    if (n->ToComment() != nullptr) robot->DeleteChild(n);
    n = next;
  }
  std::vector<tinyxml2::XMLElement*> links;
  for (tinyxml2::XMLElement* l = robot->FirstChildElement("link"); l != nullptr;
       l = l->NextSiblingElement("link")) {
    for (const char* tag : {"collision", "visual"}) {
      while (tinyxml2::XMLElement* c = l->FirstChildElement(tag)) l->DeleteChild(c);
    }
    links.push_back(l);
  }
  for (const LinkSpheres& ls : spheres) {
    tinyxml2::XMLElement* link = nullptr;
    for (tinyxml2::XMLElement* l : links) {
      const char* name = l->Attribute("name");
      if (name != nullptr && ls.link == name) link = l;
    }
    if (link == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat(source_urdf, ": no link '", ls.link, "' to put spheres on"));
    }
    for (const Ball& b : ls.spheres) {
      tinyxml2::XMLElement* c = doc.NewElement("collision");
      tinyxml2::XMLElement* g = doc.NewElement("geometry");
      tinyxml2::XMLElement* s = doc.NewElement("sphere");
      s->SetAttribute("radius", absl::StrFormat("%.6f", b.radius).c_str());
      g->InsertEndChild(s);
      c->InsertEndChild(g);
      tinyxml2::XMLElement* o = doc.NewElement("origin");
      o->SetAttribute(
          "xyz", absl::StrFormat("%.6f %.6f %.6f", b.center.x, b.center.y, b.center.z).c_str());
      o->SetAttribute("rpy", "0 0 0");
      c->InsertEndChild(o);
      link->InsertEndChild(c);
    }
  }
  // "--" may not appear inside an XML comment.
  const std::string text = absl::StrReplaceAll(comment, {{"--", "- -"}});
  doc.InsertFirstChild(doc.NewComment(absl::StrCat(" ", text, " ").c_str()));
  if (doc.FirstChild()->NextSibling() != nullptr &&
      doc.FirstChild()->NextSibling()->ToDeclaration() != nullptr) {
    // Keep the XML declaration first.
    tinyxml2::XMLNode* decl = doc.FirstChild()->NextSibling();
    doc.InsertFirstChild(decl);
  }
  if (doc.SaveFile(output.c_str()) != tinyxml2::XML_SUCCESS) {
    return absl::DataLossError(absl::StrCat("cannot write the spherized URDF ", output));
  }
  return absl::OkStatus();
}

}  // namespace vamrmp
