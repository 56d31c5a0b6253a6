#include "viewer/solution_page.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "geometry/mesh_loader.h"
#include "geometry/triangle_mesh.h"
#include "io/report_writer.h"
#include "primitives/backends.h"
#include "primitives/validation_backend.h"
#include "robots/robot_model.h"
#include "viewer/page_assets.h"
#include "viewer/world_spheres.h"

namespace vamrmp {
namespace {

// One colour per robot, cycled: distinct hues, none of them red (the
// conflict's colour).
constexpr const char* kRobotColors[] = {"#1f77b4", "#2ca02c", "#ff9f1c", "#9467bd",
                                        "#17becf", "#8c564b", "#e377c2", "#bcbd22",
                                        "#3a5fcd", "#7f7f7f", "#00a087", "#f0c808"};

// Largest stored magnitude of the 16-bit fixed-point centres, link origins
// and rotation entries (a margin below 32767 keeps rounding inside the
// range).
constexpr double kFixedPointMax = 32000.0;

std::string Num(double v) { return absl::StrFormat("%.6g", v); }

std::string Vec(const Vector3& v) {
  return absl::StrCat("[", Num(v.x), ",", Num(v.y), ",", Num(v.z), "]");
}

std::string ObstaclesJson(const Environment& env) {
  std::vector<std::string> boxes, cylinders, capsules, spheres;
  for (const Cuboid& c : env.cuboids()) {
    const Rotation3& R = c.X_WC.rotation();
    std::vector<std::string> r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r.push_back(Num(R.r[i][j]));
    }
    boxes.push_back(absl::StrCat("{\"p\":", Vec(c.X_WC.translation()), ",\"R\":[",
                                 absl::StrJoin(r, ","), "],\"h\":", Vec(c.half_extents), "}"));
  }
  for (const Cylinder& c : env.cylinders()) {
    cylinders.push_back(
        absl::StrCat("{\"p0\":", Vec(c.p0), ",\"p1\":", Vec(c.p1), ",\"r\":", Num(c.radius), "}"));
  }
  for (const Capsule& c : env.capsules()) {
    capsules.push_back(
        absl::StrCat("{\"p0\":", Vec(c.p0), ",\"p1\":", Vec(c.p1), ",\"r\":", Num(c.radius), "}"));
  }
  for (const Sphere& s : env.spheres()) {
    spheres.push_back(absl::StrCat("{\"p\":", Vec(s.center), ",\"r\":", Num(s.radius), "}"));
  }
  return absl::StrCat("{\"boxes\":[", absl::StrJoin(boxes, ","), "],\"cylinders\":[",
                      absl::StrJoin(cylinders, ","), "],\"capsules\":[",
                      absl::StrJoin(capsules, ","), "],\"spheres\":[",
                      absl::StrJoin(spheres, ","), "]}");
}

// The robots' collision meshes as the page stores them: every file (at its
// scale) once, and per robot the parts that draw them and the link of each
// pose slot (the links with at least one part, in link order).
struct PageMeshes {
  struct Part {
    std::size_t mesh, slot;
    LinkPose X_LM;  // the mesh in its link's frame
  };
  std::vector<TriangleMesh> meshes;
  std::vector<std::vector<Part>> parts;      // per robot
  std::vector<std::vector<int>> slot_links;  // per robot
  std::size_t triangles = 0, slots = 0;
};

absl::StatusOr<PageMeshes> LoadPageMeshes(const Team& team) {
  PageMeshes out;
  out.parts.resize(team.size());
  out.slot_links.resize(team.size());
  std::map<std::tuple<std::string, double, double, double>, std::size_t> loaded;
  for (std::size_t i = 0; i < team.size(); ++i) {
    const RobotModel& model = team.model(i);
    const std::vector<LinkInfo>& links = model.description().links;
    for (std::size_t l = 0; l < links.size(); ++l) {
      if (links[l].meshes.empty()) continue;
      const std::size_t slot = out.slot_links[i].size();
      out.slot_links[i].push_back(static_cast<int>(l));
      for (const CollisionMesh& m : links[l].meshes) {
        auto [it, added] = loaded.try_emplace({m.path, m.scale[0], m.scale[1], m.scale[2]},
                                              out.meshes.size());
        if (added) {
          absl::StatusOr<TriangleMesh> mesh =
              LoadMesh(m.path, {m.scale[0], m.scale[1], m.scale[2]});
          if (!mesh.ok()) {
            return absl::Status(mesh.status().code(),
                                absl::StrCat("solution page: robot ", i, " (", model.name(),
                                             "), link '", links[l].name,
                                             "': ", mesh.status().message()));
          }
          out.triangles += mesh->triangles.size();
          out.meshes.push_back(*std::move(mesh));
        }
        out.parts[i].push_back({it->second, slot, m.X_LM});
      }
    }
    out.slots += out.slot_links[i].size();
  }
  return out;
}

// Little-endian 32-bit words, as the page's typed arrays read them.
void AppendWord(std::uint32_t w, std::string* out) {
  for (int k = 0; k < 4; ++k) out->push_back(static_cast<char>((w >> (8 * k)) & 0xff));
}

// round(v) as a little-endian int16 (|v| <= kFixedPointMax).
void AppendFixed(double v, std::string* out) {
  const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(v)));
  out->push_back(static_cast<char>(u & 0xff));
  out->push_back(static_cast<char>(u >> 8));
}

