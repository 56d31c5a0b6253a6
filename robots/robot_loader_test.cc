// Loading robots from URDF + spheres + SRDF: what the model holds, and a
// clear error (naming the file and the link, joint or value) for each kind
// of bad input.
#include "robots/robot_loader.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gtest/gtest.h"
#include "robots/panda.h"
#include "robots/scalar_kinematics.h"
#include "robots/ur5.h"

namespace vamrmp {
namespace {

std::string TestData(const std::string& name) { return "robots/testdata/" + name; }

RobotFiles Arm() {
  RobotFiles f;
  f.urdf = TestData("arm.urdf");
  f.srdf = TestData("arm.srdf");
  f.group = "arm";
  return f;
}

bool Contains(const absl::Status& s, const std::string& text) {
  return std::string(s.message()).find(text) != std::string::npos;
}

std::set<std::pair<std::string, std::string>> PairNames(const RobotModel& m) {
  std::set<std::pair<std::string, std::string>> names;
  const RobotDescription& d = m.description();
  for (const auto& [a, b] : d.self_collision_pairs) {
    const std::string na = d.links[d.groups[a].frame].name, nb = d.links[d.groups[b].frame].name;
    names.insert({std::min(na, nb), std::max(na, nb)});
  }
  return names;
}

TEST(RobotLoaderTest, ArmStructure) {
  absl::StatusOr<RobotModel> m = LoadRobotModel(Arm());
  ASSERT_TRUE(m.ok()) << m.status();
  const RobotDescription& d = m->description();
  EXPECT_EQ(m->kind(), RobotKind::kArm);
  EXPECT_EQ(d.name, "test_arm");
  // Planning joints: the chain base -> tool (finger joints are off it).
  ASSERT_EQ(d.joint_names, (std::vector<std::string>{"j1", "j2", "j3", "j4"}));
  EXPECT_FLOAT_EQ(d.lower[1], -1.5f);
  EXPECT_FLOAT_EQ(d.upper[2], 0.2f);
  EXPECT_FLOAT_EQ(d.lower[3], -3.14159265f);  // continuous
  // The link above the base ("world") is not part of the model.
  EXPECT_EQ(d.FindLink("world"), -1);
  EXPECT_EQ(d.links[0].name, "base");
  const LinkInfo& twin = d.links[d.FindLink("twin")];
  EXPECT_EQ(twin.dof, 3);  // mimics j4
  EXPECT_DOUBLE_EQ(twin.multiplier, 0.01);
  EXPECT_DOUBLE_EQ(twin.offset, 0.02);
  const LinkInfo& finger = d.links[d.FindLink("finger")];
  EXPECT_EQ(finger.dof, -1);  // held at 0
  EXPECT_EQ(finger.fixed_value, 0.0);
  // Every sphere, grouped by link; meshes resolved next to the URDF.
  EXPECT_EQ(m->num_spheres(), 11u);
  EXPECT_EQ(m->num_groups(), 8u);
  const LinkInfo& l2 = d.links[d.FindLink("l2")];
  ASSERT_EQ(l2.meshes.size(), 1u);
  EXPECT_EQ(l2.meshes[0].path, "robots/testdata/meshes/l2.stl");
  EXPECT_DOUBLE_EQ(l2.meshes[0].scale[0], 0.001);
  // Pairs: not adjacent (tool_mount has no spheres: l4-tool are adjacent),
  // not on one body (tool is fixed to l4), not disabled (base-l2).
  const auto pairs = PairNames(*m);
  EXPECT_EQ(pairs.count({"base", "l1"}), 0u);     // adjacent
  EXPECT_EQ(pairs.count({"base", "l2"}), 0u);     // disabled in the SRDF
  EXPECT_EQ(pairs.count({"l4", "tool"}), 0u);     // one rigid body
  EXPECT_EQ(pairs.count({"finger", "tool"}), 0u);  // adjacent
  EXPECT_EQ(pairs.count({"base", "l3"}), 1u);
  // finger is held still, so it is on tool's (and l4's) body, which the
  // mimic joint of twin joins to twin's: adjacent; l3's body is joined to
  // that body by j4.
  EXPECT_EQ(pairs.count({"finger", "twin"}), 0u);
  EXPECT_EQ(pairs.count({"l3", "tool"}), 0u);
  EXPECT_EQ(pairs.count({"l1", "tool"}), 1u);
  EXPECT_EQ(pairs.count({"l2", "twin"}), 1u);
  EXPECT_EQ(pairs.count({"l2", "l4"}), 1u);
  // Group bounds hold their spheres.
  for (const SphereGroup& g : d.groups) {
    for (uint32_t i = g.begin; i < g.end; ++i) {
      const LinkSphere& s = d.spheres[i];
      EXPECT_EQ(s.frame, g.frame);
      EXPECT_LE((s.p_F - g.center_F).Norm() + s.radius, g.radius - 0.5f * kGroupBoundPad);
    }
  }
}

TEST(RobotLoaderTest, ChainAndJointListGroups) {
  RobotFiles f = Arm();
  f.group.clear();
  f.base_link = "l1";
  f.tip_link = "l3";
  absl::StatusOr<RobotModel> m = LoadRobotModel(f);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->description().joint_names, (std::vector<std::string>{"j2", "j3"}));
  EXPECT_EQ(m->description().links[0].name, "l1");
  f = Arm();
  f.group = "two";
  m = LoadRobotModel(f);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->description().joint_names, (std::vector<std::string>{"j1", "j2"}));
}

