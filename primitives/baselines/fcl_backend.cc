#include "primitives/baselines/fcl_backend.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "fcl/geometry/shape/sphere.h"
#include "fcl/math/bv/AABB.h"
#include "primitives/baselines/fcl_geometry.h"
#include "primitives/baselines/sequential_scan.h"
#include "primitives/baselines/sphere_hull_mesh.h"

namespace vamrmp {
namespace {

struct Frame {
  double R[3][3];
  double p[3];
};

Frame Compose(const Frame& A, const Frame& B) {
  Frame C;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      C.R[i][j] = A.R[i][0] * B.R[0][j] + A.R[i][1] * B.R[1][j] + A.R[i][2] * B.R[2][j];
    }
    C.p[i] = A.R[i][0] * B.p[0] + A.R[i][1] * B.p[1] + A.R[i][2] * B.p[2] + A.p[i];
  }
  return C;
}

Frame ToFrame(const LinkPose& X) {
  Frame F;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) F.R[i][j] = X.R[i][j];
    F.p[i] = X.p[i];
  }
  return F;
}

Frame ToFrame(const Pose& X) {
  Frame F;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) F.R[i][j] = X.rotation().r[i][j];
  }
  F.p[0] = X.translation().x;
  F.p[1] = X.translation().y;
  F.p[2] = X.translation().z;
  return F;
}

fcl::Transform3d ToTransform(const Frame& F) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) T.linear()(i, j) = F.R[i][j];
    T.translation()(i) = F.p[i];
  }
  return T;
}

[[noreturn]] void Die(const std::string& what) {
  std::fprintf(stderr, "fcl backend: %s\n", what.c_str());
  std::abort();
}

