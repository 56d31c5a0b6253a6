// Differential tests of the validation primitives: every MV variant and FFC
// of the "vamrmp" and "ss" backends against a brute-force evaluation of
// every relation at every timestep, on random motions of random teams; a
// straight motion is also validated from its endpoints, which must give the
// path form's answer and effort exactly (a single robot's, with certified
// windows, the answer and at most the effort).

#include "primitives/motion_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "gtest/gtest.h"
#include "primitives/baselines/sequential_sphere.h"
#include "primitives/testing/brute_force.h"
#include "robots/kinematics.h"
#include "robots/panda.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace {

using testing_internal::BruteForce;
using testing_internal::BruteForceResult;

// Sanitizer builds run a tenth of the cases (and expect a tenth of the
// counts that show both answers occur).
#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 10;
#else
constexpr int kScale = 1;
#endif

enum class TeamKind { kPandas, kMobile, kFlying, kMixed };

Environment TestEnvironment() {
  Environment env;
  // Posts, a floating ball, a low block and a slanted bar: every shape type.
  for (const float x : {-0.55f, 0.55f}) {
    EXPECT_TRUE(env.AddCylinder({{x, x, 0.0f}, {x, x, 1.6f}, 0.03f}).ok());
  }
  EXPECT_TRUE(env.AddSphere({{0.0f, 0.0f, 0.9f}, 0.08f}).ok());
  EXPECT_TRUE(env.AddCuboid({Pose::FromRpy(0, 0, 0.3f, {0.0f, 0.0f, 0.05f}), {0.15f, 0.1f, 0.05f}})
                  .ok());
  EXPECT_TRUE(env.AddCapsule({{-0.4f, 0.5f, 0.5f}, {0.4f, 0.6f, 0.7f}, 0.02f}).ok());
  return env;
}

// Pandas on a circle facing its centre, alternately on the floor and hanging
// from a ceiling; discs in the plane; balls in a box; or a mix.
std::shared_ptr<const Team> MakeTeam(TeamKind kind, int n) {
  std::vector<TeamMember> robots;
  const RobotModel disc = *MobileSphereModel(0.2f, {-1.5f, -1.5f}, {1.5f, 1.5f});
  const RobotModel ball = *FlyingSphereModel(0.1f, {-1, -1, 0}, {1, 1, 1.2f});
  for (int i = 0; i < n; ++i) {
    TeamKind k = kind;
    if (kind == TeamKind::kMixed) k = i % 3 == 0 ? TeamKind::kPandas : (i % 3 == 1 ? TeamKind::kFlying : TeamKind::kMobile);
    switch (k) {
      case TeamKind::kPandas: {
        const float a = 2 * kPi * i / std::max(n, 1);
        const Vector3 p{0.75f * std::cos(a), 0.75f * std::sin(a), i % 2 ? 1.5f : 0.0f};
        robots.push_back({PandaModel(), i % 2 ? Mount::Ceiling(p, a + kPi) : Mount::Floor(p, a + kPi)});
        break;
      }
      case TeamKind::kMobile:
        robots.push_back({disc, Mount()});
        break;
      default:
        robots.push_back({ball, Mount()});
        break;
    }
  }
  return *Team::Create(std::move(robots), TestEnvironment());
}

std::vector<float> RandomConfig(const RobotModel& m, std::mt19937& rng) {
  std::vector<float> q(m.dof());
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = std::uniform_real_distribution<float>(m.description().lower[j],
                                                 m.description().upper[j])(rng);
  }
  return q;
}

std::vector<float> Near(const RobotModel& m, const std::vector<float>& q, float step,
                        std::mt19937& rng) {
  std::vector<float> r = q;
  for (std::size_t j = 0; j < r.size(); ++j) {
    r[j] = std::clamp(r[j] + std::uniform_real_distribution<float>(-step, step)(rng),
                      m.description().lower[j], m.description().upper[j]);
  }
  return r;
}

