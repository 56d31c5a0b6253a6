#include "robots/sphere_coverage_lib.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "geometry/mesh_checks.h"
#include "geometry/mesh_sampling.h"
#include "gtest/gtest.h"
#include "robots/panda.h"
#include "robots/robot_loader.h"

namespace vamrmp {
namespace {

constexpr double kPiD = 3.14159265358979323846;

LinkMesh Link(const std::string& name, TriangleMesh mesh) {
  LinkMesh l;
  l.link = 0;
  l.name = name;
  l.mesh = std::move(mesh);
  l.box = BoundingBox(l.mesh);
  l.area = SurfaceArea(l.mesh);
  return l;
}

std::string Testdata(const std::string& name) {
  return absl::StrCat("robots/testdata/coverage/", name);
}

TEST(SphereCoverageTest, OneSphereThroughTheCornersCoversABox) {
  const Point3d h{0.03, 0.05, 0.07};
  const LinkMesh box = Link("box", BoxMesh(h));
  const double r = std::sqrt(h.x * h.x + h.y * h.y + h.z * h.z);
  const Ball through_corners{{0, 0, 0}, r};
  absl::StatusOr<LinkCoverage> c = MeasureLinkCoverage(box, {through_corners}, {});
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(c->own.outside_share, 0);
  EXPECT_LE(c->own.max_m, kCoveredWithin);
  EXPECT_EQ(c->vertices, 8u);
  // The box lies inside the sphere: excess = 1 - box / sphere volume.
  const double sphere = 4.0 / 3.0 * kPiD * r * r * r;
  const double expected = 1 - 8 * h.x * h.y * h.z / sphere;
  EXPECT_NEAR(c->excess_share, expected, 5 * c->excess_stderr);
  EXPECT_NEAR(c->sphere_volume_m3, sphere, 0.03 * sphere);

  // 2 mm smaller: the corners miss by exactly 2 mm, faces' centres not at all.
  const Ball smaller{{0, 0, 0}, r - 0.002};
  c = MeasureLinkCoverage(box, {smaller}, {});
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_NEAR(c->own.max_m, 0.002, 1e-12);
  EXPECT_GT(c->own.outside_share, 0);
  EXPECT_LT(c->own.outside_share, 0.2);
  EXPECT_EQ(c->own.over_5mm_share, 0);
}

TEST(SphereCoverageTest, SpheresSpacedTooFarApartMissTheCapsuleBetweenThem) {
  // A capsule of radius R and half-length L with spheres of radius rho > R
  // on its axis every s: a cylinder point at height z from the nearest
  // centre is covered iff R^2 + z^2 <= rho^2, so the band |z| > sqrt(rho^2 -
  // R^2) of every gap is missed, worst at mid-gap by sqrt(R^2 + s^2 / 4) - rho.
  const double R = 0.04, L = 0.12, s = 0.06, rho = 0.045;
  const int gaps = static_cast<int>(std::lround(2 * L / s));
  // Cylinder rings every s / 2, so mid-gap points are vertices.
  const LinkMesh capsule = Link("capsule", CapsuleMesh(R, L, 64, 2 * gaps));
  ASSERT_TRUE(CheckClosedOriented(capsule.mesh).ok());
  std::vector<Ball> spheres;
  for (int k = 0; k <= gaps; ++k) spheres.push_back({{0, 0, -L + k * s}, rho});
  CoverageOptions o;
  o.surface_samples = 40000;
  o.volume_samples = 2000;
  absl::StatusOr<LinkCoverage> c = MeasureLinkCoverage(capsule, spheres, o);
  ASSERT_TRUE(c.ok()) << c.status();
  const double worst = std::sqrt(R * R + s * s / 4) - rho;
  EXPECT_NEAR(c->own.max_m, worst, 1e-9);
  // Missed share: the bands of the cylinder's side over the whole surface
  // (caps are inside the end spheres). Polygon faces sit within R (1 -
  // cos(pi / 64)) = 0.05 mm of the circle: far below the sampling error.
  const double h = std::sqrt(rho * rho - R * R);
  const double side = 2 * kPiD * R * 2 * L, caps = 4 * kPiD * R * R;
  const double expected = side * (s - 2 * h) / s / (side + caps);
  EXPECT_NEAR(c->own.outside_share, expected, 0.01) << "expected " << expected;
  EXPECT_GT(c->own.p99_m, 0.8 * worst);
  EXPECT_LE(c->own.p99_m, worst + 1e-5);

  // Spheres every 2 h leave nothing out.
  std::vector<Ball> dense;
  const int n = static_cast<int>(std::ceil(2 * L / (1.9 * h)));
  for (int k = 0; k <= n; ++k) dense.push_back({{0, 0, -L + 2 * L * k / n}, rho});
  c = MeasureLinkCoverage(capsule, dense, o);
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(c->own.outside_share, 0);
  EXPECT_LE(c->own.max_m, kCoveredWithin);
}

TEST(SphereCoverageTest, WindingNumberTellsInsideFromOutside) {
  const TriangleMesh box = BoxMesh({0.1, 0.2, 0.3});
  EXPECT_NEAR(WindingNumber(box, {0, 0, 0}), 1, 1e-12);
  EXPECT_NEAR(WindingNumber(box, {0.09, -0.19, 0.29}), 1, 1e-9);
  EXPECT_NEAR(WindingNumber(box, {0.11, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(DistanceToSurface(box, {0, 0, 0}), 0.1, 1e-15);
  EXPECT_NEAR(DistanceToSurface(box, {0.2, 0.3, 0.3}), std::sqrt(0.02), 1e-15);
}

TEST(SphereCoverageTest, ARobotsOtherSpheresCoverWhatALinksOwnMiss) {
  RobotFiles f;
  f.urdf = Testdata("arm.urdf");
  absl::StatusOr<RobotModel> m = LoadRobotModel(f);  // the whole robot: base -> tool
  ASSERT_TRUE(m.ok()) << m.status();
  CoverageOptions o;
  o.configurations = 20;
  absl::StatusOr<CoverageReport> r = MeasureCoverage(*m, o);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->links.size(), 2u);
  const LinkCoverage& base = r->links[0];
  const LinkCoverage& tip = r->links[1];
  EXPECT_EQ(base.link, "base");
  EXPECT_EQ(base.own.outside_share, 0);
  EXPECT_LE(base.own.max_m, kCoveredWithin);
  // The tip's cube (half 0.01) has one sphere of 0.005 at its centre: its
  // corners miss by sqrt(3) 0.01 - 0.005; the base's sphere covers it all.
  EXPECT_EQ(tip.link, "tip");
  EXPECT_NEAR(tip.own.max_m, std::sqrt(3.0) * 0.01 - 0.005, 1e-9);
  EXPECT_GT(tip.own.outside_share, 0.9);
  EXPECT_EQ(tip.robot.outside_share, 0);
  EXPECT_EQ(tip.robot.max_m, 0);
  EXPECT_EQ(r->robot.spheres, 2);
  EXPECT_NEAR(r->robot.own.max_m, tip.own.max_m, 1e-15);
  // Pooled by area: the tip is 1/100 of the surface.
  EXPECT_NEAR(r->robot.own.outside_share, tip.own.outside_share * 0.01 / 1.01, 1e-9);
}

// The shipped covering Panda (third_party/robots/panda/panda_covering.urdf)
// meets the targets it was made for, measured on samples of other seeds
// than the spherizer's; VAMP's model, measured the same way, does not.
TEST(SphereCoverageTest, TheCoveringPandaCoversFrankasMeshesWithinOneMillimetre) {
  CoverageOptions o;
  o.seed = 2024;
  o.surface_samples = 10000;
  o.volume_samples = 5000;
  o.configurations = 0;
  absl::StatusOr<RobotModel> covering = LoadPanda(PandaSpheres::kCovering);
  ASSERT_TRUE(covering.ok()) << covering.status();
  absl::StatusOr<CoverageReport> r = MeasureCoverage(*covering, o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->links.size(), 11u);
  for (const LinkCoverage& c : r->links) EXPECT_LE(c.own.max_m, 0.001) << c.link;
  EXPECT_LE(r->robot.spheres, 100);
  EXPECT_LE(r->robot.excess_share, 0.6);
  absl::StatusOr<CoverageReport> vamp = MeasureCoverage(PandaModel(), o);
  ASSERT_TRUE(vamp.ok()) << vamp.status();
  EXPECT_GT(vamp->robot.own.max_m, 0.05);
  EXPECT_GT(vamp->robot.own.outside_share, 0.3);
}

TEST(SphereCoverageTest, BadInputGetsAnErrorNamingIt) {
  RobotFiles f;
  f.urdf = Testdata("arm.urdf");
  f.spheres_urdf = Testdata("base_spheres_only.urdf");
  absl::StatusOr<RobotModel> m = LoadRobotModel(f);
  ASSERT_TRUE(m.ok()) << m.status();
  absl::StatusOr<CoverageReport> r = MeasureCoverage(*m, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("link 'tip' has collision meshes but no spheres"),
            std::string::npos)
      << r.status();

  f.spheres_urdf = Testdata("tool_spheres.urdf");
  m = LoadRobotModel(f);
  ASSERT_TRUE(m.ok()) << m.status();
  r = MeasureCoverage(*m, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("link 'tool' has 1 spheres but no collision mesh"),
            std::string::npos)
      << r.status();

  f.urdf = Testdata("missing_mesh.urdf");
  f.spheres_urdf = "";
  m = LoadRobotModel(f);
  ASSERT_TRUE(m.ok()) << m.status();
  r = MeasureCoverage(*m, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(r.status().message().find("link 'tip'"), std::string::npos) << r.status();
  EXPECT_NE(r.status().message().find("missing.stl"), std::string::npos) << r.status();

  // A sphere on a link the URDF lacks: the loader's error names it.
  f.urdf = Testdata("arm.urdf");
  f.spheres_urdf = "robots/testdata/unknown_link_spheres.urdf";
  m = LoadRobotModel(f);
  ASSERT_FALSE(m.ok());

  CoverageOptions bad;
  bad.surface_samples = 0;
  f.spheres_urdf = "";
  m = LoadRobotModel(f);
  ASSERT_TRUE(m.ok());
  r = MeasureCoverage(*m, bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("surface_samples (0)"), std::string::npos) << r.status();
  EXPECT_FALSE(MeasureLinkCoverage(Link("box", BoxMesh({1, 1, 1})), {}, {}).ok());
}

}  // namespace
}  // namespace vamrmp
