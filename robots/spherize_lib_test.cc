#include "robots/spherize_lib.h"

#include <cstdlib>
#include <string>

#include "absl/strings/str_cat.h"
#include "geometry/mesh_checks.h"
#include "gtest/gtest.h"
#include "robots/robot_loader.h"
#include "robots/sphere_coverage_lib.h"

namespace vamrmp {
namespace {

LinkMesh Link(const std::string& name, TriangleMesh mesh) {
  LinkMesh l;
  l.name = name;
  l.mesh = std::move(mesh);
  l.box = BoundingBox(l.mesh);
  l.area = SurfaceArea(l.mesh);
  return l;
}

// Measured independently of the build: the coverage report, other seed.
LinkCoverage Measure(const LinkMesh& link, const LinkSpheres& s) {
  CoverageOptions o;
  o.seed = 97;
  o.surface_samples = 30000;
  o.volume_samples = 5000;
  absl::StatusOr<LinkCoverage> c = MeasureLinkCoverage(link, s.spheres, o);
  EXPECT_TRUE(c.ok()) << c.status();
  return c.ok() ? *c : LinkCoverage{};
}

TEST(SpherizeTest, CoversACapsuleAndABoxWithinTheTolerance) {
  SpherizeOptions o;
  o.max_miss_m = 0.001;
  o.cover_samples = 3000;
  o.refine_samples = 5000;
  for (const LinkMesh& link : {Link("capsule", CapsuleMesh(0.04, 0.1, 32, 8)),
                               Link("box", BoxMesh({0.03, 0.05, 0.12}))}) {
    absl::StatusOr<LinkSpheres> s = SpherizeLink(link, 6, o);
    ASSERT_TRUE(s.ok()) << s.status();
    EXPECT_EQ(s->link, link.name);
    EXPECT_GE(s->spheres.size(), 2u);
    EXPECT_LE(s->spheres.size(), 6u) << link.name;
    const LinkCoverage c = Measure(link, *s);
    EXPECT_LE(c.own.max_m, o.max_miss_m) << link.name;
    EXPECT_GT(c.excess_share, 0) << "spheres covering a mesh stick out of it";
    // Deterministic for a seed.
    absl::StatusOr<LinkSpheres> again = SpherizeLink(link, 6, o);
    ASSERT_TRUE(again.ok());
    ASSERT_EQ(again->spheres.size(), s->spheres.size());
    for (std::size_t k = 0; k < s->spheres.size(); ++k) {
      EXPECT_EQ(again->spheres[k].radius, s->spheres[k].radius);
      EXPECT_EQ(again->spheres[k].center, s->spheres[k].center);
    }
  }
}

TEST(SpherizeTest, MoreSpheresStickOutLessAndTheBudgetGoesWhereItHelps) {
  // A long box and a cube: one sphere covers the long one badly (its
  // bounding sphere is mostly outside), the cube less badly; more spheres
  // cut the excess of the long box most.
  const LinkMesh bar = Link("bar", BoxMesh({0.02, 0.02, 0.2}));
  const LinkMesh cube = Link("cube", BoxMesh({0.05, 0.05, 0.05}));
  SpherizeOptions o;
  o.cover_samples = 3000;
  o.refine_samples = 10000;
  o.refine_rounds = 6;
  o.max_per_link = 6;
  absl::StatusOr<std::vector<SpherizeTrial>> tb = SpherizeCounts(bar, o);
  absl::StatusOr<std::vector<SpherizeTrial>> tc = SpherizeCounts(cube, o);
  ASSERT_TRUE(tb.ok() && tc.ok());
  ASSERT_EQ(tb->size(), 6u);
  const double one = tb->front().outside_volume / tb->front().union_volume;
  const double six = tb->back().outside_volume / tb->back().union_volume;
  // One sphere through the bar's corners: 1 - box / sphere volume.
  const double r = std::sqrt(0.02 * 0.02 * 2 + 0.2 * 0.2);
  EXPECT_NEAR(one, 1 - 8 * 0.02 * 0.02 * 0.2 / (4.0 / 3.0 * 3.14159265358979 * r * r * r), 0.03);
  EXPECT_LT(six, one - 0.3);
  for (const SpherizeTrial& t : *tb) {
    EXPECT_LE(Measure(bar, t.spheres).own.max_m, 0.001);
  }
  absl::StatusOr<std::vector<LinkSpheres>> a = AllocateSpheres({*tb, *tc}, 5);
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_EQ(a->size(), 2u);
  EXPECT_LE((*a)[0].spheres.size() + (*a)[1].spheres.size(), 5u);
  EXPECT_GT((*a)[0].spheres.size(), (*a)[1].spheres.size()) << "the bar gains most";
  EXPECT_FALSE(AllocateSpheres({*tb, *tc}, 1).ok());
}

TEST(SpherizeTest, WritesAUrdfTheLoaderReadsAndTheReportConfirms) {
  RobotFiles f;
  f.urdf = "robots/testdata/coverage/arm.urdf";
  absl::StatusOr<std::vector<LinkInfo>> links = LoadLinkTree(f);
  ASSERT_TRUE(links.ok()) << links.status();
  absl::StatusOr<std::vector<LinkMesh>> meshes = LoadLinkMeshes(*links);
  ASSERT_TRUE(meshes.ok()) << meshes.status();
  ASSERT_EQ(meshes->size(), 2u);
  SpherizeOptions o;
  o.cover_samples = 2000;
  o.refine_samples = 5000;
  std::vector<LinkSpheres> spheres;
  for (const LinkMesh& m : *meshes) {
    absl::StatusOr<LinkSpheres> one = SpherizeLink(m, 3, o);
    ASSERT_TRUE(one.ok()) << one.status();
    spheres.push_back(*one);
  }
  const std::vector<LinkSpheres>* s = &spheres;
  const char* tmp = std::getenv("TEST_TMPDIR");
  const std::string out = absl::StrCat(tmp != nullptr ? tmp : "/tmp", "/arm_covering.urdf");
  ASSERT_TRUE(WriteSpherizedUrdf(f.urdf, *s, out, "test -- model").ok());
  f.spheres_urdf = out;
  absl::StatusOr<RobotModel> model = LoadRobotModel(f);
  ASSERT_TRUE(model.ok()) << model.status();
  EXPECT_EQ(model->num_spheres(), (*s)[0].spheres.size() + (*s)[1].spheres.size());
  CoverageOptions co;
  co.seed = 5;
  absl::StatusOr<CoverageReport> r = MeasureCoverage(*model, co);
  ASSERT_TRUE(r.ok()) << r.status();
  for (const LinkCoverage& c : r->links) EXPECT_LE(c.own.max_m, 0.001) << c.link;

  // Bad input, named.
  std::vector<LinkSpheres> stray = *s;
  stray[0].link = "ghost";
  absl::Status bad = WriteSpherizedUrdf(f.urdf, stray, out, "");
  EXPECT_NE(bad.message().find("no link 'ghost'"), std::string::npos) << bad;
  EXPECT_FALSE(WriteSpherizedUrdf("robots/testdata/coverage/nope.urdf", *s, out, "").ok());
  SpherizeOptions neg;
  neg.max_miss_m = -1;
  absl::StatusOr<LinkSpheres> e = SpherizeLink((*meshes)[0], 3, neg);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("max_miss -1"), std::string::npos) << e.status();
  EXPECT_FALSE(SpherizeLink((*meshes)[0], 0, o).ok());
}

}  // namespace
}  // namespace vamrmp
