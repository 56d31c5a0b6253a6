#include "primitives/baselines/fcl_robot.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "geometry/environment.h"
#include "geometry/scene_layouts.h"
#include "geometry/mesh_checks.h"
#include "geometry/mesh_loader.h"
#include "geometry/overlap.h"
#include "robots/mount.h"
#include "robots/panda.h"
#include "robots/point_robots.h"
#include "robots/robot_loader.h"
#include "robots/scalar_kinematics.h"
#include "robots/ur5.h"

namespace vamrmp {
namespace {

const RobotModel& Panda() {
  static const RobotModel* panda = new RobotModel(PandaModel());
  return *panda;
}

std::vector<float> RandomConfiguration(const RobotModel& m, std::mt19937& rng) {
  std::vector<float> q(m.dof());
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = std::uniform_real_distribution<float>(m.description().lower[j],
                                                 m.description().upper[j])(rng);
  }
  return q;
}

LinkPose Inverse(const LinkPose& X) {
  LinkPose Y;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) Y.R[i][j] = X.R[j][i];
  }
  for (int i = 0; i < 3; ++i) {
    Y.p[i] = -(Y.R[i][0] * X.p[0] + Y.R[i][1] * X.p[1] + Y.R[i][2] * X.p[2]);
  }
  return Y;
}

LinkPose FromFcl(const fcl::Transform3d& T) {
  LinkPose X;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) X.R[i][j] = T.linear()(i, j);
    X.p[i] = T.translation()(i);
  }
  return X;
}

// The Panda's parts are Franka's meshes, one per collision element of the
// URDF: link0..7, the hand and two fingers, each closed and outward.
TEST(FclRobotTest, PandaPartsAreTheUrdfMeshes) {
  const FclRobot robot = FclRobot::Create(Panda(), Pose::Identity()).value();
  ASSERT_TRUE(robot.uses_meshes());
  std::set<std::string> links;
  int meshes = 0;
  for (const LinkInfo& link : Panda().description().links) {
    for (const CollisionMesh& m : link.meshes) {
      ++meshes;
      links.insert(link.name);
      const TriangleMesh mesh = LoadMesh(m.path).value();
      EXPECT_TRUE(CheckClosedOriented(mesh).ok()) << m.path << ": " << CheckClosedOriented(mesh);
      EXPECT_GE(mesh.triangles.size(), 32u) << m.path;
    }
  }
  EXPECT_EQ(meshes, 11);
  EXPECT_EQ(static_cast<int>(robot.parts().size()), meshes);
  for (const char* name : {"panda_link0", "panda_link7", "panda_hand", "panda_leftfinger",
                           "panda_rightfinger"}) {
    EXPECT_EQ(links.count(name), 1u) << name;
  }
  EXPECT_FALSE(robot.self_pairs().empty());
}

// Every mesh sits in its link's frame: the placed part, taken back to the
// link frame, carries each collision sphere of that link to where the
// sphere model's FK (float, batched kernel's scalar twin) puts it.
TEST(FclRobotTest, MeshLinkPosesMatchTheSphereModel) {
  const RobotModel& panda = Panda();
  const Pose X_WB = Pose::FromRpy(0.2f, -0.1f, 2.5f, {0.6f, -0.3f, 1.8f});
  FclRobot robot = FclRobot::Create(panda, X_WB).value();
  const RobotDescription& d = panda.description();
  std::mt19937 rng(7);
  std::vector<Vector3> spheres_B(panda.num_spheres());
  double worst = 0;
  std::set<int> links_checked;
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<float> q = RandomConfiguration(panda, rng);
    robot.Place(q);
    RobotSpheresScalar(panda, q.data(), spheres_B.data(), nullptr);
    for (std::size_t p = 0; p < robot.parts().size(); ++p) {
      const FclRobot::Part& part = robot.parts()[p];
      const LinkPose X_WL =
          FromFcl(robot.objects()[p]->getTransform()) * Inverse(part.X_LG);
      for (std::size_t k = 0; k < d.spheres.size(); ++k) {
        if (d.spheres[k].frame != part.link) continue;
        const Vector3& c = d.spheres[k].p_F;
        const std::array<double, 3> got = X_WL * std::array<double, 3>{c.x, c.y, c.z};
        const Vector3 want = X_WB * spheres_B[k];
        worst = std::max({worst, std::abs(got[0] - want.x), std::abs(got[1] - want.y),
                          std::abs(got[2] - want.z)});
        links_checked.insert(part.link);
      }
    }
  }
  EXPECT_LT(worst, 1e-5) << "metres";
  EXPECT_EQ(links_checked.size(), robot.parts().size());
}

