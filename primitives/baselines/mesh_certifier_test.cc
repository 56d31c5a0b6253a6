#include "primitives/baselines/mesh_certifier.h"

#include <algorithm>
#include <array>
#include <vector>

#include "gtest/gtest.h"
#include "primitives/backends.h"
#include "primitives/path.h"
#include "robots/panda.h"
#include "robots/sphere_coverage_lib.h"

namespace vamrmp {
namespace {

// A short motion of one Panda and a point of its base mesh (link0, which
// does not move) that every sphere of the robot misses by at least 10 mm at
// every state of the motion: a small obstacle there touches the meshes only.
struct Probe {
  PathSet paths;
  Point3d p_B;
  double miss = 0;
};

Probe FindProbe(const RobotModel& panda) {
  const std::array<float, kPandaDof> ready = PandaReadyConfiguration();
  std::vector<float> a(ready.begin(), ready.end());
  std::vector<float> b = a;
  b[0] += 0.3f;
  b[3] += 0.2f;
  const std::vector<std::vector<float>> qa(1, a), qb(1, b);
  absl::StatusOr<PathSet> paths = DiscretiseCompositeMotion(qa, qb);
  EXPECT_TRUE(paths.ok()) << paths.status();
  Probe probe;
  probe.paths = *paths;
  absl::StatusOr<std::vector<LinkMesh>> meshes = LoadLinkMeshes(panda.description().links);
  EXPECT_TRUE(meshes.ok()) << meshes.status();
  const LinkMesh& link0 = meshes->front();
  EXPECT_EQ(link0.name, "panda_link0");
  const RobotDescription& d = panda.description();
  for (const Point3d& v : link0.mesh.vertices) {
    double miss = 1e9;
    for (std::size_t t = 0; t < probe.paths[0].size(); ++t) {
      const std::vector<LinkPose> X_BL =
          panda.LinkPoses({probe.paths[0].StateAt(t), panda.dof()});
      std::vector<Ball> all;
      for (const LinkSphere& s : d.spheres) {
        const std::array<double, 3> c = X_BL[s.frame] * std::array<double, 3>{s.p_F.x, s.p_F.y, s.p_F.z};
        all.push_back({{c[0], c[1], c[2]}, s.radius});
      }
      miss = std::min(miss, MissDistance(v, all));  // link0's frame is the base frame
    }
    if (miss > probe.miss) {
      probe.miss = miss;
      probe.p_B = v;
    }
  }
  return probe;
}

TEST(MeshCertifierTest, ASphereValidPathThatCollidesAsMeshesIsReported) {
  const RobotModel panda = PandaModel();
  const Probe probe = FindProbe(panda);
  ASSERT_GT(probe.miss, 0.01) << "VAMP's spheres leave link0's mesh uncovered by centimetres";
  const Vector3 p{static_cast<float>(probe.p_B.x), static_cast<float>(probe.p_B.y),
                  static_cast<float>(probe.p_B.z)};
  for (const bool touching : {true, false}) {
    Environment world;
    // On the mesh surface, or 0.5 m above the robot's reach: the same path.
    const Vector3 c = touching ? p : Vector3{p.x, p.y, 1.6f};
    ASSERT_TRUE(world.AddSphere({c, 0.004f}).ok());
    absl::StatusOr<std::shared_ptr<const Team>> team = Team::Create({{panda, Mount()}}, world);
    ASSERT_TRUE(team.ok()) << team.status();
    absl::StatusOr<std::unique_ptr<ValidationBackend>> ss = MakeValidationBackend("ss", *team);
    ASSERT_TRUE(ss.ok());
    absl::StatusOr<bool> sphere_valid = (*ss)->MotionValidation(probe.paths);
    ASSERT_TRUE(sphere_valid.ok()) << sphere_valid.status();
    EXPECT_TRUE(*sphere_valid) << "the spheres miss the obstacle";

    absl::StatusOr<MeshCertifier> cert = MeshCertifier::Create(*team);
    ASSERT_TRUE(cert.ok()) << cert.status();
    absl::StatusOr<MeshCertificate> c2 = cert->Certify(probe.paths);
    ASSERT_TRUE(c2.ok()) << c2.status();
    EXPECT_EQ(c2->mesh_valid, !touching) << c2->ToString();
    if (touching) {
      EXPECT_EQ(c2->robots_hitting_environment, std::vector<int>{0});
      EXPECT_FALSE(c2->first_robot_conflict.has_value());
      EXPECT_EQ(c2->ToString(), "collides as meshes: robot 0 vs environment/itself");
    } else {
      EXPECT_EQ(c2->ToString(), "mesh-valid");
    }
  }
}

TEST(MeshCertifierTest, RobotRobotContactIsReportedWithItsTimestep) {
  // Two Pandas whose bases are 5 cm apart overlap at once: the meshes say
  // so at t = 0.
  const RobotModel panda = PandaModel();
  absl::StatusOr<std::shared_ptr<const Team>> team =
      Team::Create({{panda, Mount()}, {panda, Mount::Floor({0.05f, 0, 0})}}, Environment());
  ASSERT_TRUE(team.ok());
  const std::array<float, kPandaDof> ready = PandaReadyConfiguration();
  const std::vector<float> q(ready.begin(), ready.end());
  const std::vector<std::vector<float>> both(2, q);
  absl::StatusOr<PathSet> paths = DiscretiseCompositeMotion(both, both);
  ASSERT_TRUE(paths.ok()) << paths.status();
  absl::StatusOr<MeshCertifier> cert = MeshCertifier::Create(*team);
  ASSERT_TRUE(cert.ok());
  absl::StatusOr<MeshCertificate> c = cert->Certify(*paths);
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_FALSE(c->mesh_valid);
  ASSERT_TRUE(c->first_robot_conflict.has_value());
  EXPECT_EQ(*c->first_robot_conflict, (Conflict{0, 0, 1}));
  // Bad input: a path set of the wrong size.
  EXPECT_FALSE(cert->Certify({(*paths)[0]}).ok());
  EXPECT_FALSE(MeshCertifier::Create(nullptr).ok());
}

}  // namespace
}  // namespace vamrmp
