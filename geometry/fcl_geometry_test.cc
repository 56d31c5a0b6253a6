#include "geometry/fcl_geometry.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/scene_layouts.h"
#include "gtest/gtest.h"
#include "geometry/mesh_checks.h"

namespace vamrmp {
namespace {

// Random cases closer than this to a contact are skipped: FCL's narrow
// phase (GJK/EPA for some pairs) has its own tolerances, and our float
// shapes round by ~1e-7.
constexpr double kClearance = 1e-3;

double Dot(const Vector3& a, const Vector3& b) {
  return double{a.x} * b.x + double{a.y} * b.y + double{a.z} * b.z;
}

// Distance from point q to the solid cylinder (0 inside), from its
// definition: axial overshoot beyond the caps and radial overshoot beyond
// the radius are orthogonal.
double PointCylinderDistance(const Vector3& q, const Cylinder& c) {
  const Vector3 axis = c.p1 - c.p0;
  const double length = std::sqrt(Dot(axis, axis));
  const Vector3 w = q - c.p0;
  const double t = Dot(w, axis) / length;
  const double rho = std::sqrt(std::max(0.0, Dot(w, w) - t * t));
  const double axial = t < 0 ? -t : (t > length ? t - length : 0);
  const double radial = std::max(0.0, rho - c.radius);
  return std::hypot(axial, radial);
}

Vector3 RandomVector(std::mt19937& rng, float lo, float hi) {
  std::uniform_real_distribution<float> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

TEST(FclGeometryTest, TransformMatchesPose) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> angle(-kPi, kPi);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose X_AB = Pose::FromRpy(angle(rng), angle(rng), angle(rng), RandomVector(rng, -2, 2));
    const fcl::Transform3d X = ToFclTransform(X_AB);
    const Vector3 p_BQ = RandomVector(rng, -1, 1);
    const Vector3 p_AQ = X_AB * p_BQ;
    const fcl::Vector3d q = X * fcl::Vector3d(p_BQ.x, p_BQ.y, p_BQ.z);
    EXPECT_NEAR(q.x(), p_AQ.x, 1e-6);
    EXPECT_NEAR(q.y(), p_AQ.y, 1e-6);
    EXPECT_NEAR(q.z(), p_AQ.z, 1e-6);
  }
}

TEST(FclGeometryTest, SegmentFrame) {
  std::mt19937 rng(2);
  const std::vector<std::pair<Vector3, Vector3>> cases = {
      {{0, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {0, 0, 0}},
      {{1, 2, 3}, {1, 2.5f, 3}},
      {{0, 0, 0}, {-1, 0, 0}},
      {RandomVector(rng, -1, 1), RandomVector(rng, -1, 1)}};
  for (const auto& [p0, p1] : cases) {
    const absl::StatusOr<SegmentFrame> frame = MakeSegmentFrame(p0, p1);
    ASSERT_TRUE(frame.ok()) << frame.status();
    const Vector3 axis = p1 - p0;
    EXPECT_NEAR(frame->length, std::sqrt(Dot(axis, axis)), 1e-6);
    // Local z spans the segment: the frame maps (0, 0, -L/2) and (0, 0, L/2)
    // to p0 and p1.
    const Vector3 q0 = frame->X_WC * Vector3{0, 0, -0.5f * frame->length};
    const Vector3 q1 = frame->X_WC * Vector3{0, 0, 0.5f * frame->length};
    EXPECT_NEAR(q0.x, p0.x, 1e-6);
    EXPECT_NEAR(q0.y, p0.y, 1e-6);
    EXPECT_NEAR(q0.z, p0.z, 1e-6);
    EXPECT_NEAR(q1.x, p1.x, 1e-6);
    EXPECT_NEAR(q1.y, p1.y, 1e-6);
    EXPECT_NEAR(q1.z, p1.z, 1e-6);
    // Proper rotation.
    const Rotation3& R = frame->X_WC.rotation();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(Dot(R.Column(i), R.Column(j)), i == j ? 1.0 : 0.0, 1e-6);
      }
    }
    EXPECT_NEAR(Dot(R.Column(0).Cross(R.Column(1)), R.Column(2)), 1.0, 1e-6);
  }
  EXPECT_EQ(MakeSegmentFrame({1, 2, 3}, {1, 2, 3}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MakeSegmentFrame({NAN, 2, 3}, {1, 2, 3}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// The cylinder conversion (frame, radius, length) against an independent
// sphere-cylinder distance, on random cases away from contact.
TEST(FclGeometryTest, SphereCylinderMatchesAnalyticDistance) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> radius(0.01f, 0.1f);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Cylinder cylinder{RandomVector(rng, -0.5f, 0.5f), RandomVector(rng, -0.5f, 0.5f),
                            radius(rng)};
    // Centred near the axis, so hits and misses are both common.
    const float along = std::uniform_real_distribution<float>(-0.2f, 1.2f)(rng);
    const Sphere sphere{
        cylinder.p0 + along * (cylinder.p1 - cylinder.p0) + RandomVector(rng, -0.15f, 0.15f),
        radius(rng)};
    const double gap = PointCylinderDistance(sphere.center, cylinder) - sphere.radius;
    if (std::abs(gap) < kClearance) continue;
    auto a = MakeFclObject(cylinder);
    auto b = MakeFclObject(sphere);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(FclCollide(**a, **b), gap < 0) << "trial " << trial << " gap " << gap;
    (gap < 0 ? hits : misses) += 1;
  }
  // Both outcomes exercised.
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 100);
}

// A link-like mesh: a box, whose distance to a point is known exactly, so
// every FCL answer below has an analytic reference.
constexpr double kHalf[3] = {0.05, 0.08, 0.12};

struct LinkMesh {
  TriangleMesh mesh;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

LinkMesh MakeLink(const Pose& X_WL) {
  LinkMesh link;
  link.mesh = BoxMesh({kHalf[0], kHalf[1], kHalf[2]});
  link.object = MakeFclObject(MakeFclMesh(link.mesh).value(), X_WL);
  return link;
}

// Distance from p (box frame) to the solid box (0 inside), and how deep p is
// inside (distance to the surface; negative outside).
double BoxDistance(const Vector3& p) {
  const double d[3] = {std::max(0.0, std::abs(p.x) - kHalf[0]),
                       std::max(0.0, std::abs(p.y) - kHalf[1]),
                       std::max(0.0, std::abs(p.z) - kHalf[2])};
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}
double BoxDepth(const Vector3& p) {
  return std::min({kHalf[0] - std::abs(p.x), kHalf[1] - std::abs(p.y),
                   kHalf[2] - std::abs(p.z)});
}

TEST(FclGeometryTest, MeshVersusSphere) {
  const Pose X_WL = Pose::FromRpy(0.3f, -0.2f, 1.0f, {0.4f, -0.1f, 0.8f});
  const LinkMesh link = MakeLink(X_WL);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> radius(0.005f, 0.05f);
  int hits = 0, misses = 0, inside = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Sphere query{X_WL * RandomVector(rng, -0.2f, 0.2f), radius(rng)};
    const Vector3 p_L = X_WL.Inverse() * query.center;
    const double distance = BoxDistance(p_L), depth = BoxDepth(p_L);
    if (std::abs(distance - query.radius) < kClearance) continue;
    if (depth > 0 && std::abs(depth - query.radius) < kClearance) continue;
    // FCL meshes are surfaces: a ball wholly inside touches no triangle.
    const bool wholly_inside = depth > query.radius;
    const bool hit = distance < query.radius && !wholly_inside;
    EXPECT_EQ(FclCollide(*link.object, *MakeFclObject(query).value()), hit)
        << "trial " << trial << " distance " << distance << " depth " << depth;
    inside += wholly_inside;
    (hit ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses - inside, 200);
  EXPECT_GT(inside, 20);
}

TEST(FclGeometryTest, MeshVersusCylinder) {
  const Pose X_WL = Pose::FromRpy(-0.4f, 0.5f, 0.2f, {-0.3f, 0.2f, 1.1f});
  const LinkMesh link = MakeLink(X_WL);
  const double half_diagonal = std::sqrt(kHalf[0] * kHalf[0] + kHalf[1] * kHalf[1] +
                                         kHalf[2] * kHalf[2]);
  // Balls inside the box (centre, depth): a cylinder reaching deeper than
  // one's radius into it overlaps the solid.
  std::vector<std::pair<Vector3, double>> balls;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      for (int k = -2; k <= 2; ++k) {
        const Vector3 c{static_cast<float>(0.4 * kHalf[0] * i / 2),
                        static_cast<float>(0.6 * kHalf[1] * j / 2),
                        static_cast<float>(0.7 * kHalf[2] * k / 2)};
        balls.push_back({c, BoxDepth(c)});
      }
    }
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> radius(0.01f, 0.04f);
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Posts and rails near the link, in the link frame, longer than the box
    // is wide, so one that overlaps the solid crosses its surface.
    const Vector3 mid = RandomVector(rng, -0.2f, 0.2f);
    const Vector3 dir = RandomVector(rng, -0.4f, 0.4f);
    if (std::sqrt(Dot(dir, dir)) < half_diagonal + 0.01) continue;
    const Cylinder c_L{mid - dir, mid + dir, radius(rng)};
    const Cylinder c_W{X_WL * c_L.p0, X_WL * c_L.p1, c_L.radius};
    bool clear_hit = false;
    for (const auto& [centre, depth] : balls) {
      clear_hit |= PointCylinderDistance(centre, c_L) < depth - kClearance;
    }
    // Miss: the whole cylinder beyond one face plane (its support towards
    // the plane: the nearer cap centre, less the cap's radial reach).
    bool clear_miss = false;
    const Vector3 axis = c_L.p1 - c_L.p0;
    const double length = std::sqrt(Dot(axis, axis));
    for (const FacePlane& plane : FacePlanes(link.mesh)) {
      const double cos_axis =
          (plane.n.x * axis.x + plane.n.y * axis.y + plane.n.z * axis.z) / length;
      const double low =
          std::min(SignedDistance(plane, {c_L.p0.x, c_L.p0.y, c_L.p0.z}),
                   SignedDistance(plane, {c_L.p1.x, c_L.p1.y, c_L.p1.z})) -
          c_L.radius * std::sqrt(std::max(0.0, 1 - cos_axis * cos_axis));
      clear_miss |= low > kClearance;
    }
    if (clear_hit == clear_miss) continue;  // neither (or a bug in the test)
    EXPECT_EQ(FclCollide(*link.object, *MakeFclObject(c_W).value()), clear_hit)
        << "trial " << trial;
    (clear_hit ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 50);
  EXPECT_GT(misses, 50);
}

TEST(FclGeometryTest, SetFclPoseMovesTheMesh) {
  LinkMesh link = MakeLink(Pose::Identity());
  auto post = MakeFclObject(Cylinder{{0, 0, -1}, {0, 0, 1}, 0.02f}).value();
  EXPECT_TRUE(FclCollide(*link.object, *post));
  SetFclPose(Pose::FromTranslation({0.5f, 0, 0}), *link.object);
  EXPECT_FALSE(FclCollide(*link.object, *post));
  SetFclPose(Pose::FromRpy(0, kPi / 2, 0, {0, 0, 0.5f}), *link.object);
  EXPECT_TRUE(FclCollide(*link.object, *post));
}

TEST(FclGeometryTest, CapsuleAndBox) {
  const Capsule capsule{{0, 0, 0}, {1, 0, 0}, 0.1f};
  const auto cap = MakeFclObject(capsule).value();
  EXPECT_TRUE(FclCollide(*cap, *MakeFclObject(Sphere{{1.15f, 0, 0}, 0.06f}).value()));
  EXPECT_FALSE(FclCollide(*cap, *MakeFclObject(Sphere{{1.15f, 0, 0}, 0.04f}).value()));
  EXPECT_TRUE(FclCollide(*cap, *MakeFclObject(Sphere{{0.5f, 0.15f, 0}, 0.06f}).value()));
  EXPECT_FALSE(FclCollide(*cap, *MakeFclObject(Sphere{{0.5f, 0.15f, 0}, 0.04f}).value()));
  // A capsule with p0 == p1 is a sphere.
  const auto ball = MakeFclObject(Capsule{{0, 0, 0}, {0, 0, 0}, 0.1f}).value();
  EXPECT_TRUE(FclCollide(*ball, *MakeFclObject(Sphere{{0, 0.15f, 0}, 0.06f}).value()));
  EXPECT_FALSE(FclCollide(*ball, *MakeFclObject(Sphere{{0, 0.15f, 0}, 0.04f}).value()));

  // A box of half extents (0.1, 0.2, 0.3) yawed by 90 degrees: its local x
  // is world y.
  const Cuboid cuboid{Pose::FromRpy(0, 0, kPi / 2, {1, 1, 1}), {0.1f, 0.2f, 0.3f}};
  const auto box = MakeFclObject(cuboid).value();
  EXPECT_TRUE(FclCollide(*box, *MakeFclObject(Sphere{{1.25f, 1, 1}, 0.06f}).value()));
  EXPECT_FALSE(FclCollide(*box, *MakeFclObject(Sphere{{1.25f, 1, 1}, 0.04f}).value()));
  EXPECT_TRUE(FclCollide(*box, *MakeFclObject(Sphere{{1, 1.15f, 1}, 0.06f}).value()));
  EXPECT_FALSE(FclCollide(*box, *MakeFclObject(Sphere{{1, 1.15f, 1}, 0.04f}).value()));
}

TEST(FclGeometryTest, InvalidInputsAreErrors) {
  EXPECT_EQ(MakeFclObject(Sphere{{0, 0, 0}, -1}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MakeFclObject(Cylinder{{0, 0, 0}, {0, 0, 0}, 0.1f}).status().code(),
            absl::StatusCode::kInvalidArgument);
  TriangleMesh empty;
  EXPECT_EQ(MakeFclMesh(empty).status().code(), absl::StatusCode::kInvalidArgument);
  TriangleMesh bad_index;
  bad_index.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  bad_index.triangles = {{0, 1, 3}};
  EXPECT_EQ(MakeFclMesh(bad_index).status().code(), absl::StatusCode::kInvalidArgument);
}

// The broad phase answers as a brute-force loop over the same obstacles.
TEST(FclGeometryTest, ObstacleSetMatchesBruteForce) {
  // The Panda Cage scene: 4 posts and 8 rails.
  const std::vector<Cylinder> cage = CageCylinders();
  FclObstacleSet set;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> brute;
  for (const Cylinder& c : cage) {
    ASSERT_TRUE(set.Add(c).ok());
    brute.push_back(MakeFclObject(c).value());
  }
  const Sphere block_sphere{{0, 0, -0.5f}, 0.1f};
  ASSERT_TRUE(set.Add(block_sphere).ok());
  brute.push_back(MakeFclObject(block_sphere).value());
  set.Finalize();
  EXPECT_EQ(set.size(), 13);
  EXPECT_EQ(set.Add(block_sphere).code(), absl::StatusCode::kFailedPrecondition);

  std::mt19937 rng(6);
  std::uniform_real_distribution<float> angle(-kPi, kPi);
  LinkMesh link = MakeLink(Pose::Identity());
  int collisions = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Pose X_WL = Pose::FromRpy(angle(rng), angle(rng), angle(rng),
                                    RandomVector(rng, -0.6f, 0.6f) + Vector3{0, 0, 0.6f});
    SetFclPose(X_WL, *link.object);
    bool expected = false;
    for (const auto& obstacle : brute) expected |= FclCollide(*link.object, *obstacle);
    EXPECT_EQ(set.Collides(*link.object), expected) << "trial " << trial;
    collisions += expected;
  }
  EXPECT_GT(collisions, 20);
  EXPECT_LT(collisions, 480);
}

}  // namespace
}  // namespace vamrmp
