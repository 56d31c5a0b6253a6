#include "geometry/fcl_geometry.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "absl/strings/str_format.h"
#include "fcl/broadphase/default_broadphase_callbacks.h"
#include "fcl/geometry/shape/box.h"
#include "fcl/geometry/shape/capsule.h"
#include "fcl/geometry/shape/cylinder.h"
#include "fcl/geometry/shape/sphere.h"
#include "fcl/narrowphase/collision.h"

namespace vamrmp {
namespace {

bool Finite(const Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::unique_ptr<fcl::CollisionObjectd> Placed(std::shared_ptr<fcl::CollisionGeometryd> geometry,
                                              const Pose& X_WG) {
  return std::make_unique<fcl::CollisionObjectd>(std::move(geometry), ToFclTransform(X_WG));
}

}  // namespace

absl::StatusOr<SegmentFrame> MakeSegmentFrame(const Vector3& p0, const Vector3& p1) {
  if (!Finite(p0) || !Finite(p1)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("MakeSegmentFrame: end points must be finite, got (%g, %g, %g), "
                        "(%g, %g, %g)",
                        p0.x, p0.y, p0.z, p1.x, p1.y, p1.z));
  }
  // In double, so a long thin axis still gets an orthonormal frame to float
  // precision.
  const double ax = double{p1.x} - p0.x, ay = double{p1.y} - p0.y, az = double{p1.z} - p0.z;
  const double length = std::sqrt(ax * ax + ay * ay + az * az);
  if (!(length > 0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "MakeSegmentFrame: p0 == p1 == (%g, %g, %g) gives no axis", p0.x, p0.y, p0.z));
  }
  const double z[3] = {ax / length, ay / length, az / length};
  // Seed x with the world axis least aligned with z, then Gram-Schmidt.
  int seed = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(z[i]) < std::abs(z[seed])) seed = i;
  }
  double x[3] = {0, 0, 0};
  x[seed] = 1;
  const double dot = x[0] * z[0] + x[1] * z[1] + x[2] * z[2];
  for (int i = 0; i < 3; ++i) x[i] -= dot * z[i];
  const double x_len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (double& xi : x) xi /= x_len;
  const double y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2],
                       z[0] * x[1] - z[1] * x[0]};
  Rotation3 R_WC;
  for (int i = 0; i < 3; ++i) {
    R_WC.r[i][0] = static_cast<float>(x[i]);
    R_WC.r[i][1] = static_cast<float>(y[i]);
    R_WC.r[i][2] = static_cast<float>(z[i]);
  }
  const Vector3 p_WC = {static_cast<float>(0.5 * (double{p0.x} + p1.x)),
                        static_cast<float>(0.5 * (double{p0.y} + p1.y)),
                        static_cast<float>(0.5 * (double{p0.z} + p1.z))};
  return SegmentFrame{Pose(R_WC, p_WC), static_cast<float>(length)};
}

fcl::Transform3d ToFclTransform(const Pose& X_AB) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) X.linear()(i, j) = X_AB.rotation().r[i][j];
  }
  const Vector3& p = X_AB.translation();
  X.translation() = fcl::Vector3d(p.x, p.y, p.z);
  return X;
}

absl::StatusOr<std::shared_ptr<FclMesh>> MakeFclMesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) {
    return absl::InvalidArgumentError("MakeFclMesh: the mesh has no triangles");
  }
  std::vector<fcl::Vector3d> vertices;
  vertices.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Point3d& v = mesh.vertices[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("MakeFclMesh: vertex %d is not finite: (%g, %g, %g)", i, v.x, v.y, v.z));
    }
    vertices.emplace_back(v.x, v.y, v.z);
  }
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& [a, b, c] = mesh.triangles[t];
    if (a < 0 || a >= n || b < 0 || b >= n || c < 0 || c >= n) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "MakeFclMesh: triangle %d (%d, %d, %d) indexes outside [0, %d)", t, a, b, c, n));
    }
    triangles.emplace_back(a, b, c);
  }
  auto model = std::make_shared<FclMesh>();
  // FCL returns BVH_OK (0) or a negative error code.
  if (model->beginModel(static_cast<int>(triangles.size()), n) != fcl::BVH_OK ||
      model->addSubModel(vertices, triangles) != fcl::BVH_OK || model->endModel() != fcl::BVH_OK) {
    return absl::InternalError("MakeFclMesh: FCL rejected the mesh");
  }
  return model;
}