TEST(RobotLoaderTest, ShippedRobots) {
  absl::StatusOr<RobotModel> panda = LoadPanda();
  ASSERT_TRUE(panda.ok()) << panda.status();
  EXPECT_EQ(panda->dof(), 7u);
  EXPECT_EQ(panda->num_spheres(), 59u);
  // A group per link with spheres: link0..7, hand, two fingers.
  EXPECT_EQ(panda->num_groups(), 11u);
  const auto pairs = PairNames(*panda);
  // Every pair of the 11 links with spheres that panda.srdf does not
  // disable (34 of the 55); the ones it leaves are neither adjacent nor on
  // one body (link7, hand and fingers are one body; the SRDF disables all
  // their pairs).
  const std::set<std::pair<std::string, std::string>> expected = [] {
    std::set<std::pair<std::string, std::string>> e;
    const std::vector<std::string> low = {"panda_link0", "panda_link1", "panda_link2"};
    const std::vector<std::string> high = {"panda_link5", "panda_link6", "panda_link7",
                                           "panda_hand", "panda_leftfinger", "panda_rightfinger"};
    for (const std::string& a : low) {
      for (const std::string& b : high) {
        if (a == "panda_link2" && b == "panda_link6") continue;
        e.insert({std::min(a, b), std::max(a, b)});
      }
    }
    for (const char* b : {"panda_link7", "panda_hand", "panda_leftfinger", "panda_rightfinger"}) {
      e.insert({std::min<std::string>("panda_link5", b), std::max<std::string>("panda_link5", b)});
    }
    return e;
  }();
  EXPECT_EQ(pairs, expected);
  // The folded wrist: link5 against the hand is a real collision of
  // Franka's meshes and must be checked; adjacent links never are.
  EXPECT_EQ(pairs.count({"panda_hand", "panda_link5"}), 1u);
  EXPECT_EQ(pairs.count({"panda_link5", "panda_link7"}), 1u);
  EXPECT_EQ(pairs.count({"panda_link6", "panda_link7"}), 0u);
  EXPECT_EQ(pairs.count({"panda_hand", "panda_link7"}), 0u);
  EXPECT_EQ(pairs.count({"panda_leftfinger", "panda_rightfinger"}), 0u);
  EXPECT_FALSE(panda->description().links[panda->description().FindLink("panda_link3")]
                   .meshes.empty());
  absl::StatusOr<RobotModel> own = LoadPanda(PandaSpheres::kOwn50);
  ASSERT_TRUE(own.ok()) << own.status();
  EXPECT_EQ(own->num_spheres(), 50u);
  absl::StatusOr<RobotModel> ur5 = LoadUr5();
  ASSERT_TRUE(ur5.ok()) << ur5.status();
  EXPECT_EQ(ur5->dof(), 6u);
  EXPECT_EQ(ur5->description().links[0].name, "base_link");
  EXPECT_GT(ur5->num_spheres(), 20u);
}

struct BadCase {
  const char* what;
  RobotFiles files;
  std::vector<std::string> message;  // every part must appear
};

