#include "geometry/mesh_loader.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/str_format.h"
#include "assimp/Importer.hpp"
#include "assimp/config.h"
#include "assimp/postprocess.h"
#include "assimp/scene.h"

namespace vamrmp {
namespace {

// Row-major 3x4 affine map in double (Assimp's matrices are float).
struct Affine {
  double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};

  Point3d operator*(const Point3d& p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
            m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
            m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
  }
  friend Affine operator*(const Affine& a, const Affine& b) {
    Affine c;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) {
        c.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] +
                    (j == 3 ? a.m[i][3] : 0.0);
      }
    }
    return c;
  }
  double Determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
};

Affine FromAssimp(const aiMatrix4x4& a) {
  const float* rows[3] = {a[0], a[1], a[2]};
  Affine m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) m.m[i][j] = rows[i][j];
  }
  return m;
}

// Appends the triangles of `node` and its children, each mesh mapped by
// X_FN (file frame <- node frame) and then by the scale.
class Collector {
 public:
  Collector(const aiScene& scene, const Affine& scale) : scene_(scene), scale_(scale) {}

  void Visit(const aiNode& node, const Affine& X_FP) {
    const Affine X_FN = X_FP * FromAssimp(node.mTransformation);
    const Affine X = scale_ * X_FN;
    // A mirroring map turns counter-clockwise into clockwise: swap two
    // corners so the triangles still face outward.
    const bool mirrored = X.Determinant() < 0;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[k]];
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // a point or a line
        std::array<Point3d, 3> p;
        for (int c = 0; c < 3; ++c) {
          const aiVector3D& a = mesh.mVertices[face.mIndices[c]];
          p[c] = X * Point3d{a.x, a.y, a.z};
          if (!std::isfinite(p[c].x) || !std::isfinite(p[c].y) || !std::isfinite(p[c].z)) {
            if (!non_finite_) non_finite_ = p[c];
          }
        }
        if (non_finite_) continue;  // the load fails; NaN must not reach the map
        if (p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) continue;  // no area
        std::array<int, 3> t = {Id(p[0]), Id(p[1]), Id(p[2])};
        if (mirrored) std::swap(t[1], t[2]);
        out_.triangles.push_back(t);
      }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) Visit(*node.mChildren[c], X_FN);
  }

  TriangleMesh Take() { return std::move(out_); }
  // The first vertex found that is not finite, if any.
  const std::optional<Point3d>& non_finite() const { return non_finite_; }

 private:
  // The index of the vertex at p, added at first use (so every vertex
  // belongs to a triangle).
  int Id(const Point3d& p) {
    const auto [it, inserted] =
        ids_.try_emplace({p.x, p.y, p.z}, static_cast<int>(out_.vertices.size()));
    if (inserted) out_.vertices.push_back(p);
    return it->second;
  }

  const aiScene& scene_;
  const Affine scale_;
  // Exact coordinates -> vertex index: merges only exactly equal corners
  // (-0.0 and 0.0 are equal, as they are for every other purpose).
  std::map<std::array<double, 3>, int> ids_;
  TriangleMesh out_;
  std::optional<Point3d> non_finite_;
};

}  // namespace

absl::StatusOr<TriangleMesh> LoadMesh(const std::string& path, const Point3d& scale) {
  if (path.empty()) return absl::InvalidArgumentError("LoadMesh: the mesh file path is empty");
  for (const double s : {scale.x, scale.y, scale.z}) {
    if (!std::isfinite(s) || s == 0) {
      return absl::InvalidArgumentError(
          absl::StrFormat("LoadMesh: mesh file '%s': scale (%g, %g, %g) must be finite and "
                          "non-zero",
                          path, scale.x, scale.y, scale.z));
    }
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    return absl::NotFoundError(absl::StrFormat(
        "LoadMesh: mesh file '%s' %s", path,
        std::filesystem::exists(path, error) ? "is not a regular file" : "does not exist"));
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 ||
      scene->mRootNode == nullptr) {
    const std::string reason = importer.GetErrorString();
    return absl::InvalidArgumentError(
        absl::StrFormat("LoadMesh: cannot read mesh file '%s': %s", path,
                        reason.empty() ? "the file holds no complete scene" : reason));
  }
  Affine S;
  S.m[0][0] = scale.x;
  S.m[1][1] = scale.y;
  S.m[2][2] = scale.z;
  Collector collector(*scene, S);
  collector.Visit(*scene->mRootNode, Affine());
  if (const std::optional<Point3d>& p = collector.non_finite()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("LoadMesh: mesh file '%s' has a vertex that is not finite: (%g, %g, %g)",
                        path, p->x, p->y, p->z));
  }
  TriangleMesh mesh = collector.Take();
  if (mesh.triangles.empty()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("LoadMesh: mesh file '%s' holds no triangle", path));
  }
  return mesh;
}

}  // namespace vamrmp