float Step(const RobotModel& m) { return m.kind() == RobotKind::kPanda ? 0.35f : 0.4f; }

// A straight motion by its endpoints, per robot (empty for other paths).
struct Endpoints {
  std::vector<std::vector<float>> a, b;
  bool empty() const { return a.empty(); }
  static std::vector<float> Concatenated(const std::vector<std::vector<float>>& q) {
    std::vector<float> c;
    for (const auto& qi : q) c.insert(c.end(), qi.begin(), qi.end());
    return c;
  }
};

// Either one composite straight-line motion (its endpoints in *ends), or
// independent multi-segment paths of different lengths (padding), or a
// zero-length motion (endpoints too).
PathSet RandomPaths(const Team& team, std::mt19937& rng, int style, Endpoints* ends) {
  const std::size_t n = team.size();
  *ends = {};
  if (style == 0 || style == 2) {
    for (std::size_t i = 0; i < n; ++i) {
      ends->a.push_back(RandomConfig(team.model(i), rng));
      ends->b.push_back(style == 2 ? ends->a.back()
                                   : Near(team.model(i), ends->a.back(), Step(team.model(i)), rng));
    }
    return *DiscretiseCompositeMotion(ends->a, ends->b);
  }
  PathSet paths;
  for (std::size_t i = 0; i < n; ++i) {
    const RobotModel& m = team.model(i);
    RobotPath p(static_cast<int>(m.dof()));
    std::vector<float> q = RandomConfig(m, rng);
    p.Append(q.data());
    const int segments = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int s = 0; s < segments; ++s) {
      const std::vector<float> next = Near(m, q, Step(m), rng);
      p.AppendMotion(next.data(), MotionTimesteps(q, next));
      q = next;
    }
    paths.push_back(std::move(p));
  }
  return paths;
}

struct Backends {
  std::unique_ptr<ValidationBackend> vamrmp, ss;
};

// The endpoint form of MotionValidation against the path form: the same
// answer and the same effort, executed and available.
void ExpectEndpointFormAgrees(ValidationBackend& backend, const Endpoints& ends,
                              const MvOptions& o, bool path_answer, const Effort& path_effort,
                              const std::string& what) {
  if (ends.empty()) return;
  Effort e;
  const absl::StatusOr<bool> got = backend.MotionValidation(
      Endpoints::Concatenated(ends.a), Endpoints::Concatenated(ends.b), o, &e);
  ASSERT_TRUE(got.ok()) << got.status();
  ASSERT_EQ(*got, path_answer) << what << " " << backend.name() << " endpoints "
                               << MvOrderName(o.order) << "/" << PackingName(o.packing)
                               << " env=" << o.check_environment
                               << " early=" << o.early_termination;
  ASSERT_EQ(e.available, path_effort.available) << what << " " << backend.name() << " endpoints";
  // Certified windows (vamrmp; combined, rake, early) grow from the
  // endpoints, the path form from the states: the same answer, not always
  // the same states skipped.
  if (backend.name() == "vamrmp" && CertifiedWindows() && o.order == MvOrder::kCombined &&
      o.packing == Packing::kRake && o.early_termination) {
    ASSERT_LE(e.executed, e.available) << what << " endpoints";
  } else {
    ASSERT_EQ(e.executed, path_effort.executed) << what << " " << backend.name() << " endpoints";
  }
}

