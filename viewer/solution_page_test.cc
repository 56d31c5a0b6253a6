#include "viewer/solution_page.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/escaping.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "experiments/scenarios.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "primitives/backends.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "robots/mount.h"
#include "robots/robot_loader.h"
#include "robots/robot_model.h"
#include "viewer/world_spheres.h"

namespace vamrmp {
namespace {

using ::testing::HasSubstr;

// The text after `"key":` up to the next `end` in the page's data.
std::string Field(const std::string& html, const std::string& key, char end) {
  const std::string tag = "\"" + key + "\":";
  const std::size_t at = html.find(tag);
  if (at == std::string::npos) return "";
  const std::size_t from = at + tag.size();
  return html.substr(from, html.find(end, from) - from);
}

std::vector<std::size_t> Numbers(const std::string& list) {  // "[1,2,3"
  std::vector<std::size_t> out;
  for (absl::string_view v : absl::StrSplit(list.substr(1), ',')) {
    std::size_t n = 0;
    EXPECT_TRUE(absl::SimpleAtoi(v, &n)) << v;
    out.push_back(n);
  }
  return out;
}

// The bytes of a base64 field of the page's data ("key":"..." then `end`).
std::string Bytes(const std::string& html, const std::string& key, char end = ',') {
  const std::string quoted = Field(html, key, end);
  std::string out;
  EXPECT_GE(quoted.size(), 2u) << key;
  EXPECT_TRUE(absl::Base64Unescape(quoted.substr(1, quoted.size() - 2), &out)) << key;
  return out;
}

// Little-endian 32-bit word k of `bytes`.
std::uint32_t Word(const std::string& bytes, std::size_t k) {
  std::uint32_t w = 0;
  for (int b = 0; b < 4; ++b) {
    w |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[4 * k + b])) << (8 * b);
  }
  return w;
}

// Little-endian 16-bit signed word k of `bytes` (the page's fixed point).
int Fixed(const std::string& bytes, std::size_t k) {
  const auto u = static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[2 * k]) |
                                            (static_cast<unsigned char>(bytes[2 * k + 1]) << 8));
  return static_cast<std::int16_t>(u);
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class SolutionPageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<Scenario> cage = MakeScenario({"cage", 4, /*obstacles=*/true});
    ASSERT_TRUE(cage.ok()) << cage.status();
    team_ = cage->team;
    // Straight start -> goal motions: some collide (robot-robot), some not.
    for (uint64_t seed = 1; seed <= 8 && (colliding_.empty() || free_.empty()); ++seed) {
      absl::StatusOr<Task> task = SampleTask(*cage, seed);
      ASSERT_TRUE(task.ok()) << task.status();
      absl::StatusOr<PathSet> paths = DiscretiseCompositeMotion(task->start, task->goal);
      ASSERT_TRUE(paths.ok()) << paths.status();
      absl::StatusOr<std::optional<Conflict>> c = Ss().FindFirstConflict(*paths);
      ASSERT_TRUE(c.ok());
      (c->has_value() ? colliding_ : free_) = *paths;
    }
    ASSERT_FALSE(colliding_.empty()) << "no colliding motion among the tasks";
    ASSERT_FALSE(free_.empty()) << "no conflict-free motion among the tasks";
  }

  ValidationBackend& Ss() {
    if (ss_ == nullptr) ss_ = *MakeValidationBackend("ss", team_);
    return *ss_;
  }

  std::shared_ptr<const Team> team_;
  std::unique_ptr<ValidationBackend> ss_;
  PathSet colliding_, free_;
};

TEST_F(SolutionPageTest, IsOneSelfContainedPage) {
  SolutionPageOptions o;
  o.title = "cage-4 </script> & <b>";
  absl::StatusOr<std::string> html = SolutionPageHtml(team_, free_, o);
  ASSERT_TRUE(html.ok()) << html.status();
  // Three scripts (data, three.js, viewer), closed once each: nothing the
  // page embeds ends a script early.
  EXPECT_EQ(Count(*html, "<script"), 3);
  EXPECT_EQ(Count(absl::AsciiStrToLower(*html), "</script"), 3);
  EXPECT_THAT(*html, HasSubstr("<title>cage-4 &lt;/script&gt; &amp; &lt;b&gt;</title>"));
  EXPECT_THAT(*html, HasSubstr("var VAMRMP_THREE="));
  EXPECT_THAT(*html, HasSubstr("@license")) << "three.js's licence comment is kept";
  // Nothing is fetched: no URLs to load scripts, styles or images from.
  EXPECT_FALSE(absl::StrContains(*html, "src=\"http"));
  EXPECT_FALSE(absl::StrContains(*html, "<link"));
  EXPECT_FALSE(absl::StrContains(*html, "@@VAMRMP_"));
}

