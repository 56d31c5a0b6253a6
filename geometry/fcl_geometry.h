// Our shapes, poses and meshes as FCL 0.7 objects, for the FCL baseline.
//
//   auto post = MakeFclObject(Cylinder{{0.45f, 0.45f, 0}, {0.45f, 0.45f, 1.8f}, 0.025f}).value();
//   auto link = MakeFclObject(MakeFclMesh(LoadMesh("link3.stl").value()).value(), X_WL);
//   if (FclCollide(*link, *post)) { ... }
//
// Many obstacles: put them in an FclObstacleSet (a DynamicAABBTree broad
// phase; see below) and ask it about each link, instead of pairing the link
// with every obstacle.
//
// Eigen alignment: Debian builds FCL for baseline x86-64, where Eigen aligns
// fixed-size objects such as Transform3d to 16 bytes; a TU built with AVX
// flags aligns them to 32 and may use aligned 32-byte loads on FCL's objects,
// which crashes. So this header refuses AVX TUs (never `simd = True` here or
// in a target that includes it), and its API passes our Pose/Vector3/shapes;
// the only Eigen type in a signature is ToFclTransform's result.
//
// FCL meshes are surfaces, not solids: a shape wholly inside a BVHModel
// touches no triangle and is NOT reported as colliding (tested). For link
// meshes against the cage's long posts and rails, and for links that move in
// small steps, the surface is crossed before anything can be wholly inside;
// this is also how the paper's FCL baseline behaves.
//
// Frames: an FCL cylinder or capsule is centred at its frame origin, along
// the frame's z axis; our Cylinder/Capsule hold the axis end points instead.
// SegmentFrame gives the frame; MakeFclObject applies it.
#ifndef VAMRMP_GEOMETRY_FCL_GEOMETRY_H_
#define VAMRMP_GEOMETRY_FCL_GEOMETRY_H_

#if defined(__AVX__)
#error "fcl_geometry.h: FCL-facing code must be built without ISA flags (Eigen alignment trap)"
#endif

#include <memory>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "fcl/broadphase/broadphase_dynamic_AABB_tree.h"
#include "fcl/geometry/bvh/BVH_model.h"
#include "fcl/math/bv/OBBRSS.h"
#include "fcl/narrowphase/collision_object.h"
#include "geometry/pose.h"
#include "geometry/shapes.h"
#include "geometry/triangle_mesh.h"

namespace vamrmp {

using FclMesh = fcl::BVHModel<fcl::OBBRSSd>;

// X_WC: origin at the midpoint of p0-p1, z along p1 - p0, x and y completing
// a right-handed frame (x is the unit axis least aligned with z, made
// orthogonal: deterministic, and well conditioned for any direction).
struct SegmentFrame {
  Pose X_WC;
  float length = 0;  // |p1 - p0|
};

// kInvalidArgument if p0 == p1 (no axis) or a coordinate is not finite.
absl::StatusOr<SegmentFrame> MakeSegmentFrame(const Vector3& p0, const Vector3& p1);

// The same rigid transform in double (FCL's p_AQ = X_AB * p_BQ convention is
// ours). The float rotation is used as is: its non-orthonormality (~1e-7)
// moves points by far less than any tolerance here.
fcl::Transform3d ToFclTransform(const Pose& X_AB);

// A BVH (OBBRSS, FCL's default for meshes) over the mesh, in the mesh's
// frame. kInvalidArgument if a vertex is not finite, an index is out of
// range, or there is no triangle.
absl::StatusOr<std::shared_ptr<FclMesh>> MakeFclMesh(const TriangleMesh& mesh);

// A collision object at X_WG (its AABB computed). `geometry` must not be null.
std::unique_ptr<fcl::CollisionObjectd> MakeFclObject(
    std::shared_ptr<fcl::CollisionGeometryd> geometry, const Pose& X_WG);

// Shapes as objects in the frame they are expressed in: fcl::Sphered at the
// centre, fcl::Cylinderd / fcl::Capsuled on SegmentFrame (a capsule with
// p0 == p1 becomes a sphere), fcl::Boxd (full side lengths) at X_WC.
// kInvalidArgument if Validate(shape) fails.
absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Sphere& sphere);
absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Cylinder& cylinder);
absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Capsule& capsule);
absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> MakeFclObject(const Cuboid& cuboid);

// Moves `object` (e.g. a link mesh, per state) and refreshes its AABB, which
// FCL's broad phase reads and setTransform alone leaves stale.
void SetFclPose(const Pose& X_WG, fcl::CollisionObjectd& object);

// Whether the two objects touch or overlap (one contact requested, no
// contact data: FCL's cheapest yes/no query).
bool FclCollide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b);

// Static obstacles behind a dynamic AABB tree: a query object is tested
// narrow-phase only against the obstacles whose AABBs overlap its AABB, and
// the search stops at the first collision. Build once per scenario:
//
//   FclObstacleSet env;
//   for (const Cylinder& c : cage) env.Add(c).IgnoreError();  // or check
//   env.Finalize();
//   SetFclPose(X_WL, *link);   // per state, per link
//   if (env.Collides(*link)) { ... }
//
// Not thread-safe for Add/Finalize; Collides is const and FCL's tree
// traversal keeps no state, but concurrent use is untested.
class FclObstacleSet {
 public:
  FclObstacleSet();
  ~FclObstacleSet();
  FclObstacleSet(const FclObstacleSet&) = delete;
  FclObstacleSet& operator=(const FclObstacleSet&) = delete;

  // kInvalidArgument as MakeFclObject; FailedPrecondition after Finalize.
  absl::Status Add(const Sphere& sphere);
  absl::Status Add(const Cylinder& cylinder);
  absl::Status Add(const Capsule& capsule);
  absl::Status Add(const Cuboid& cuboid);
  absl::Status Add(std::shared_ptr<FclMesh> mesh, const Pose& X_WM);

  // Builds the tree. Call once, after the last Add and before Collides.
  void Finalize();

  // Whether `query` (pose and AABB current: see SetFclPose) collides with
  // any obstacle. Aborts if Finalize was not called (a programming error).
  bool Collides(const fcl::CollisionObjectd& query) const;

  int size() const { return static_cast<int>(objects_.size()); }

 private:
  absl::Status AddObject(absl::StatusOr<std::unique_ptr<fcl::CollisionObjectd>> object);

  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
  bool finalized_ = false;
};

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_FCL_GEOMETRY_H_