void ExpectAgreesWithBruteForce(const Team& team, Backends& b, const PathSet& paths,
                                const Endpoints& ends, const BruteForceResult& ref,
                                const std::string& what) {
  const std::size_t n = team.size();
  const std::size_t t_max = MaxTimesteps(paths);
  for (const bool check_env : {true, false}) {
    for (const bool early : {true, false}) {
      for (const MvOrder order : {MvOrder::kCombined, MvOrder::kHierarchical}) {
        for (const Packing packing : {Packing::kRake, Packing::kLinear}) {
          MvOptions o{order, packing, check_env, early};
          Effort e;
          const absl::StatusOr<bool> got = b.vamrmp->MotionValidation(paths, o, &e);
          ASSERT_TRUE(got.ok()) << got.status();
          ASSERT_EQ(*got, ref.valid(check_env))
              << what << " vamrmp " << MvOrderName(order) << "/" << PackingName(packing)
              << " env=" << check_env << " early=" << early;
          const uint64_t available = t_max * ((check_env ? n : 0) + n * (n - 1) / 2);
          ASSERT_EQ(e.available, available);
          ASSERT_LE(e.executed, available);
          if (!early) {
            ASSERT_EQ(e.executed, available) << "exhaustive checks everything";
          }
          ASSERT_NO_FATAL_FAILURE(ExpectEndpointFormAgrees(*b.vamrmp, ends, o, *got, e, what));
        }
      }
      const MvOptions o{MvOrder::kCombined, Packing::kRake, check_env, early};
      Effort e;
      const absl::StatusOr<bool> ss = b.ss->MotionValidation(paths, o, &e);
      ASSERT_TRUE(ss.ok());
      ASSERT_EQ(*ss, ref.valid(check_env)) << what << " ss env=" << check_env;
      if (!early) {
        ASSERT_EQ(e.executed, e.available);
      }
      ASSERT_NO_FATAL_FAILURE(ExpectEndpointFormAgrees(*b.ss, ends, o, *ss, e, what));
    }
  }
  for (ValidationBackend* backend : {b.vamrmp.get(), b.ss.get()}) {
    Effort e;
    const auto c = backend->FindFirstConflict(paths, &e);
    ASSERT_TRUE(c.ok());
    ASSERT_EQ(c->has_value(), ref.first_conflict.has_value()) << what << " " << backend->name();
    if (ref.first_conflict) {
      ASSERT_EQ(**c, *ref.first_conflict) << what << " " << backend->name() << ": got "
                                          << ToString(**c) << ", expected "
                                          << ToString(*ref.first_conflict);
    }
    ASSERT_LE(e.executed, e.available);
  }
}

bool RobotPathFree(const Team& team, int robot, const RobotPath& path) {
  for (std::size_t t = 0; t < path.size(); ++t) {
    if (testing_internal::EnvironmentOrSelfCollides(
            team, robot, testing_internal::SpheresAt(team, robot, path.StateAt(t)))) {
      return false;
    }
  }
  return true;
}

// The single-robot motion check from endpoints: robot i's own straight
// motion (its own MotionTimesteps, not the composite T), against the path
// form on its discretisation and the brute force. Returns the answer.
bool ExpectRobotEndpointFormAgrees(const Team& team, Backends& b, const Endpoints& ends, int robot,
                                   const std::string& what) {
  const RobotPath alone = (*DiscretiseCompositeMotion({ends.a[robot]}, {ends.b[robot]}))[0];
  const bool expected = RobotPathFree(team, robot, alone);
  for (ValidationBackend* backend : {b.vamrmp.get(), b.ss.get()}) {
    Effort from_path, from_ends;
    const absl::StatusOr<bool> p = backend->RobotMotionValid(robot, alone, &from_path);
    const absl::StatusOr<bool> e =
        backend->RobotMotionValid(robot, ends.a[robot], ends.b[robot], &from_ends);
    EXPECT_TRUE(p.ok() && e.ok()) << what << " " << backend->name();
    EXPECT_EQ(*p, expected) << what << " " << backend->name() << " robot path";
    EXPECT_EQ(*e, expected) << what << " " << backend->name() << " robot endpoints";
    EXPECT_EQ(from_ends.available, from_path.available) << what << " " << backend->name();
    // Certified windows skip states (and check them in another order).
    if (backend == b.vamrmp.get() && CertifiedWindows()) {
      EXPECT_LE(from_ends.executed, from_ends.available) << what;
    } else {
      EXPECT_EQ(from_ends.executed, from_path.executed) << what << " " << backend->name();
    }
  }
  return expected;
}