TEST_F(SolutionPageTest, StoresEveryTimestepAndTheSphereCentres) {
  absl::StatusOr<std::string> html = SolutionPageHtml(team_, free_);
  ASSERT_TRUE(html.ok()) << html.status();
  const std::size_t T = MaxTimesteps(free_);
  const std::vector<std::size_t> frames = Numbers(Field(*html, "timesteps", ']'));
  ASSERT_EQ(frames.size(), T);
  for (std::size_t k = 0; k < T; ++k) ASSERT_EQ(frames[k], k);
  EXPECT_EQ(Field(*html, "conflict", ','), "null");
  EXPECT_EQ(Count(*html, "\"radii\":["), 4);

  double scale = 0;
  ASSERT_TRUE(absl::SimpleAtod(Field(*html, "scale", ','), &scale));
  const std::string fixed = Bytes(*html, "centers");
  std::size_t total = 0;
  for (std::size_t i = 0; i < team_->size(); ++i) total += team_->model(i).num_spheres();
  ASSERT_EQ(fixed.size(), T * total * 3 * 2);
  auto stored = [&](std::size_t frame, std::size_t k) {
    return Fixed(fixed, frame * total * 3 + k) * scale;
  };
  // Robot 2's spheres at a middle timestep, against WorldSphereCenters.
  const std::size_t t = T / 2;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < 2; ++i) offset += team_->model(i).num_spheres() * 3;
  const RobotModel& model = team_->model(2);
  const std::vector<float> p_W = WorldSphereCenters(
      model, team_->mount(2), absl::MakeConstSpan(free_[2].StateAt(t), model.dof()));
  for (std::size_t k = 0; k < p_W.size(); ++k) {
    EXPECT_NEAR(stored(t, offset + k), p_W[k], scale) << "coordinate " << k;
  }
}

TEST_F(SolutionPageTest, NamesTheFirstConflictOfFindFirstConflict) {
  absl::StatusOr<std::string> html = SolutionPageHtml(team_, colliding_);
  ASSERT_TRUE(html.ok()) << html.status();
  const std::optional<Conflict> c = *Ss().FindFirstConflict(colliding_);
  ASSERT_TRUE(c.has_value());
  EXPECT_THAT(*html, HasSubstr(absl::StrCat("\"conflict\":{\"t\":", c->t, ",\"robot_i\":",
                                            c->robot_i, ",\"robot_j\":", c->robot_j,
                                            ",\"frame\":", c->t, ",\"contacts\":[[")));
  EXPECT_EQ(Field(*html, "valid", ','), "false");
  // The contact spheres: of the two robots, and with a pair that touches.
  const std::string contacts = Field(*html, "contacts", '}');  // [[r,s],[r,s]]]
  std::vector<std::pair<int, std::size_t>> spheres;
  for (absl::string_view item : absl::StrSplit(contacts, "],[")) {
    const std::string digits = std::string(absl::StripAsciiWhitespace(
        absl::StrReplaceAll(item, {{"[", ""}, {"]", ""}})));
    const std::vector<std::string> rs = absl::StrSplit(digits, ',');
    ASSERT_EQ(rs.size(), 2u) << contacts;
    int r = 0;
    std::size_t sphere = 0;
    ASSERT_TRUE(absl::SimpleAtoi(rs[0], &r) && absl::SimpleAtoi(rs[1], &sphere)) << contacts;
    ASSERT_TRUE(r == c->robot_i || r == c->robot_j) << contacts;
    spheres.push_back({r, sphere});
  }
  auto centers = [&](int r) {
    return WorldSphereCenters(team_->model(r), team_->mount(r),
                              absl::MakeConstSpan(colliding_[r].StateAt(c->t),
                                                  team_->model(r).dof()));
  };
  const std::vector<float> pi = centers(c->robot_i), pj = centers(c->robot_j);
  double deepest = 1;
  for (const auto& [ri, a] : spheres) {
    for (const auto& [rj, b] : spheres) {
      if (ri != c->robot_i || rj != c->robot_j) continue;
      const double d = std::hypot(pi[3 * a] - pj[3 * b], pi[3 * a + 1] - pj[3 * b + 1],
                                  pi[3 * a + 2] - pj[3 * b + 2]);
      deepest = std::min(deepest, d - team_->model(ri).layout().sphere_radius[a] -
                                      team_->model(rj).layout().sphere_radius[b]);
    }
  }
  EXPECT_LE(deepest, 1e-6) << "no listed pair touches: " << contacts;
}