void AppendFloat(double v, std::string* out) {
  const float f = static_cast<float>(v);
  std::uint32_t w;
  std::memcpy(&w, &f, sizeof w);
  AppendWord(w, out);
}

// R row by row, then p.
std::string PoseJson(const LinkPose& X) {
  std::vector<std::string> v;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) v.push_back(Num(X.R[i][j]));
  }
  for (int i = 0; i < 3; ++i) v.push_back(Num(X.p[i]));
  return absl::StrCat("[", absl::StrJoin(v, ","), "]");
}

// {"v": vertices (float32 x y z), "t": triangles (uint32 a b c)}, base64.
std::string MeshJson(const TriangleMesh& mesh) {
  std::string v, t;
  for (const Point3d& p : mesh.vertices) {
    AppendFloat(p.x, &v);
    AppendFloat(p.y, &v);
    AppendFloat(p.z, &v);
  }
  for (const std::array<int, 3>& tri : mesh.triangles) {
    for (int c : tri) AppendWord(static_cast<std::uint32_t>(c), &t);
  }
  return absl::StrCat("{\"v\":\"", absl::Base64Escape(v), "\",\"t\":\"", absl::Base64Escape(t),
                      "\"}");
}

// The timesteps stored as frames: all of them, or every k-th (with the last
// one and `keep`) when there are too many coordinates (`per_frame` each).
std::vector<std::size_t> FrameTimesteps(std::size_t timesteps, std::size_t per_frame,
                                        std::size_t max_coordinates,
                                        std::optional<std::size_t> keep) {
  per_frame = std::max<std::size_t>(1, per_frame);
  const std::size_t budget = std::max<std::size_t>(2, max_coordinates / per_frame);
  const std::size_t stride = timesteps <= budget ? 1 : (timesteps + budget - 2) / (budget - 1);
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < timesteps; t += stride) out.push_back(t);
  if (out.back() != timesteps - 1) out.push_back(timesteps - 1);
  if (keep && !std::binary_search(out.begin(), out.end(), *keep)) {
    out.insert(std::upper_bound(out.begin(), out.end(), *keep), *keep);
  }
  return out;
}

// The spheres of the conflict's two robots that touch at its frame, from
// the exact centres (the page's 16-bit ones can miss a contact of a few
// micrometres): [[robot, sphere], ...]. If float rounding leaves no pair
// touching here, the closest pair stands for the contact.
std::string ContactsJson(const Team& team, const std::vector<std::vector<float>>& centers,
                         std::size_t frame, const Conflict& c) {
  const int robots[2] = {c.robot_i, c.robot_j};
  const float* p[2];
  const float* radius[2];
  std::size_t n[2];
  for (int k = 0; k < 2; ++k) {
    const RobotModel& model = team.model(robots[k]);
    n[k] = model.num_spheres();
    p[k] = centers[robots[k]].data() + frame * n[k] * 3;
    radius[k] = model.layout().sphere_radius;
  }
  std::vector<std::pair<std::size_t, std::size_t>> touching;
  std::pair<std::size_t, std::size_t> closest = {0, 0};
  double closest_gap = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < n[0]; ++a) {
    for (std::size_t b = 0; b < n[1]; ++b) {
      const double dx = p[0][3 * a] - p[1][3 * b], dy = p[0][3 * a + 1] - p[1][3 * b + 1],
                   dz = p[0][3 * a + 2] - p[1][3 * b + 2];
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) - radius[0][a] - radius[1][b];
      if (gap <= 0) touching.push_back({a, b});
      if (gap < closest_gap) {
        closest_gap = gap;
        closest = {a, b};
      }
    }
  }
  if (touching.empty()) touching.push_back(closest);
  std::vector<std::string> out;
  std::vector<std::pair<int, std::size_t>> seen;
  for (const auto& [a, b] : touching) {
    using RobotSphere = std::pair<int, std::size_t>;
    for (const RobotSphere& rs : {RobotSphere{robots[0], a}, RobotSphere{robots[1], b}}) {
      if (std::find(seen.begin(), seen.end(), rs) != seen.end()) continue;
      seen.push_back(rs);
      out.push_back(absl::StrCat("[", rs.first, ",", rs.second, "]"));
    }
  }
  return absl::StrCat("[", absl::StrJoin(out, ","), "]");
}

}  // namespace