// One robot's straight motion a -> b (discretised: `path`) with certified
// windows off and on: the same answer (and the brute force's, when
// `brute_force`), the same effort available, no more executed than that.
struct WindowsOnAndOff {
  bool valid = false;
  Effort certified, every;
};
void RunWindowsOnAndOff(const Team& team, ValidationBackend& backend, int robot,
                        const std::vector<float>& a, const std::vector<float>& b,
                        const RobotPath& path, bool brute_force, int c, WindowsOnAndOff* out) {
  SetCertifiedWindows(false);
  const bool exact = *backend.RobotMotionValid(robot, a, b, &out->every);
  SetCertifiedWindows(true);
  out->valid = *backend.RobotMotionValid(robot, a, b, &out->certified);
  ASSERT_EQ(out->valid, exact) << "case " << c << ", " << path.size() << " timesteps";
  if (brute_force) {
    ASSERT_EQ(out->valid, RobotPathFree(team, robot, path)) << "case " << c;
  }
  ASSERT_EQ(out->certified.available, out->every.available);
  ASSERT_LE(out->certified.executed, out->certified.available);
}

// Certified windows (the default) against every timestep checked, on
// single-robot straight motions of every robot kind, short and long,
// through the test environment: the same answers as the brute force; and
// windows are certified (states skipped) on most valid motions longer than
// two batches.
TEST(MotionValidationTest, CertifiedWindowsGiveTheExactAnswer) {
  std::mt19937 rng(11);
  for (const TeamKind kind : {TeamKind::kPandas, TeamKind::kMobile, TeamKind::kFlying}) {
    const std::shared_ptr<const Team> team = MakeTeam(kind, 2);
    auto backend = MakeVamrmpBackend(team);
    int valid = 0, invalid = 0, valid_long = 0, skipping = 0;
    for (int c = 0; c < 3000 / kScale; ++c) {
      const int robot = c % 2;
      const RobotModel& m = team->model(robot);
      const std::vector<float> a = RandomConfig(m, rng);
      // Lengths from a few timesteps to the whole range.
      const float scale = std::uniform_real_distribution<float>(-3, 1.5f)(rng);
      const float step = Step(m) * std::pow(4.0f, scale);
      const std::vector<float> b = Near(m, a, step, rng);
      const RobotPath path = (*DiscretiseCompositeMotion({a}, {b}))[0];
      WindowsOnAndOff run;
      ASSERT_NO_FATAL_FAILURE(
          RunWindowsOnAndOff(*team, *backend, robot, a, b, path, c % 3 == 0, c, &run));
      const bool got = run.valid;
      const Effort& certified = run.certified;
      const Effort& every = run.every;
      (got ? valid : invalid)++;
      // Only a motion longer than two batches has states to skip (the first
      // batch is checked whole), so the share is taken over those: at both
      // widths, 78-87% of them skip (kBatchWidth 8 and 16).
      if (got && path.size() > 2 * kBatchWidth) {
        ++valid_long;
        if (certified.executed < every.executed) ++skipping;
      }
    }
    EXPECT_GT(valid, 100 / kScale) << static_cast<int>(kind);
    EXPECT_GT(invalid, 100 / kScale) << static_cast<int>(kind);
    EXPECT_GT(valid_long, 50 / kScale) << static_cast<int>(kind);
    EXPECT_GT(skipping, valid_long / 2) << static_cast<int>(kind);
  }
}