TEST_F(SolutionPageTest, ALongMotionKeepsEveryKthTimestepTheLastAndTheConflict) {
  SolutionPageOptions o;
  o.meshes = false;  // the budget counts sphere centres alone
  std::size_t total = 0;
  for (std::size_t i = 0; i < team_->size(); ++i) total += team_->model(i).num_spheres();
  o.max_stored_coordinates = 3 * total * 50;  // 50 frames
  absl::StatusOr<std::string> html = SolutionPageHtml(team_, colliding_, o);
  ASSERT_TRUE(html.ok()) << html.status();
  const std::vector<std::size_t> frames = Numbers(Field(*html, "timesteps", ']'));
  const std::size_t T = MaxTimesteps(colliding_);
  const Conflict c = **Ss().FindFirstConflict(colliding_);
  ASSERT_LE(frames.size(), 51u);
  EXPECT_GE(frames.size(), 40u);
  EXPECT_EQ(frames.front(), 0u);
  EXPECT_EQ(frames.back(), T - 1);
  for (std::size_t k = 1; k < frames.size(); ++k) ASSERT_LT(frames[k - 1], frames[k]);
  const auto at = std::find(frames.begin(), frames.end(), c.t);
  ASSERT_NE(at, frames.end()) << "the conflict's timestep is kept";
  EXPECT_THAT(*html,
              HasSubstr(absl::StrCat(",\"frame\":", at - frames.begin(), ",\"contacts\":")));
}

