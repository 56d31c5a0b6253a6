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

// The Panda's modified-DH chain (docs/architecture.md), in double, giving the pose in
// the base frame of each frame the sphere table uses: DH link frames 0..7 and
// frame 8, the hand's orientation (frame 7 turned -pi/4 about z7) at o7.
constexpr int kPandaFrames = 9;
struct Dh {
  double a, d, alpha;
};
constexpr Dh kPandaDh[7] = {{0, 0.333, 0},          {0, 0, -M_PI / 2}, {0, 0.316, M_PI / 2},
                            {0.0825, 0, M_PI / 2}, {-0.0825, 0.384, -M_PI / 2},
                            {0, 0, M_PI / 2},      {0.088, 0, M_PI / 2}};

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

// Rot_x(alpha) * Trans_x(a) * Rot_z(q) * Trans_z(d).
Frame DhTransform(const Dh& dh, double q) {
  const double ca = std::cos(dh.alpha), sa = std::sin(dh.alpha);
  const double cq = std::cos(q), sq = std::sin(q);
  Frame T;
  const double R[3][3] = {{cq, -sq, 0}, {ca * sq, ca * cq, -sa}, {sa * sq, sa * cq, ca}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) T.R[i][j] = R[i][j];
  }
  T.p[0] = dh.a;
  T.p[1] = -sa * dh.d;
  T.p[2] = ca * dh.d;
  return T;
}

void PandaFrames(const float* q, std::array<Frame, kPandaFrames>* X_BF) {
  Frame X = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, 0}};
  (*X_BF)[0] = X;
  for (int i = 0; i < 7; ++i) {
    X = Compose(X, DhTransform(kPandaDh[i], q[i]));
    (*X_BF)[i + 1] = X;
  }
  const double c = std::cos(-M_PI / 4), s = std::sin(-M_PI / 4);
  const Frame hand = {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}, {0, 0, 0}};
  (*X_BF)[8] = Compose(X, hand);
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
          if (m.kind() == RobotKind::kPanda) {
            // Samples ON the spheres (SphereHullMesh puts them at
            // (r + margin) / cos(theta_max); shrink r to match), so the mesh
            // is the convex hull of points of the sphere model: it fills the
            // waists between a link's spheres, as a real link's mesh does, but
            // never pokes out of the spheres' hull. Sphere-valid states then
            // rarely collide as meshes merely by inflation.
            const double shrink = SphereHullCosThetaMax(resolution);
            std::vector<Sphere> spheres;
            for (uint32_t k = g.begin; k < g.end; ++k) {
              const float r = static_cast<float>(d.spheres[k].radius * shrink) - 1e-6f;
              spheres.push_back({d.spheres[k].p_F, r});
            }
            absl::StatusOr<TriangleMesh> mesh = SphereHullMesh(spheres, resolution);
            if (!mesh.ok()) Die(std::string(mesh.status().message()));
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
    if (r.kind == RobotKind::kPanda) {
      std::array<Frame, kPandaFrames> X_BF;
      PandaFrames(q, &X_BF);
      for (std::size_t g = 0; g < r.links.size(); ++g) {
        r.links[g]->setTransform(ToTransform(Compose(r.X_WB, X_BF[r.link_frame[g]])));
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