// One robot's long straight motions (at least a batch of coarse windows of 21
// timesteps: two levels of windows, motion_validation.cc), windows
// on against off and the brute force. One level checks every window's
// middle, at least a seventh of the timesteps; two levels skip more on a
// motion with room to spare, so some valid motions here check fewer. The
// lengths grow with the batch width, as the motions with two levels do. At
// W = 16 (a batch of coarse windows: 336 timesteps) the flying robot's
// motions within its bounds hardly reach two levels (at most 374 timesteps
// here; 15 of 1500 motions that long), so it is left out there.
TEST(MotionValidationTest, TwoLevelWindowsGiveTheExactAnswerOnLongMotions) {
  std::mt19937 rng(13);
  constexpr float kWidthScale = static_cast<float>(kBatchWidth) / 8;
  std::vector<TeamKind> kinds = {TeamKind::kPandas, TeamKind::kMobile};
  if (kBatchWidth == 8) kinds.push_back(TeamKind::kFlying);
  for (const TeamKind kind : kinds) {
    const std::shared_ptr<const Team> team = MakeTeam(kind, 2);
    auto backend = MakeVamrmpBackend(team);
    int valid = 0, invalid = 0, below_one_level = 0;
    for (int c = 0; c < 1500 / kScale; ++c) {
      const int robot = c % 2;
      const RobotModel& m = team->model(robot);
      const std::vector<float> a = RandomConfig(m, rng);
      const float step =
          Step(m) * kWidthScale * std::uniform_real_distribution<float>(1.5f, 8)(rng);
      const std::vector<float> b = Near(m, a, step, rng);
      const RobotPath path = (*DiscretiseCompositeMotion({a}, {b}))[0];
      if (path.size() - 1 < kBatchWidth * 21) continue;  // one level of windows
      WindowsOnAndOff run;
      ASSERT_NO_FATAL_FAILURE(
          RunWindowsOnAndOff(*team, *backend, robot, a, b, path, c % 3 == 0, c, &run));
      (run.valid ? valid : invalid)++;
      if (run.valid && 7 * run.certified.executed < path.size()) ++below_one_level;
    }
    EXPECT_GT(valid, 50 / kScale) << static_cast<int>(kind);
    EXPECT_GT(invalid, 50 / kScale) << static_cast<int>(kind);
    EXPECT_GT(below_one_level, valid / 4) << static_cast<int>(kind);
  }
}

// The same for teams: composite motions (from endpoints and as paths, the
// path form growing from the states) with robot pairs grown on both sides,
// and prioritized motions, windows on against off and the brute force.
TEST(MotionValidationTest, CertifiedWindowsGiveTheExactAnswerForTeams) {
  std::mt19937 rng(12);
  for (const auto& [kind, n] : {std::pair{TeamKind::kPandas, 3}, std::pair{TeamKind::kMixed, 4},
                                std::pair{TeamKind::kMobile, 6}}) {
    const std::shared_ptr<const Team> team = MakeTeam(kind, n);
    auto backend = MakeVamrmpBackend(team);
    int valid = 0, invalid = 0, skipping = 0;
    for (int c = 0; c < 1500 / kScale; ++c) {
      Endpoints ends;
      const PathSet paths = RandomPaths(*team, rng, c % 2, &ends);
      const bool check_env = c % 3 != 0;
      const MvOptions o{MvOrder::kCombined, Packing::kRake, check_env, true};
      Effort every, certified;
      SetCertifiedWindows(false);
      const bool exact = *backend->MotionValidation(paths, o, &every);
      SetCertifiedWindows(true);
      const bool got = *backend->MotionValidation(paths, o, &certified);
      ASSERT_EQ(got, exact) << "case " << c << ", " << MaxTimesteps(paths) << " timesteps";
      if (c % 4 == 0) {
        ASSERT_EQ(got, BruteForce(*team, paths).valid(check_env)) << "case " << c;
      }
      ASSERT_EQ(certified.available, every.available);
      ASSERT_LE(certified.executed, certified.available);
      if (!ends.empty()) {
        const std::vector<float> a = Endpoints::Concatenated(ends.a);
        const std::vector<float> b = Endpoints::Concatenated(ends.b);
        ASSERT_EQ(*backend->MotionValidation(a, b, o), exact) << "case " << c << " endpoints";
      }
      // Robot 0 against the others' paths, from a later timestep.
      std::vector<int> others;
      std::vector<const RobotPath*> others_paths;
      for (int j = 1; j < n; ++j) {
        others.push_back(j);
        others_paths.push_back(&paths[j]);
      }
      SetCertifiedWindows(false);
      const bool prio_exact =
          *backend->PrioritizedMotionValid(0, paths[0], c % 7, others, others_paths, check_env);
      SetCertifiedWindows(true);
      ASSERT_EQ(*backend->PrioritizedMotionValid(0, paths[0], c % 7, others, others_paths,
                                                 check_env),
                prio_exact)
          << "case " << c << " prioritized";
      (got ? valid : invalid)++;
      if (got && certified.executed < every.executed) ++skipping;
    }
    EXPECT_GT(valid, 50 / kScale) << static_cast<int>(kind);
    EXPECT_GT(invalid, 50 / kScale) << static_cast<int>(kind);
    EXPECT_GT(skipping, valid / 4) << static_cast<int>(kind);
  }
}

