#include "robots/sphere_coverage_lib.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "absl/strings/str_cat.h"
#include "geometry/mesh_loader.h"
#include "geometry/mesh_sampling.h"

namespace vamrmp {
namespace {

constexpr double kBinWidth = 1e-5;  // 0.01 mm
constexpr int kBins = 50000;        // up to 0.5 m; beyond goes in the last bin

// Weighted miss histogram: shares and percentiles (upper bin edges).
class MissHistogram {
 public:
  MissHistogram() : bins_(kBins + 1, 0.0) {}

  // A surface sample of weight w (counts in shares and percentiles).
  void AddSample(double miss, double w) {
    total_ += w;
    if (miss > kCoveredWithin) outside_ += w;
    if (miss > 1e-3) over1_ += w;
    if (miss > 5e-3) over5_ += w;
    const int b = miss <= kCoveredWithin
                      ? 0
                      : std::min(kBins, 1 + static_cast<int>(std::floor(miss / kBinWidth)));
    bins_[b] += w;
    max_ = std::max(max_, miss);
  }
  // A vertex: counts in the maximum only.
  void AddVertex(double miss) { max_ = std::max(max_, miss); }

  void Merge(const MissHistogram& o) {
    for (int b = 0; b <= kBins; ++b) bins_[b] += o.bins_[b];
    total_ += o.total_;
    outside_ += o.outside_;
    over1_ += o.over1_;
    over5_ += o.over5_;
    max_ = std::max(max_, o.max_);
  }

  MissStats Stats() const {
    MissStats s;
    if (total_ > 0) {
      s.outside_share = outside_ / total_;
      s.over_1mm_share = over1_ / total_;
      s.over_5mm_share = over5_ / total_;
      double seen = 0;
      for (int b = 0; b <= kBins; ++b) {
        seen += bins_[b];
        if (seen >= 0.99 * total_) {
          s.p99_m = b == 0 ? 0.0 : std::min(max_, b * kBinWidth);
          break;
        }
      }
    }
    s.max_m = max_;
    return s;
  }

  // Scales every weight (so links pool by area).
  void Scale(double f) {
    for (double& b : bins_) b *= f;
    total_ *= f;
    outside_ *= f;
    over1_ *= f;
    over5_ *= f;
  }

 private:
  std::vector<double> bins_;
  double total_ = 0, outside_ = 0, over1_ = 0, over5_ = 0, max_ = 0;
};

// What one link contributes: its points and statistics, kept for the
// robot-wide pass.
struct LinkWork {
  const LinkMesh* mesh = nullptr;
  std::vector<Point3d> points;  // vertices first, then the area samples
  std::size_t vertices = 0;
  std::vector<double> own_miss;
  MissHistogram own, robot;
  LinkCoverage result;
  double outside_volume = 0;
};

absl::Status CheckOptions(const CoverageOptions& o) {
  if (o.surface_samples < 1 || o.volume_samples < 1 || o.configurations < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "coverage options: surface_samples (", o.surface_samples, ") and volume_samples (",
        o.volume_samples, ") must be at least 1 and configurations (", o.configurations,
        ") at least 0"));
  }
  return absl::OkStatus();
}