// The cage of the Panda Cage scenario (the one layout, geometry/scene_layouts.h).
Environment Cage() { return CageObstacles(); }

// A robot's sphere model at a configuration (world frame), for brute-force
// labels with every radius scaled by `scale` and grown by `pad`.
struct SphereRobot {
  const RobotModel* model;
  Pose X_WB;
  std::vector<Vector3> p_W;

  void Place(const std::vector<float>& q) {
    std::vector<Vector3> p_B(model->num_spheres());
    RobotSpheresScalar(*model, q.data(), p_B.data(), nullptr);
    p_W.resize(p_B.size());
    for (std::size_t k = 0; k < p_B.size(); ++k) p_W[k] = X_WB * p_B[k];
  }
  Sphere At(std::size_t k, float scale, float pad) const {
    return {p_W[k], model->description().spheres[k].radius * scale + pad};
  }
  bool HitsCage(const Environment& cage, float scale, float pad) const {
    for (std::size_t k = 0; k < p_W.size(); ++k) {
      for (const Cylinder& c : cage.cylinders()) {
        if (Overlap(At(k, scale, pad), c)) return true;
      }
    }
    return false;
  }
  bool HitsSelf(float scale, float pad) const {
    const RobotDescription& d = model->description();
    for (const auto& [a, b] : d.self_collision_pairs) {
      for (uint32_t i = d.groups[a].begin; i < d.groups[a].end; ++i) {
        for (uint32_t j = d.groups[b].begin; j < d.groups[b].end; ++j) {
          if (Overlap(At(i, scale, pad), At(j, scale, pad))) return true;
        }
      }
    }
    return false;
  }
  bool Hits(const SphereRobot& other, float scale, float pad) const {
    for (std::size_t i = 0; i < p_W.size(); ++i) {
      for (std::size_t j = 0; j < other.p_W.size(); ++j) {
        if (Overlap(At(i, scale, pad), other.At(j, scale, pad))) return true;
      }
    }
    return false;
  }
};

// Counts of one relation's labels: clear-cut states asserted, the rest
// counted.
struct Tally {
  int clear_free = 0, clear_collide = 0, in_between = 0, differ = 0;
};