class FclBackend final : public SequentialScanBackend {
 public:
  FclBackend(std::shared_ptr<const Team> team, int resolution)
      : SequentialScanBackend(std::move(team)) {
    const Team& t = this->team();
    for (const Sphere& s : t.world().spheres()) Check(obstacles_.Add(s));
    for (const Capsule& c : t.world().capsules()) Check(obstacles_.Add(c));
    for (const Cylinder& c : t.world().cylinders()) Check(obstacles_.Add(c));
    for (const Cuboid& c : t.world().cuboids()) Check(obstacles_.Add(c));
    obstacles_.Finalize();
    std::map<std::string, std::vector<std::shared_ptr<fcl::CollisionGeometryd>>> meshes;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const RobotModel& m = t.model(i);
      const RobotDescription& d = m.description();
      Robot r;
      r.kind = m.kind();
      r.X_WB = ToFrame(t.mount(i).X_WB());
      auto& geoms = meshes[d.name];
      if (geoms.empty()) {
        for (const SphereGroup& g : d.groups) {
          if (m.kind() == RobotKind::kArm) {
            // One closed polyhedron per sphere, with its samples ON the
            // sphere (SphereHullMesh puts them at (r + margin) /
            // cos(theta_max); shrink r to match), all of a link in one mesh:
            // the sphere model itself as triangles, so sphere-valid states
            // rarely collide as meshes. (The hull of a whole link's spheres
            // fills the gaps of sphere models that spread a link's spheres,
            // as VAMP's does: 10% of random states then change label.)
            const double shrink = SphereHullCosThetaMax(resolution);
            absl::StatusOr<TriangleMesh> mesh = TriangleMesh();
            for (uint32_t k = g.begin; k < g.end; ++k) {
              const float r = static_cast<float>(d.spheres[k].radius * shrink) - 1e-6f;
              const Sphere one[1] = {{d.spheres[k].p_F, r}};
              absl::StatusOr<TriangleMesh> part = SphereHullMesh(one, resolution);
              if (!part.ok()) Die(std::string(part.status().message()));
              const int base = static_cast<int>(mesh->vertices.size());
              mesh->vertices.insert(mesh->vertices.end(), part->vertices.begin(),
                                    part->vertices.end());
              for (const auto& t : part->triangles) {
                mesh->triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
              }
            }
            absl::StatusOr<std::shared_ptr<FclMesh>> bvh = MakeFclMesh(*mesh);
            if (!bvh.ok()) Die(std::string(bvh.status().message()));
            geoms.push_back(*bvh);
          } else {
            geoms.push_back(std::make_shared<fcl::Sphered>(d.spheres[g.begin].radius));
          }
        }
      }
      for (std::size_t g = 0; g < d.groups.size(); ++g) {
        r.links.push_back(MakeFclObject(geoms[g], Pose::Identity()));
        r.link_frame.push_back(d.groups[g].frame);
      }
      r.self_pairs = d.self_collision_pairs;
      robots_.push_back(std::move(r));
    }
  }

  std::string name() const override { return "fcl"; }

 private:
  struct Robot {
    RobotKind kind;
    Frame X_WB;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> links;
    std::vector<int> link_frame;
    std::vector<std::pair<uint32_t, uint32_t>> self_pairs;
    fcl::AABBd bound;  // of all links at the current state
    const float* q = nullptr;  // the current state
    bool placed = false;       // links are at q
  };

  static void Check(const absl::Status& s) {
    if (!s.ok()) Die(std::string(s.message()));
  }

  // Links are placed lazily, when a check first needs them.
  void SetState(std::size_t i, const float* q) override {
    robots_[i].q = q;
    robots_[i].placed = false;
  }
  const Robot& Placed(std::size_t i) {
    Robot& r = robots_[i];
    if (!r.placed) PlaceRobot(i, r.q);
    return r;
  }

  // Places robot i's links at configuration q (and its overall AABB).
  void PlaceRobot(std::size_t i, const float* q) {
    Robot& r = robots_[i];
    r.placed = true;
    if (r.kind == RobotKind::kArm) {
      const std::vector<LinkPose> X_BL =
          team().model(i).LinkPoses(absl::MakeConstSpan(q, team().model(i).dof()));
      for (std::size_t g = 0; g < r.links.size(); ++g) {
        r.links[g]->setTransform(ToTransform(Compose(r.X_WB, ToFrame(X_BL[r.link_frame[g]]))));
        r.links[g]->computeAABB();
      }
    } else {
      Frame X = r.X_WB;
      const double p_B[3] = {q[0], q[1], r.kind == RobotKind::kFlyingSphere ? q[2] : 0.0};
      for (int k = 0; k < 3; ++k) {
        X.p[k] = r.X_WB.R[k][0] * p_B[0] + r.X_WB.R[k][1] * p_B[1] + r.X_WB.R[k][2] * p_B[2] +
                 r.X_WB.p[k];
      }
      r.links[0]->setTransform(ToTransform(X));
      r.links[0]->computeAABB();
    }
    r.bound = r.links[0]->getAABB();
    for (std::size_t g = 1; g < r.links.size(); ++g) r.bound += r.links[g]->getAABB();
  }

  bool EnvironmentOrSelf(std::size_t i) override {
    const Robot& r = Placed(i);
    for (const auto& [a, b] : r.self_pairs) {
      if (r.links[a]->getAABB().overlap(r.links[b]->getAABB()) &&
          FclCollide(*r.links[a], *r.links[b])) {
        return true;
      }
    }
    if (obstacles_.size() == 0) return false;
    for (const auto& link : r.links) {
      if (obstacles_.Collides(*link)) return true;
    }
    return false;
  }

  bool Pair(std::size_t i, std::size_t j) override {
    const Robot& a = Placed(i);
    const Robot& b = Placed(j);
    if (!a.bound.overlap(b.bound)) return false;
    for (const auto& la : a.links) {
      if (!la->getAABB().overlap(b.bound)) continue;
      for (const auto& lb : b.links) {
        if (la->getAABB().overlap(lb->getAABB()) && FclCollide(*la, *lb)) return true;
      }
    }
    return false;
  }

  FclObstacleSet obstacles_;
  std::vector<Robot> robots_;
};

}  // namespace

std::unique_ptr<ValidationBackend> MakeFclBackend(std::shared_ptr<const Team> team,
                                                  int mesh_resolution) {
  if (mesh_resolution < 0 || mesh_resolution > kMaxSphereHullResolution) {
    Die("mesh resolution " + std::to_string(mesh_resolution) + " is outside 0.." +
        std::to_string(kMaxSphereHullResolution));
  }
  return std::make_unique<FclBackend>(std::move(team), mesh_resolution);
}

}  // namespace vamrmp