// Fills w.points, w.own_miss, w.own and the link's own and excess fields.
absl::Status MeasureOwn(const LinkMesh& link, absl::Span<const Ball> spheres,
                        const CoverageOptions& o, uint64_t seed, LinkWork* w) {
  if (spheres.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("link '", link.name, "' has collision meshes but no spheres"));
  }
  if (!(link.area > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("link '", link.name, "': its collision mesh has no area"));
  }
  w->mesh = &link;
  w->points = link.mesh.vertices;
  w->vertices = w->points.size();
  const std::vector<Point3d> samples =
      SampleSurface(link.mesh, static_cast<std::size_t>(o.surface_samples), seed);
  w->points.insert(w->points.end(), samples.begin(), samples.end());
  w->own_miss.resize(w->points.size());
  const double weight = 1.0 / static_cast<double>(samples.size());
  for (std::size_t k = 0; k < w->points.size(); ++k) {
    const double m = MissDistance(w->points[k], spheres);
    w->own_miss[k] = m;
    if (k < w->vertices) {
      w->own.AddVertex(m);
    } else {
      w->own.AddSample(m, weight);
    }
  }

  // Excess: points uniform in the union of the spheres, by rejection from
  // its box; the share outside the mesh.
  Point3d lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Ball& b : spheres) {
    lo = {std::min(lo.x, b.center.x - b.radius), std::min(lo.y, b.center.y - b.radius),
          std::min(lo.z, b.center.z - b.radius)};
    hi = {std::max(hi.x, b.center.x + b.radius), std::max(hi.y, b.center.y + b.radius),
          std::max(hi.z, b.center.z + b.radius)};
  }
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::size_t inside_union = 0, outside_mesh = 0, tries = 0;
  const std::size_t want = static_cast<std::size_t>(o.volume_samples);
  // A union fills at least pi/6 of its box when it is one sphere; many
  // small spheres in a large box fill less: cap the tries generously.
  const std::size_t max_tries = 1000 * want;
  while (inside_union < want && tries < max_tries) {
    ++tries;
    const Point3d p{lo.x + (hi.x - lo.x) * Uniform01(rng), lo.y + (hi.y - lo.y) * Uniform01(rng),
                    lo.z + (hi.z - lo.z) * Uniform01(rng)};
    if (MissDistance(p, spheres) > 0) continue;
    ++inside_union;
    if (!MeshContains(link.mesh, link.box, p)) ++outside_mesh;
  }
  LinkCoverage& r = w->result;
  r.link = link.name;
  r.spheres = static_cast<int>(spheres.size());
  r.vertices = w->vertices;
  r.surface_samples = samples.size();
  r.area_m2 = link.area;
  r.own = w->own.Stats();
  r.robot = r.own;
  r.volume_samples = inside_union;
  r.sphere_volume_m3 = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z) *
                       static_cast<double>(inside_union) / static_cast<double>(tries);
  if (inside_union > 0) {
    const double p = static_cast<double>(outside_mesh) / static_cast<double>(inside_union);
    r.excess_share = p;
    r.excess_stderr = std::sqrt(p * (1 - p) / static_cast<double>(inside_union));
  }
  w->outside_volume = r.excess_share * r.sphere_volume_m3;
  return absl::OkStatus();
}

Point3d Apply(const LinkPose& X, const Point3d& p) {
  const std::array<double, 3> q = X * std::array<double, 3>{p.x, p.y, p.z};
  return {q[0], q[1], q[2]};
}

}  // namespace

double MissDistance(const Point3d& p, absl::Span<const Ball> spheres) {
  double best = std::numeric_limits<double>::infinity();
  for (const Ball& b : spheres) {
    const double dx = p.x - b.center.x, dy = p.y - b.center.y, dz = p.z - b.center.z;
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz) - b.radius;
    if (d <= 0) return 0;
    best = std::min(best, d);
  }
  return best;
}

std::vector<Ball> LinkBalls(const RobotDescription& d, int link) {
  std::vector<Ball> out;
  for (const LinkSphere& s : d.spheres) {
    if (s.frame == link) {
      out.push_back({{s.p_F.x, s.p_F.y, s.p_F.z}, s.radius});
    }
  }
  return out;
}

absl::StatusOr<std::vector<LinkMesh>> LoadLinkMeshes(const std::vector<LinkInfo>& links) {
  std::vector<LinkMesh> out;
  for (std::size_t l = 0; l < links.size(); ++l) {
    const LinkInfo& info = links[l];
    if (info.meshes.empty()) continue;
    LinkMesh lm;
    lm.link = static_cast<int>(l);
    lm.name = info.name;
    for (const CollisionMesh& cm : info.meshes) {
      absl::StatusOr<TriangleMesh> m =
          LoadMesh(cm.path, {cm.scale[0], cm.scale[1], cm.scale[2]});
      if (!m.ok()) {
        return absl::Status(m.status().code(), absl::StrCat("link '", info.name,
                                                            "': collision mesh: ",
                                                            m.status().message()));
      }
      AppendMesh(TransformMesh(*m, cm.X_LM.R, cm.X_LM.p), &lm.mesh);
    }
    lm.box = BoundingBox(lm.mesh);
    lm.area = SurfaceArea(lm.mesh);
    out.push_back(std::move(lm));
  }
  return out;
}

absl::StatusOr<LinkCoverage> MeasureLinkCoverage(const LinkMesh& link,
                                                 absl::Span<const Ball> spheres,
                                                 const CoverageOptions& options) {
  if (absl::Status s = CheckOptions(options); !s.ok()) return s;
  LinkWork w;
  if (absl::Status s = MeasureOwn(link, spheres, options, options.seed, &w); !s.ok()) return s;
  return w.result;
}