// Single-robot motion validity and the prioritized variant, against the
// brute force restricted to the relations they cover.
void ExpectVariantsAgree(const Team& team, Backends& b, const PathSet& paths, std::mt19937& rng) {
  const int n = static_cast<int>(team.size());
  const int robot = std::uniform_int_distribution<int>(0, n - 1)(rng);
  const bool env_free = RobotPathFree(team, robot, paths[robot]);
  for (ValidationBackend* backend : {b.vamrmp.get(), b.ss.get()}) {
    ASSERT_EQ(*backend->RobotMotionValid(robot, paths[robot]), env_free) << backend->name();
    ASSERT_EQ(*backend->StateValid(robot, absl::MakeConstSpan(paths[robot].StateAt(0),
                                                              team.dimensions()[robot])),
              !testing_internal::EnvironmentOrSelfCollides(
                  team, robot, testing_internal::SpheresAt(team, robot, paths[robot].StateAt(0))));
  }
  // The robot's path starts at t0 while the others' paths run from 0.
  std::vector<int> others;
  std::vector<const RobotPath*> others_paths;
  for (int j = 0; j < n; ++j) {
    if (j != robot && rng() % 2) {
      others.push_back(j);
      others_paths.push_back(&paths[j]);
    }
  }
  const std::size_t t0 = std::uniform_int_distribution<std::size_t>(0, 20)(rng);
  for (const bool check_env : {true, false}) {
    bool expected = true;
    for (std::size_t t = 0; t < paths[robot].size() && expected; ++t) {
      const auto s = testing_internal::SpheresAt(team, robot, paths[robot].StateAt(t));
      if (check_env && testing_internal::EnvironmentOrSelfCollides(team, robot, s)) expected = false;
      for (std::size_t k = 0; k < others.size() && expected; ++k) {
        const auto o = testing_internal::SpheresAt(team, others[k], paths[others[k]].StateAt(t0 + t));
        if (testing_internal::RobotsCollide(s, o)) expected = false;
      }
    }
    for (ValidationBackend* backend : {b.vamrmp.get(), b.ss.get()}) {
      const auto got = backend->PrioritizedMotionValid(robot, paths[robot], t0, others,
                                                       others_paths, check_env);
      ASSERT_TRUE(got.ok()) << got.status();
      ASSERT_EQ(*got, expected) << backend->name() << " prioritized, env=" << check_env;
    }
  }
}

struct Shard {
  TeamKind kind;
  std::vector<int> sizes;
  int cases;
};