TEST(RobotLoaderTest, BadInputGetsAClearError) {
  std::vector<BadCase> cases;
  {
    RobotFiles f = Arm();
    f.urdf = TestData("no_such.urdf");
    cases.push_back({"missing URDF", f, {"no_such.urdf", "cannot read"}});
  }
  {
    RobotFiles f = Arm();
    f.srdf = TestData("no_such.srdf");
    cases.push_back({"missing SRDF", f, {"no_such.srdf"}});
  }
  {
    RobotFiles f = Arm();
    f.spheres_urdf = TestData("no_such_spheres.urdf");
    cases.push_back({"missing spheres", f, {"no_such_spheres.urdf"}});
  }
  {
    RobotFiles f;
    f.urdf = TestData("malformed.urdf");
    f.base_link = "a";
    f.tip_link = "a";
    cases.push_back({"malformed URDF", f, {"malformed.urdf", "not a valid URDF"}});
  }
  {
    RobotFiles f = Arm();
    f.srdf = TestData("malformed.srdf");
    cases.push_back({"malformed SRDF", f, {"malformed.srdf", "malformed XML"}});
  }
  {
    RobotFiles f;
    f.urdf = TestData("two_roots.urdf");
    f.base_link = "a";
    f.tip_link = "b";
    cases.push_back({"two roots", f, {"two_roots.urdf", "root"}});
  }
  {
    RobotFiles f;
    f.urdf = TestData("loop.urdf");
    f.base_link = "a";
    f.tip_link = "c";
    cases.push_back({"loop", f, {"loop.urdf", "loop", "'b'"}});
  }
  {
    RobotFiles f = Arm();
    f.spheres_urdf = TestData("unknown_link_spheres.urdf");
    cases.push_back({"sphere on unknown link", f, {"unknown_link_spheres.urdf", "'ghost'"}});
  }
  {
    RobotFiles f = Arm();
    f.spheres_urdf = TestData("negative_radius_spheres.urdf");
    cases.push_back(
        {"negative radius", f, {"negative_radius_spheres.urdf", "'l1'", "radius -0.02"}});
  }
  {
    RobotFiles f = Arm();
    f.group.clear();
    f.base_link = "l3";
    f.tip_link = "l1";
    cases.push_back({"tip not below base", f, {"arm.urdf", "'l1'", "not below", "'l3'"}});
  }
  {
    RobotFiles f = Arm();
    f.group.clear();
    f.base_link = "base";
    f.tip_link = "nowhere";
    cases.push_back({"unknown tip", f, {"arm.urdf", "'nowhere'"}});
  }
  {
    RobotFiles f = Arm();
    f.srdf = TestData("unknown_link.srdf");
    cases.push_back({"SRDF names an unknown link", f, {"unknown_link.srdf", "'elbow'"}});
  }
  {
    RobotFiles f = Arm();
    f.group = "hand";
    cases.push_back({"unknown group", f, {"arm.srdf", "'hand'", "arm, mixed, two"}});
  }
  {
    RobotFiles f = Arm();
    f.group = "mixed";
    cases.push_back({"unsupported group", f, {"'mixed'", "link"}});
  }
  {
    RobotFiles f = Arm();
    f.base_link = "base";
    cases.push_back({"chain and group", f, {"not both"}});
  }
  for (const BadCase& c : cases) {
    const absl::StatusOr<RobotModel> m = LoadRobotModel(c.files);
    ASSERT_FALSE(m.ok()) << c.what;
    for (const std::string& part : c.message) {
      EXPECT_TRUE(Contains(m.status(), part)) << c.what << ": " << m.status();
    }
  }
}

}  // namespace
}  // namespace vamrmp

namespace vamrmp {
namespace {

// Both answers occur: some random configurations of each shipped arm are
// free of self-collision and some are not (a pair that always collides
// would make every state invalid).
TEST(RobotLoaderTest, ShippedArmsHaveFreeAndCollidingStates) {
  std::mt19937 rng(3);
  for (const RobotModel& m : {PandaModel(), Ur5Model()}) {
    const RobotDescription& d = m.description();
    std::vector<int> hits(d.self_collision_pairs.size(), 0);
    int free = 0;
    constexpr int kSamples = 2000;
    std::vector<float> q(m.dof());
    std::vector<Vector3> s(m.num_spheres());
    for (int n = 0; n < kSamples; ++n) {
      for (std::size_t j = 0; j < m.dof(); ++j) {
        q[j] = std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
      }
      RobotSpheresScalar(m, q.data(), s.data(), nullptr);
      bool any = false;
      for (std::size_t p = 0; p < d.self_collision_pairs.size(); ++p) {
        const SphereGroup &a = d.groups[d.self_collision_pairs[p].first],
                          &b = d.groups[d.self_collision_pairs[p].second];
        bool hit = false;
        for (uint32_t i = a.begin; i < a.end && !hit; ++i) {
          for (uint32_t k = b.begin; k < b.end && !hit; ++k) {
            hit = (s[i] - s[k]).Norm() <= d.spheres[i].radius + d.spheres[k].radius;
          }
        }
        hits[p] += hit;
        any |= hit;
      }
      free += !any;
    }
    for (std::size_t p = 0; p < hits.size(); ++p) {
      if (hits[p] > kSamples / 2) {
        ADD_FAILURE() << m.name() << ": " << d.groups[d.self_collision_pairs[p].first].name << "-"
                      << d.groups[d.self_collision_pairs[p].second].name << " collides in "
                      << hits[p] << " of " << kSamples;
      }
    }
    std::printf("%s: %d of %d random states free of self-collision\n", m.name().c_str(), free,
                kSamples);
    EXPECT_GT(free, kSamples / 10) << m.name();
    EXPECT_LT(free, kSamples) << m.name();
  }
}

}  // namespace
}  // namespace vamrmp
