#include "primitives/baselines/fcl_robot.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "fcl/geometry/shape/sphere.h"
#include "geometry/mesh_loader.h"

namespace vamrmp {

fcl::Transform3d ToFclTransform(const LinkPose& X_AB) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) X.linear()(i, j) = X_AB.R[i][j];
    X.translation()(i) = X_AB.p[i];
  }
  return X;
}

FclRobot::FclRobot(const RobotModel& model, const Pose& X_WB)
    : model_(model), X_WB_(LinkPose::FromFloat(X_WB)) {}

absl::StatusOr<FclRobot> FclRobot::Create(const RobotModel& model, const Pose& X_WB) {
  FclRobot r(model, X_WB);
  const RobotDescription& d = model.description();
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries;
  for (const LinkInfo& link : d.links) r.uses_meshes_ |= !link.meshes.empty();
  if (r.uses_meshes_) {
    std::map<std::tuple<std::string, double, double, double>, std::shared_ptr<FclMesh>> loaded;
    for (std::size_t l = 0; l < d.links.size(); ++l) {
      for (const CollisionMesh& m : d.links[l].meshes) {
        std::shared_ptr<FclMesh>& bvh = loaded[{m.path, m.scale[0], m.scale[1], m.scale[2]}];
        if (bvh == nullptr) {
          const std::string where = absl::StrFormat("%s, link '%s'", d.name, d.links[l].name);
          absl::StatusOr<TriangleMesh> mesh =
              LoadMesh(m.path, {m.scale[0], m.scale[1], m.scale[2]});
          if (!mesh.ok()) {
            return absl::Status(mesh.status().code(),
                                absl::StrCat(where, ": ", mesh.status().message()));
          }
          absl::StatusOr<std::shared_ptr<FclMesh>> made = MakeFclMesh(*mesh);
          if (!made.ok()) {
            return absl::Status(made.status().code(),
                                absl::StrFormat("%s, mesh file '%s': %s", where, m.path,
                                                made.status().message()));
          }
          bvh = *std::move(made);
        }
        r.parts_.push_back({static_cast<int>(l), m.X_LM});
        geometries.push_back(bvh);
      }
    }
  } else {
    for (const LinkSphere& s : d.spheres) {
      Part part{s.frame, LinkPose()};
      part.X_LG.p[0] = s.p_F.x;
      part.X_LG.p[1] = s.p_F.y;
      part.X_LG.p[2] = s.p_F.z;
      r.parts_.push_back(part);
      geometries.push_back(std::make_shared<fcl::Sphered>(s.radius));
    }
  }
  r.geometries_ = std::move(geometries);
  for (const auto& g : r.geometries_) r.objects_.push_back(MakeFclObject(g, Pose::Identity()));
  // The sphere model's self-collision group pairs, as link pairs.
  std::set<std::pair<int, int>> links;
  for (const auto& [a, b] : d.self_collision_pairs) {
    const int la = d.groups[a].frame, lb = d.groups[b].frame;
    if (la != lb) links.insert({std::min(la, lb), std::max(la, lb)});
  }
  for (std::size_t a = 0; a < r.parts_.size(); ++a) {
    for (std::size_t b = a + 1; b < r.parts_.size(); ++b) {
      const int la = r.parts_[a].link, lb = r.parts_[b].link;
      if (links.count({std::min(la, lb), std::max(la, lb)}) != 0) {
        r.self_pairs_.push_back({static_cast<int>(a), static_cast<int>(b)});
      }
    }
  }
  return r;
}

FclRobot FclRobot::WithMount(const Pose& X_WB) const {
  FclRobot r(model_, X_WB);
  r.uses_meshes_ = uses_meshes_;
  r.parts_ = parts_;
  r.self_pairs_ = self_pairs_;
  r.geometries_ = geometries_;
  for (const auto& g : r.geometries_) r.objects_.push_back(MakeFclObject(g, Pose::Identity()));
  return r;
}

void FclRobot::Place(absl::Span<const float> q) {
  const std::vector<LinkPose> X_BL = model_.LinkPoses(q);
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    objects_[k]->setTransform(ToFclTransform(X_WB_ * X_BL[parts_[k].link] * parts_[k].X_LG));
    objects_[k]->computeAABB();
    if (k == 0) {
      bound_ = objects_[k]->getAABB();
    } else {
      bound_ += objects_[k]->getAABB();
    }
  }
}

bool FclRobot::SelfCollides() const {
  for (const auto& [a, b] : self_pairs_) {
    if (objects_[a]->getAABB().overlap(objects_[b]->getAABB()) &&
        FclCollide(*objects_[a], *objects_[b])) {
      return true;
    }
  }
  return false;
}

bool FclRobot::Collides(const FclObstacleSet& obstacles) const {
  if (obstacles.size() == 0) return false;
  for (const auto& object : objects_) {
    if (obstacles.Collides(*object)) return true;
  }
  return false;
}

bool FclRobot::Collides(const FclRobot& other) const {
  if (!bound_.overlap(other.bound_)) return false;
  for (const auto& a : objects_) {
    if (!a->getAABB().overlap(other.bound_)) continue;
    for (const auto& b : other.objects_) {
      if (a->getAABB().overlap(b->getAABB()) && FclCollide(*a, *b)) return true;
    }
  }
  return false;
}

}  // namespace vamrmp