void RunShard(const Shard& shard, uint32_t seed) {
  std::mt19937 rng(seed);
  int valid = 0, total = 0, endpoint_cases = 0, endpoint_valid = 0, robot_valid = 0, robot_total = 0;
  for (const int n : shard.sizes) {
    const std::shared_ptr<const Team> team = MakeTeam(shard.kind, n);
    Backends b{MakeVamrmpBackend(team), MakeSequentialSphereBackend(team)};
    const int cases = std::max(1, shard.cases / static_cast<int>(shard.sizes.size()) / kScale);
    for (int c = 0; c < cases; ++c) {
      Endpoints ends;
      const PathSet paths = RandomPaths(*team, rng, c % 5 == 4 ? 2 : c % 2, &ends);
      const std::string what = "n=" + std::to_string(n) + " case " + std::to_string(c);
      const BruteForceResult ref = BruteForce(*team, paths);
      ASSERT_NO_FATAL_FAILURE(ExpectAgreesWithBruteForce(*team, b, paths, ends, ref, what));
      if (!ends.empty()) {
        ++endpoint_cases;
        endpoint_valid += ref.valid(true);
        const int robot = static_cast<int>(c % n);
        robot_valid += ExpectRobotEndpointFormAgrees(*team, b, ends, robot, what);
        ++robot_total;
        ASSERT_FALSE(::testing::Test::HasFailure());
      }
      if (c % 4 == 0) {
        ASSERT_NO_FATAL_FAILURE(ExpectVariantsAgree(*team, b, paths, rng));
      }
      valid += ref.valid(true);
      ++total;
    }
  }
  // Both answers must occur, or the test would not tell a broken primitive
  // from a constant one.
  EXPECT_GT(valid, 0) << "no valid motion among " << total;
  EXPECT_LT(valid, total) << "no invalid motion among " << total;
  EXPECT_GT(endpoint_valid, 0) << "no valid straight motion among " << endpoint_cases;
  EXPECT_LT(endpoint_valid, endpoint_cases) << "no invalid straight motion among " << endpoint_cases;
  EXPECT_GT(robot_valid, 0) << "no valid single-robot motion among " << robot_total;
  EXPECT_LT(robot_valid, robot_total) << "no invalid single-robot motion among " << robot_total;
}

// 10,000 motions in all.
TEST(MotionValidationTest, SmallPandaTeams) { RunShard({TeamKind::kPandas, {1, 2, 3, 4}, 2400}, 1); }
TEST(MotionValidationTest, LargePandaTeams) { RunShard({TeamKind::kPandas, {6, 8, 16}, 300}, 2); }
TEST(MotionValidationTest, MobileTeams) { RunShard({TeamKind::kMobile, {1, 2, 4, 8, 16}, 2500}, 3); }
TEST(MotionValidationTest, FlyingTeams) { RunShard({TeamKind::kFlying, {2, 5, 9, 16}, 2500}, 4); }
TEST(MotionValidationTest, MixedTeams) { RunShard({TeamKind::kMixed, {3, 6, 12}, 2300}, 5); }

// The backend pairs the FK of consecutive batches where that was measured
// to pay (AVX-512 on some CPUs) and not elsewhere: both ways give the brute
// force's answers on this CPU, whichever it is (paired = two single FKs
// where the pair cannot run in one pass: the batch bookkeeping is what is
// tested then).
TEST(MotionValidationTest, PairedAndUnpairedFkGiveTheSameAnswers) {
  for (const PairedFk mode : {PairedFk::kAlways, PairedFk::kNever}) {
    SetPairedFkForTest(mode);
    RunShard({TeamKind::kPandas, {1, 2, 4}, 600}, 6);
    RunShard({TeamKind::kMixed, {3, 6}, 400}, 7);
  }
  SetPairedFkForTest(PairedFk::kAsMeasured);
}

TEST(MotionValidationTest, RejectsMalformedInput) {
  const auto team = MakeTeam(TeamKind::kPandas, 2);
  auto mv = MakeVamrmpBackend(team);
  PathSet paths = *DiscretiseCompositeMotion({std::vector<float>(7, 0.1f), std::vector<float>(7, 0.1f)},
                                             {std::vector<float>(7, 0.1f), std::vector<float>(7, 0.1f)});
  PathSet one(paths.begin(), paths.begin() + 1);
  EXPECT_NE(std::string(mv->MotionValidation(one).status().message()).find("1 paths given for a team of 2"),
            std::string::npos);
  PathSet wrong = paths;
  wrong[1] = *RobotPath::FromStates(2, {0, 0});
  EXPECT_NE(std::string(mv->FindFirstConflict(wrong).status().message()).find("robot 1 has dimension 2"),
            std::string::npos);
  EXPECT_FALSE(mv->StateValid(5, std::vector<float>(7, 0)).ok());
  EXPECT_FALSE(mv->StateValid(0, std::vector<float>(6, 0)).ok());
  EXPECT_FALSE(mv->RobotMotionValid(0, RobotPath(7)).ok());
  EXPECT_FALSE(Team::Create({}, Environment()).ok());
}