// On states far from contact, FCL on Franka's meshes agrees with the sphere
// model, relation by relation (a misplaced or mis-scaled mesh fails this):
//  * robot vs cage and robot vs robot: free with every sphere grown by
//    kPad means free meshes (VAMP's spheres leave up to ~3 cm of Franka's
//    link5 mesh uncovered, measured: less than that everywhere else); a
//    collision that persists with every sphere shrunk to kCore of its
//    radius (well inside the link) means colliding meshes;
//  * self-collision: only the second implication. Free spheres do not
//    mean free meshes: VAMP's spheres leave parts of Franka's wrist meshes
//    uncovered, and link5 meets link7 or the hand with the wrist folded
//    (a real collision of the meshes that the spheres miss).
// States in between are counted, not asserted.
TEST(FclRobotTest, ClearCutLabelsAgreeWithTheSphereModel) {
  constexpr float kPad = 0.04f, kCore = 0.3f;
  const RobotModel& panda = Panda();
  const Environment cage = Cage();
  FclObstacleSet obstacles;
  for (const Cylinder& c : cage.cylinders()) ASSERT_TRUE(obstacles.Add(c).ok());
  obstacles.Finalize();
  // Facing each other 0.6 m apart, one on the floor and one hanging: both
  // reach the cage and each other often.
  const Mount mounts[2] = {Mount::Floor({0.3f, 0, 0}, kPi), Mount::Ceiling({-0.3f, 0, 1.2f}, 0)};
  std::vector<FclRobot> fcl;
  std::vector<SphereRobot> spheres;
  for (const Mount& m : mounts) {
    fcl.push_back(FclRobot::Create(panda, m.X_WB()).value());
    spheres.push_back({&panda, m.X_WB(), {}});
  }
  auto tally = [](Tally& t, bool mesh, bool clear_free, bool clear_collide, bool exact) {
    if (clear_free) {
      ++t.clear_free;
    } else if (clear_collide) {
      ++t.clear_collide;
    } else {
      ++t.in_between;
      t.differ += mesh != exact;
    }
  };
  std::mt19937 rng(11);
  Tally env, pair, self;
  for (int trial = 0; trial < 1000; ++trial) {
    for (std::size_t r = 0; r < fcl.size(); ++r) {
      const std::vector<float> q = RandomConfiguration(panda, rng);
      fcl[r].Place(q);
      spheres[r].Place(q);
    }
    for (std::size_t r = 0; r < fcl.size(); ++r) {
      const bool mesh = fcl[r].Collides(obstacles);
      const bool free = !spheres[r].HitsCage(cage, 1, kPad);
      const bool collide = spheres[r].HitsCage(cage, kCore, 0);
      if (free) {
        EXPECT_FALSE(mesh) << "trial " << trial << " robot " << r << " vs cage";
      }
      if (collide) {
        EXPECT_TRUE(mesh) << "trial " << trial << " robot " << r << " vs cage";
      }
      tally(env, mesh, free, collide, spheres[r].HitsCage(cage, 1, 0));

      const bool mesh_self = fcl[r].SelfCollides();
      const bool self_collide = spheres[r].HitsSelf(kCore, 0);
      if (self_collide) {
        EXPECT_TRUE(mesh_self) << "trial " << trial << " robot " << r << " self";
      }
      tally(self, mesh_self, false, self_collide, spheres[r].HitsSelf(1, 0));
    }
    const bool mesh = fcl[0].Collides(fcl[1]);
    const bool free = !spheres[0].Hits(spheres[1], 1, kPad);
    const bool collide = spheres[0].Hits(spheres[1], kCore, 0);
    if (free) {
      EXPECT_FALSE(mesh) << "trial " << trial << " robot pair";
    }
    if (collide) {
      EXPECT_TRUE(mesh) << "trial " << trial << " robot pair";
    }
    tally(pair, mesh, free, collide, spheres[0].Hits(spheres[1], 1, 0));
  }
  for (const auto& [name, t] : {std::pair<const char*, Tally>{"cage", env}, {"pair", pair},
                                {"self", self}}) {
    std::printf("%s: clear free %d, clear collision %d, in between %d (labels differ on %d)\n",
                name, t.clear_free, t.clear_collide, t.in_between, t.differ);
  }
  // Both answers occur among the clear-cut states of every relation.
  EXPECT_GT(env.clear_free, 500);
  EXPECT_GT(env.clear_collide, 100);
  EXPECT_GT(pair.clear_free, 300);
  EXPECT_GT(pair.clear_collide, 10);
  EXPECT_GT(self.clear_collide, 10);
  EXPECT_GT(self.in_between, 500);
}