// Each mesh file once, every robot's parts, and the pose of each link with
// meshes at every frame: the spheres on that link, placed by the stored
// (double-precision, LinkPoses) pose, land where the SIMD FK puts them.
TEST_F(SolutionPageTest, StoresTheCollisionMeshesAndTheLinkPoses) {
  absl::StatusOr<std::string> html = SolutionPageHtml(team_, free_);
  ASSERT_TRUE(html.ok()) << html.status();
  const RobotDescription& d = team_->model(0).description();
  std::set<std::string> files;
  std::vector<int> slot_links;
  std::size_t parts = 0;
  for (std::size_t l = 0; l < d.links.size(); ++l) {
    for (const CollisionMesh& m : d.links[l].meshes) files.insert(m.path);
    parts += d.links[l].meshes.size();
    if (!d.links[l].meshes.empty()) slot_links.push_back(static_cast<int>(l));
  }
  ASSERT_GE(files.size(), 9u) << "Franka's meshes: link0-7, hand, finger";
  EXPECT_GT(parts, files.size()) << "the finger's file serves both fingers";
  EXPECT_EQ(Count(*html, "{\"v\":\""), static_cast<int>(files.size()));
  EXPECT_EQ(Count(*html, absl::StrCat("\"slots\":", slot_links.size(), ",\"parts\":[[")), 4);
  // The first mesh: whole triangles over its own vertices.
  const std::string v = Bytes(*html, "v"), t = Bytes(*html, "t", '}');
  ASSERT_EQ(v.size() % 12, 0u);
  ASSERT_EQ(t.size() % 12, 0u);
  ASSERT_GT(t.size(), 0u);
  for (std::size_t k = 0; k < t.size() / 4; ++k) {
    ASSERT_LT(Word(t, k), v.size() / 12);
  }

  const std::string poses = Bytes(*html, "poses");
  const std::size_t T = MaxTimesteps(free_), slots = 4 * slot_links.size();
  ASSERT_EQ(poses.size(), T * slots * 12 * 2);
  double scale = 0, rotation_scale = 0;
  ASSERT_TRUE(absl::SimpleAtod(Field(*html, "scale", ','), &scale));
  ASSERT_TRUE(absl::SimpleAtod(Field(*html, "rotationScale", ','), &rotation_scale));
  auto entry = [&](std::size_t k) {  // in metres or as a rotation entry
    return Fixed(poses, k) * (k % 12 < 9 ? rotation_scale : scale);
  };
  const std::size_t frame = T / 2, robot = 2;
  const RobotModel& model = team_->model(robot);
  const std::vector<float> p_W = WorldSphereCenters(
      model, team_->mount(robot), absl::MakeConstSpan(free_[robot].StateAt(frame), model.dof()));
  std::size_t checked = 0;
  for (std::size_t slot = 0; slot < slot_links.size(); ++slot) {
    const std::size_t at = (frame * slots + robot * slot_links.size() + slot) * 12;
    for (std::size_t s = 0; s < d.spheres.size(); ++s) {
      if (d.spheres[s].frame != slot_links[slot]) continue;
      const Vector3& p = d.spheres[s].p_F;
      for (int r = 0; r < 3; ++r) {
        const double x = entry(at + 3 * r) * p.x + entry(at + 3 * r + 1) * p.y +
                         entry(at + 3 * r + 2) * p.z + entry(at + 9 + r);
        // The rounding of the 16-bit entries: half a unit of each, times |p|.
        EXPECT_NEAR(x, p_W[3 * s + r], scale + 0.5 * rotation_scale * 0.3)
            << "sphere " << s << " of link " << slot_links[slot];
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 40u);
}

TEST_F(SolutionPageTest, MeshesCanBeLeftOut) {
  SolutionPageOptions o;
  o.meshes = false;
  absl::StatusOr<std::string> html = SolutionPageHtml(team_, free_, o);
  ASSERT_TRUE(html.ok()) << html.status();
  EXPECT_EQ(Count(*html, "{\"v\":"), 0);
  EXPECT_EQ(Count(*html, "\"slots\":0,\"parts\":[]"), 4);
  EXPECT_THAT(*html, HasSubstr("\"poses\":\"\",\"meshNote\":\"\""));
  o.meshes = true;
  o.max_mesh_triangles = 10;  // far fewer than Franka's meshes have
  html = SolutionPageHtml(team_, free_, o);
  ASSERT_TRUE(html.ok()) << html.status();
  EXPECT_EQ(Count(*html, "{\"v\":"), 0);
  EXPECT_THAT(*html, HasSubstr("Meshes left out: "));
  EXPECT_THAT(*html, HasSubstr("max_mesh_triangles (10)"));
}

TEST(SolutionPageMeshTest, AMeshThatDoesNotLoadIsAnErrorNamingIt) {
  const std::string dir = ::testing::TempDir();
  const std::string urdf = dir + "/missing_mesh.urdf";
  std::ofstream(urdf) << R"(<?xml version="1.0"?>
<robot name="two_links">
  <link name="base"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="arm">
    <collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><geometry><mesh filename="meshes/missing.stl"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";
  RobotFiles files;
  files.urdf = urdf;
  absl::StatusOr<RobotModel> model = LoadRobotModel(files);
  ASSERT_TRUE(model.ok()) << model.status();
  absl::StatusOr<std::shared_ptr<const Team>> team = Team::Create({{*model, Mount()}}, {});
  ASSERT_TRUE(team.ok()) << team.status();
  absl::StatusOr<RobotPath> path = RobotPath::FromStates(1, {0.0f, 0.5f});
  ASSERT_TRUE(path.ok()) << path.status();
  const absl::Status s = SolutionPageHtml(*team, {*path}).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kNotFound) << s;
  EXPECT_THAT(s.message(), HasSubstr("robot 0 (two_links), link 'arm'"));
  EXPECT_THAT(s.message(), HasSubstr("missing.stl"));
  SolutionPageOptions o;
  o.meshes = false;
  EXPECT_TRUE(SolutionPageHtml(*team, {*path}, o).ok()) << "and the spheres alone still draw";
}

TEST_F(SolutionPageTest, RejectsPathsThatDoNotFitTheTeam) {
  PathSet three(free_.begin(), free_.begin() + 3);
  EXPECT_THAT(SolutionPageHtml(team_, three).status().message(),
              HasSubstr("3 paths given for a team of 4 robots"));
  PathSet bad = free_;
  bad[1].MutableStateAt(2)[3] = std::numeric_limits<float>::quiet_NaN();
  const absl::Status s = SolutionPageHtml(team_, bad).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("path of robot 1: path state 2, coordinate 3 is nan"));
  EXPECT_FALSE(SolutionPageHtml(nullptr, free_).ok());
}

}  // namespace
}  // namespace vamrmp