absl::StatusOr<std::string> SolutionPageHtml(const std::shared_ptr<const Team>& team,
                                             const PathSet& paths,
                                             const SolutionPageOptions& options) {
  if (team == nullptr) return absl::InvalidArgumentError("solution page: no team");
  if (absl::Status s = ValidatePathSet(paths, team->dimensions()); !s.ok()) return s;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (absl::Status s = RobotPath::CheckStates(paths[i].dimension(), paths[i].states()); !s.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("path of robot ", i, ": ", s.message()));
    }
  }
  // What the page says about the paths: MV's verdict and FFC's conflict.
  absl::StatusOr<std::unique_ptr<ValidationBackend>> backend =
      MakeValidationBackend("vamrmp", team);
  if (!backend.ok()) return backend.status();
  absl::StatusOr<bool> valid = (*backend)->MotionValidation(paths);
  if (!valid.ok()) return valid.status();
  absl::StatusOr<std::optional<Conflict>> conflict = (*backend)->FindFirstConflict(paths);
  if (!conflict.ok()) return conflict.status();

  // No meshes unless they are loaded below: a part list and slot list per
  // robot, all empty.
  PageMeshes meshes;
  meshes.parts.resize(team->size());
  meshes.slot_links.resize(team->size());
  std::string mesh_note;
  if (options.meshes) {
    absl::StatusOr<PageMeshes> loaded = LoadPageMeshes(*team);
    if (!loaded.ok()) return loaded.status();
    if (loaded->triangles > options.max_mesh_triangles) {
      mesh_note = absl::StrCat("Meshes left out: ", loaded->triangles,
                               " triangles, more than this page's max_mesh_triangles (",
                               options.max_mesh_triangles, "). The robots are their spheres.");
    } else {
      meshes = *std::move(loaded);
    }
  }

  const std::size_t T = MaxTimesteps(paths);
  std::size_t total_spheres = 0;
  for (std::size_t i = 0; i < team->size(); ++i) total_spheres += team->model(i).num_spheres();
  const std::vector<std::size_t> frames = FrameTimesteps(
      T, 3 * total_spheres + 12 * meshes.slots, options.max_stored_coordinates,
      conflict->has_value() ? std::optional<std::size_t>((*conflict)->t) : std::nullopt);

  // Centres of every robot at every stored frame, and the world pose of
  // every pose slot at every frame (frame, robot, slot; R row by row, then
  // p), then both in fixed point.
  std::vector<std::vector<float>> centers(team->size());
  float max_abs = 1e-3f;
  for (std::size_t i = 0; i < team->size(); ++i) {
    const std::size_t dof = static_cast<std::size_t>(paths[i].dimension());
    std::vector<float> states;
    states.reserve(frames.size() * dof);
    for (std::size_t t : frames) {
      const float* q = paths[i].StateAt(t);  // padded past its end
      states.insert(states.end(), q, q + dof);
    }
    centers[i] = WorldSphereCenters(team->model(i), team->mount(i), states);
    for (float v : centers[i]) max_abs = std::max(max_abs, std::fabs(v));
  }
  std::vector<LinkPose> X_WB(team->size());  // the mounts, in double precision
  for (std::size_t i = 0; i < team->size(); ++i) {
    X_WB[i] = LinkPose::FromFloat(team->mount(i).X_WB());
  }
  std::vector<LinkPose> X_WL;  // frame-major, as stored
  X_WL.reserve(frames.size() * meshes.slots);
  for (std::size_t t : frames) {
    for (std::size_t i = 0; i < team->size(); ++i) {
      if (meshes.slot_links[i].empty()) continue;
      const RobotModel& model = team->model(i);
      const std::vector<LinkPose> X_BL = model.LinkPoses(
          absl::MakeConstSpan(paths[i].StateAt(t), static_cast<std::size_t>(model.dof())));
      for (int link : meshes.slot_links[i]) {
        X_WL.push_back(X_WB[i] * X_BL[link]);
        for (double p : X_WL.back().p) max_abs = std::max(max_abs, float(std::fabs(p)));
      }
    }
  }
  const double scale = double(max_abs) / kFixedPointMax;
  std::string fixed;
  fixed.reserve(frames.size() * total_spheres * 3 * 2);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (std::size_t i = 0; i < team->size(); ++i) {
      const std::size_t n = team->model(i).num_spheres() * 3;
      const float* c = centers[i].data() + f * n;
      for (std::size_t k = 0; k < n; ++k) AppendFixed(c[k] / scale, &fixed);
    }
  }
  std::string poses;
  poses.reserve(X_WL.size() * 12 * 2);
  for (const LinkPose& X : X_WL) {
    for (const auto& row : X.R) {
      for (double r : row) AppendFixed(r * kFixedPointMax, &poses);  // |r| <= 1
    }
    for (double p : X.p) AppendFixed(p / scale, &poses);
  }

  std::vector<std::string> robots;
  for (std::size_t i = 0; i < team->size(); ++i) {
    const RobotModel& model = team->model(i);
    const float* radius = model.layout().sphere_radius;
    std::vector<std::string> radii;
    for (std::size_t s = 0; s < model.num_spheres(); ++s) radii.push_back(Num(radius[s]));
    std::vector<std::string> parts;
    for (const PageMeshes::Part& p : meshes.parts[i]) {
      parts.push_back(absl::StrCat("[", p.mesh, ",", p.slot, ",", PoseJson(p.X_LM), "]"));
    }
    robots.push_back(absl::StrCat(
        "{\"name\":", JsonString(model.name()), ",\"color\":\"",
        kRobotColors[i % (sizeof kRobotColors / sizeof *kRobotColors)], "\",\"radii\":[",
        absl::StrJoin(radii, ","), "],\"slots\":", meshes.slot_links[i].size(),
        ",\"parts\":[", absl::StrJoin(parts, ","), "]}"));
  }
  std::vector<std::string> mesh_json;
  for (const TriangleMesh& m : meshes.meshes) mesh_json.push_back(MeshJson(m));
  std::string conflict_json = "null";
  if (conflict->has_value()) {
    const Conflict& c = **conflict;
    const std::size_t frame =
        std::lower_bound(frames.begin(), frames.end(), c.t) - frames.begin();
    conflict_json = absl::StrCat("{\"t\":", c.t, ",\"robot_i\":", c.robot_i,
                                 ",\"robot_j\":", c.robot_j, ",\"frame\":", frame,
                                 ",\"contacts\":", ContactsJson(*team, centers, frame, c), "}");
  }
  std::string data = absl::StrCat(
      "{\"title\":", JsonString(options.title),
      ",\"description\":", JsonString(options.description),
      ",\"valid\":", *valid ? "true" : "false", ",\"timesteps\":[", absl::StrJoin(frames, ","),
      "],\"robots\":[", absl::StrJoin(robots, ","),
      "],\"obstacles\":", ObstaclesJson(team->world()), ",\"conflict\":", conflict_json,
      ",\"scale\":", absl::StrFormat("%.9g", scale), ",\"centers\":\"", absl::Base64Escape(fixed),
      "\",\"meshes\":[", absl::StrJoin(mesh_json, ","),
      "],\"rotationScale\":", absl::StrFormat("%.9g", 1 / kFixedPointMax), ",\"poses\":\"",
      absl::Base64Escape(poses), "\",\"meshNote\":", JsonString(mesh_note), "}");
  // Inside <script>, "</" could end the element: JSON allows "\/" for "/".
  data = absl::StrReplaceAll(data, {{"</", "<\\/"}});
  // The title goes into <title> as text.
  const std::string title =
      absl::StrReplaceAll(options.title, {{"&", "&amp;"}, {"<", "&lt;"}, {">", "&gt;"}});
  return absl::StrReplaceAll(viewer_internal::kPageTemplate,
                             {{"@@VAMRMP_TITLE@@", title},
                              {"@@VAMRMP_DATA@@", data},
                              {"@@VAMRMP_THREE@@", viewer_internal::kThreeJs}});
}

absl::Status WriteSolutionPage(const std::string& file, const std::shared_ptr<const Team>& team,
                               const PathSet& paths, const SolutionPageOptions& options) {
  absl::StatusOr<std::string> html = SolutionPageHtml(team, paths, options);
  if (!html.ok()) return html.status();
  return WriteWholeFile(file, *html);
}

}  // namespace vamrmp