std::unique_ptr<fcl::CollisionObjectd> MakeFclObject(
    std::shared_ptr<fcl::CollisionGeometryd> geometry, const Pose& X_WG) {
  if (geometry == nullptr) {
    std::fprintf(stderr, "MakeFclObject: null geometry\n");
    std::abort();
  }
  return Placed(std::move(geometry), X_WG);
}

absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Sphere& sphere) {
  if (absl::Status s = Validate(sphere); !s.ok()) return s;
  return Placed(std::make_shared<fcl::Sphered>(sphere.radius),
                Pose::FromTranslation(sphere.center));
}

absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Cylinder& cylinder) {
  if (absl::Status s = Validate(cylinder); !s.ok()) return s;
  absl::StatusOr<SegmentFrame> frame = MakeSegmentFrame(cylinder.p0, cylinder.p1);
  if (!frame.ok()) return frame.status();
  return Placed(std::make_shared<fcl::Cylinderd>(cylinder.radius, frame->length), frame->X_WC);
}

absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Capsule& capsule) {
  if (absl::Status s = Validate(capsule); !s.ok()) return s;
  if (capsule.p0 == capsule.p1) return MakeFclObject(Sphere{capsule.p0, capsule.radius});
  absl::StatusOr<SegmentFrame> frame = MakeSegmentFrame(capsule.p0, capsule.p1);
  if (!frame.ok()) return frame.status();
  return Placed(std::make_shared<fcl::Capsuled>(capsule.radius, frame->length), frame->X_WC);
}

absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Cuboid& cuboid) {
  if (absl::Status s = Validate(cuboid); !s.ok()) return s;
  const Vector3& h = cuboid.half_extents;
  return Placed(std::make_shared<fcl::Boxd>(2.0 * h.x, 2.0 * h.y, 2.0 * h.z), cuboid.X_WC);
}

void SetFclPose(const Pose& X_WG, fcl::CollisionObjectd& object) {
  object.setTransform(ToFclTransform(X_WG));
  object.computeAABB();
}

bool FclCollide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  // Defaults: one contact, no contact points, no cost sources.
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

FclObstacleSet::FclObstacleSet()
    : manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()) {}

FclObstacleSet::~FclObstacleSet() = default;

absl::Status FclObstacleSet::AddObject(
    absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> object) {
  if (finalized_) {
    return absl::FailedPreconditionError("FclObstacleSet: Add after Finalize");
  }
  if (!object.ok()) return object.status();
  objects_.push_back(*std::move(object));
  return absl::OkStatus();
}

absl::Status FclObstacleSet::Add(const Sphere& sphere) { return AddObject(MakeFclObject(sphere)); }
absl::Status FclObstacleSet::Add(const Cylinder& cylinder) {
  return AddObject(MakeFclObject(cylinder));
}
absl::Status FclObstacleSet::Add(const Capsule& capsule) {
  return AddObject(MakeFclObject(capsule));
}
absl::Status FclObstacleSet::Add(const Cuboid& cuboid) { return AddObject(MakeFclObject(cuboid)); }
absl::Status FclObstacleSet::Add(std::shared_ptr<FclMesh> mesh, const Pose& X_WM) {
  if (mesh == nullptr) return absl::InvalidArgumentError("FclObstacleSet: null mesh");
  return AddObject(MakeFclObject(std::move(mesh), X_WM));
}

void FclObstacleSet::Finalize() {
  if (finalized_) return;
  std::vector<fcl::CollisionObjectd*> pointers;
  pointers.reserve(objects_.size());
  for (const auto& object : objects_) pointers.push_back(object.get());
  manager_->registerObjects(pointers);
  manager_->setup();
  finalized_ = true;
}

bool FclObstacleSet::Collides(const fcl::CollisionObjectd& query) const {
  if (!finalized_) {
    std::fprintf(stderr, "FclObstacleSet::Collides before Finalize\n");
    std::abort();
  }
  // DefaultCollisionFunction stops the traversal at the first collision
  // (one contact requested). FCL's signature takes a non-const query it
  // only reads (its AABB and transform), hence the cast.
  fcl::DefaultCollisionData<double> data;
  manager_->collide(const_cast<fcl::CollisionObjectd*>(&query), &data,
                    fcl::DefaultCollisionFunction<double>);
  return data.result.isCollision();
}

}  // namespace vamrmp