absl::StatusOr<CoverageReport> MeasureCoverage(const RobotModel& model,
                                               const CoverageOptions& options) {
  if (absl::Status s = CheckOptions(options); !s.ok()) return s;
  const RobotDescription& d = model.description();
  auto named = [&](const absl::Status& s) {
    return absl::Status(s.code(), absl::StrCat(d.source, ": ", s.message()));
  };
  absl::StatusOr<std::vector<LinkMesh>> meshes = LoadLinkMeshes(d.links);
  if (!meshes.ok()) return named(meshes.status());
  if (meshes->empty()) {
    return named(absl::InvalidArgumentError("no link has a collision mesh: nothing to cover"));
  }
  std::vector<bool> has_mesh(d.links.size(), false);
  for (const LinkMesh& m : *meshes) has_mesh[m.link] = true;
  for (const SphereGroup& g : d.groups) {
    if (!has_mesh[g.frame]) {
      return named(absl::InvalidArgumentError(absl::StrCat(
          "link '", d.links[g.frame].name, "' has ", g.end - g.begin,
          " spheres but no collision mesh (its excess is undefined)")));
    }
  }

  std::vector<LinkWork> work(meshes->size());
  for (std::size_t k = 0; k < meshes->size(); ++k) {
    const LinkMesh& lm = (*meshes)[k];
    const std::vector<Ball> balls = LinkBalls(d, lm.link);
    // Each link its own stream, so adding a link leaves the others' samples.
    if (absl::Status s = MeasureOwn(lm, balls, options, options.seed + 7919 * (k + 1), &work[k]);
        !s.ok()) {
      return named(s);
    }
  }

  // Robot-wide: every point of every link against every sphere, at random
  // configurations. A point the link's own spheres cover stays covered.
  if (options.configurations > 0) {
    std::mt19937_64 rng(options.seed ^ 0x5bd1e995ull);
    std::vector<float> q(model.dof());
    std::vector<Ball> all(d.spheres.size());
    for (int c = 0; c < options.configurations; ++c) {
      for (std::size_t j = 0; j < q.size(); ++j) {
        q[j] = static_cast<float>(d.lower[j] + (d.upper[j] - d.lower[j]) * Uniform01(rng));
        q[j] = std::min(std::max(q[j], d.lower[j]), d.upper[j]);
      }
      const std::vector<LinkPose> X_BL = model.LinkPoses(q);
      for (std::size_t s = 0; s < d.spheres.size(); ++s) {
        const LinkSphere& ls = d.spheres[s];
        all[s] = {Apply(X_BL[ls.frame], {ls.p_F.x, ls.p_F.y, ls.p_F.z}), ls.radius};
      }
      for (LinkWork& w : work) {
        const LinkPose& X = X_BL[w.mesh->link];
        const double weight = 1.0 / static_cast<double>(w.points.size() - w.vertices);
        for (std::size_t k = 0; k < w.points.size(); ++k) {
          const double m = w.own_miss[k] > 0 ? MissDistance(Apply(X, w.points[k]), all) : 0.0;
          if (k < w.vertices) {
            w.robot.AddVertex(m);
          } else {
            w.robot.AddSample(m, weight);
          }
        }
      }
    }
  }

  CoverageReport report;
  report.model = model.name();
  report.options = options;
  MissHistogram own_all, robot_all;
  double area = 0, volume = 0, outside_volume = 0, var = 0;
  for (LinkWork& w : work) {
    if (options.configurations > 0) w.result.robot = w.robot.Stats();
    report.links.push_back(w.result);
    area += w.result.area_m2;
    volume += w.result.sphere_volume_m3;
    outside_volume += w.outside_volume;
    var += std::pow(w.result.excess_stderr * w.result.sphere_volume_m3, 2);
  }
  LinkCoverage& r = report.robot;
  r.link = "(robot)";
  for (LinkWork& w : work) {
    // Pool by area: a link's samples sum to weight 1 (own) or to
    // `configurations` (robot).
    w.own.Scale(w.result.area_m2 / area);
    own_all.Merge(w.own);
    if (options.configurations > 0) {
      w.robot.Scale(w.result.area_m2 / area);
      robot_all.Merge(w.robot);
    }
    r.spheres += w.result.spheres;
    r.vertices += w.result.vertices;
    r.surface_samples += w.result.surface_samples;
    r.volume_samples += w.result.volume_samples;
  }
  r.area_m2 = area;
  r.own = own_all.Stats();
  r.robot = options.configurations > 0 ? robot_all.Stats() : r.own;
  r.sphere_volume_m3 = volume;
  if (volume > 0) {
    r.excess_share = outside_volume / volume;
    r.excess_stderr = std::sqrt(var) / volume;
  }
  return report;
}

}  // namespace vamrmp