// A sphere obstacle centred on a mesh vertex touches the mesh; moved 0.2 m
// beyond the robot's bounding box it does not.
TEST(FclRobotTest, SphereOnAMeshVertex) {
  const RobotModel& panda = Panda();
  FclRobot robot = FclRobot::Create(panda, Pose::Identity()).value();
  std::mt19937 rng(3);
  const std::vector<float> q = RandomConfiguration(panda, rng);
  robot.Place(q);
  for (std::size_t p = 0; p < robot.parts().size(); ++p) {
    const auto& object = *robot.objects()[p];
    const auto* bvh = static_cast<const FclMesh*>(object.collisionGeometry().get());
    const fcl::Vector3d v = object.getTransform() * bvh->vertices[0];
    const Vector3 v_W{static_cast<float>(v.x()), static_cast<float>(v.y()),
                      static_cast<float>(v.z())};
    FclObstacleSet on, off;
    ASSERT_TRUE(on.Add(Sphere{v_W, 0.002f}).ok());
    ASSERT_TRUE(off.Add(Sphere{{v_W.x, v_W.y, v_W.z + 2.0f}, 0.002f}).ok());
    on.Finalize();
    off.Finalize();
    EXPECT_TRUE(robot.Collides(on)) << "part " << p;
    EXPECT_FALSE(robot.Collides(off)) << "part " << p;
  }
}

// Every link with a mesh has collision spheres, so the sphere model's
// self-collision pairs cover every mesh (see fcl_robot.h).
void ExpectMeshLinksHaveSpheres(const RobotModel& model) {
  const RobotDescription& d = model.description();
  for (std::size_t l = 0; l < d.links.size(); ++l) {
    if (d.links[l].meshes.empty()) continue;
    bool has_group = false;
    for (const SphereGroup& g : d.groups) has_group |= g.frame == static_cast<int>(l);
    EXPECT_TRUE(has_group) << model.name() << " link " << d.links[l].name;
  }
}

TEST(FclRobotTest, MeshLinksHaveSpheres) {
  ExpectMeshLinksHaveSpheres(Panda());
  ExpectMeshLinksHaveSpheres(LoadUr5().value());
}

// The UR5's meshes (and its gripper's) all load.
TEST(FclRobotTest, Ur5MeshesLoad) {
  const RobotModel ur5 = LoadUr5().value();
  const absl::StatusOr<FclRobot> robot = FclRobot::Create(ur5, Pose::Identity());
  ASSERT_TRUE(robot.ok()) << robot.status();
  EXPECT_TRUE(robot->uses_meshes());
  EXPECT_GE(robot->parts().size(), 7u);
}

// Point robots collide as FCL spheres.
TEST(FclRobotTest, PointRobotsAreSpheres) {
  const RobotModel disc = MobileSphereModel(0.25f).value();
  FclRobot a = FclRobot::Create(disc, Pose::Identity()).value();
  FclRobot b = FclRobot::Create(disc, Pose::Identity()).value();
  EXPECT_FALSE(a.uses_meshes());
  const std::vector<float> qa = {0, 0}, near = {0.49f, 0}, far = {0.51f, 0};
  a.Place(qa);
  b.Place(near);
  EXPECT_TRUE(a.Collides(b));
  b.Place(far);
  EXPECT_FALSE(a.Collides(b));
}

// A mesh that fails to load is an error naming the model, the link and the
// file, from the robot and from the backend.
TEST(FclRobotTest, MeshThatFailsToLoadIsAnError) {
  const std::string dir = "primitives/baselines/testdata/";
  struct Case {
    std::string urdf, link, file;
    absl::StatusCode code;
  };
  for (const Case& c : {Case{"missing_mesh.urdf", "arm", "missing.stl", absl::StatusCode::kNotFound},
                        Case{"malformed_mesh.urdf", "base", "malformed.stl",
                             absl::StatusCode::kInvalidArgument}}) {
    RobotFiles files;
    files.urdf = dir + c.urdf;
    files.base_link = "base";
    files.tip_link = "arm";
    const absl::StatusOr<RobotModel> model = LoadRobotModel(files);
    ASSERT_TRUE(model.ok()) << model.status();
    const absl::Status s = FclRobot::Create(*model, Pose::Identity()).status();
    EXPECT_EQ(s.code(), c.code) << s;
    for (const std::string& word : {c.link, c.file}) {
      EXPECT_NE(s.message().find(word), std::string::npos) << s;
    }
  }
}

}  // namespace
}  // namespace vamrmp