// Bad endpoints: the error names the robot and the joint, on every backend.
TEST(MotionValidationTest, RejectsBadEndpoints) {
  const auto team = MakeTeam(TeamKind::kPandas, 2);
  Backends b{MakeVamrmpBackend(team), MakeSequentialSphereBackend(team)};
  const auto ready = PandaReadyConfiguration();
  std::vector<float> ok(ready.begin(), ready.end());
  ok.insert(ok.end(), ready.begin(), ready.end());
  auto message = [](const absl::Status& s) { return std::string(s.message()); };
  for (ValidationBackend* mv : {b.vamrmp.get(), b.ss.get()}) {
    ASSERT_TRUE(mv->MotionValidation(ok, ok).ok()) << mv->name();
    const std::vector<float> short_q(ok.begin(), ok.end() - 1);
    const absl::Status short_goal = mv->MotionValidation(ok, short_q).status();
    EXPECT_EQ(short_goal.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(message(short_goal).find("goal of 13"), std::string::npos) << message(short_goal);
    EXPECT_NE(message(short_goal).find("has 14"), std::string::npos) << message(short_goal);

    std::vector<float> nan = ok;
    nan[9] = std::numeric_limits<float>::quiet_NaN();  // robot 1, joint index 2
    const absl::Status s_nan = mv->MotionValidation(nan, ok).status();
    EXPECT_EQ(s_nan.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(message(s_nan).find("motion start, robot 1"), std::string::npos) << message(s_nan);
    EXPECT_NE(message(s_nan).find("index 2"), std::string::npos) << message(s_nan);

    std::vector<float> inf = ok;
    inf[0] = std::numeric_limits<float>::infinity();
    EXPECT_FALSE(mv->MotionValidation(ok, inf).ok()) << mv->name();

    std::vector<float> far = ok;
    far[3] = 5.0f;  // robot 0, joint index 3: outside the Panda's bounds
    const absl::Status s_far = mv->MotionValidation(ok, far).status();
    EXPECT_EQ(s_far.code(), absl::StatusCode::kOutOfRange);
    EXPECT_NE(message(s_far).find("motion goal, robot 0"), std::string::npos) << message(s_far);
    EXPECT_NE(message(s_far).find("index 3"), std::string::npos) << message(s_far);

    const std::vector<float> q(ok.begin(), ok.begin() + 7);
    EXPECT_TRUE(mv->RobotMotionValid(1, q, q).ok());
    EXPECT_EQ(mv->RobotMotionValid(2, q, q).status().code(), absl::StatusCode::kInvalidArgument);
    const absl::Status s_dim = mv->RobotMotionValid(0, q, std::vector<float>(q.begin(), q.end() - 1)).status();
    EXPECT_NE(message(s_dim).find("motion goal, robot 0"), std::string::npos) << message(s_dim);
    EXPECT_NE(message(s_dim).find("6 values"), std::string::npos) << message(s_dim);
    const std::vector<float> q_nan(nan.begin() + 7, nan.end());
    EXPECT_EQ(mv->RobotMotionValid(1, q_nan, q).status().code(),
              absl::StatusCode::kInvalidArgument);
    const std::vector<float> q_far(far.begin(), far.begin() + 7);
    EXPECT_EQ(mv->RobotMotionValid(0, q, q_far).status().code(), absl::StatusCode::kOutOfRange);
  }
}

}  // namespace
}  // namespace vamrmp
