// The dispatched collision masks against the scalar references on every
// compiled target this CPU supports: exactly equal to the brute force (no
// bounds at all, so culling provably changes nothing) and to the culled
// scalar baseline, on random states and on near-touching cases; early-exit
// masks are non-empty exactly when the exact ones are, and subsets of them.
//
// Both sides read the same sphere centres (the FK is tested bit for bit in
// kinematics_test.cc), and geometry's sphere tests use no FMA on any target,
// so the masks agree exactly, also where spheres touch to the last bit.

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "robots/collision_test.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "robots/collision.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "geometry/environment.h"
#include "geometry/shapes.h"
#include "gtest/gtest.h"
#include "hwy/highway.h"
#include "hwy/tests/hwy_gtest.h"
#include "robots/internal/chain_program.h"
#include "robots/internal/collision_pair.h"
#include "robots/internal/test_models.h"
#include "robots/internal/test_scenes.h"
#include "robots/kinematics.h"
#include "robots/mount.h"
#include "robots/panda.h"
#include "robots/point_robots.h"
#include "robots/reference.h"
#include "simd/every_target.h"

#ifndef VAMRMP_ROBOTS_COLLISION_TEST_SHARED_
#define VAMRMP_ROBOTS_COLLISION_TEST_SHARED_
namespace vamrmp {
namespace collision_test {

constexpr std::size_t kW = kBatchWidth;
#ifdef NDEBUG
constexpr int kConfigs = 100000;  // per robot type
constexpr int kNearCases = 4000;
#else
constexpr int kConfigs = 8000;  // sanitizer builds
constexpr int kNearCases = 400;
#endif
constexpr int kBatches = kConfigs / static_cast<int>(kW);

inline void RandomBatch(const RobotModel& m, std::mt19937& rng, float* q_soa) {
  for (std::size_t j = 0; j < m.dof(); ++j) {
    std::uniform_real_distribution<float> d(m.description().lower[j], m.description().upper[j]);
    for (std::size_t lane = 0; lane < kW; ++lane) q_soa[j * kW + lane] = d(rng);
  }
}

// Checks one query in both modes against the exact reference mask.
template <class F>
void ExpectMasks(uint32_t expected, uint32_t culled_scalar, F simd, const char* what) {
  ASSERT_EQ(culled_scalar, expected) << what << ": culled scalar vs brute force";
  const uint32_t exact = simd(false);
  ASSERT_EQ(exact, expected) << what << ": SIMD vs brute force";
  const uint32_t early = simd(true);
  ASSERT_EQ(early != 0, expected != 0) << what << ": early exit";
  ASSERT_EQ(early & ~expected, 0u) << what << ": early exit must be a subset";
}

// A unit vector, uniformly random.
inline Vector3 RandomDirection(std::mt19937& rng) {
  std::normal_distribution<float> n;
  Vector3 v{n(rng), n(rng), n(rng)};
  const float len = v.Norm();
  return (1.0f / len) * v;
}

// A distance within a few float ulps of `d`, or exactly `d`.
inline float NearlyTouching(float d, std::mt19937& rng) {
  const int k = std::uniform_int_distribution<int>(-3, 3)(rng);
  float v = d;
  for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, k > 0 ? 1e9f : 0.0f);
  return v;
}

}  // namespace collision_test
}  // namespace vamrmp
#endif  // VAMRMP_ROBOTS_COLLISION_TEST_SHARED_

#include "robots/collision-inl.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using namespace collision_test;  // NOLINT

void TestArmSelfAndCageMatchReference() {
  const Mount mount = test_scenes::CageMount(0, false);
  const Environment env_B = test_scenes::CageCylinders().InFrame(mount.X_WB().Inverse());
  const EnvironmentView env = env_B.view();
  std::mt19937 rng(21);
  for (const RobotModel& arm : test_models::Arms()) {
    SphereBatch s(arm), scratch(arm);
    std::vector<float> qv(arm.dof() * kW);
    float* q = qv.data();
    long self_hits = 0, env_hits = 0;
    for (int n = 0; n < kBatches; ++n) {
      RandomBatch(arm, rng, q);
      ComputeSpheres(arm, q, &s);
      const uint32_t self = reference::SelfCollisionBruteForce(arm, s);
      ExpectMasks(
          self, reference::SelfCollision(arm, s),
          [&](bool early) { return SelfCollisionMask(arm, s, early); }, "self");
      const uint32_t envm = reference::EnvironmentCollisionBruteForce(arm, s, env);
      ExpectMasks(
          envm, reference::EnvironmentCollision(arm, s, env),
          [&](bool early) { return EnvironmentCollisionMask(arm, s, env, early); }, "environment");
      ExpectMasks(
          self | envm, self | envm,
          [&](bool early) { return StateCollisionMask(arm, q, env, early, &scratch); }, "state");
      self_hits += __builtin_popcount(self);
      env_hits += __builtin_popcount(envm);
    }
    const long total = kBatches * static_cast<long>(kW);
    std::printf("%s: %s self-collision %.3f, cage collision %.3f of %ld states\n",
                hwy::TargetName(HWY_TARGET), arm.name().c_str(), self_hits / double(total),
                env_hits / double(total), total);
    // Both answers occur, so a constant mask cannot pass.
    EXPECT_GT(env_hits, 0) << arm.name();
    EXPECT_LT(env_hits, total) << arm.name();
    EXPECT_LT(self_hits, total) << arm.name();
  }
}

// The padded self mask: with pads of 0 the brute force's bits; with random
// pads (0 to 6 cm per pair: within the padded lists' clearance,
// kPaddedPairClearance, and beyond it, where every sphere pair is tested)
// a double-precision brute force's over every sphere pair, except in
// lanes where some distance is within 1e-5 m of its padded threshold
// (rounding decides those); always a superset of the exact mask.
void TestPaddedSelfMatchesBruteForce() {
  std::mt19937 rng(23);
  for (const RobotModel& arm : test_models::Arms()) {
    const RobotLayout& L = arm.layout();
    const RobotDescription& d = arm.description();
    SphereBatch s(arm);
    std::vector<float> qv(arm.dof() * kW);
    const std::vector<float> zero(L.num_self_pairs, 0.0f);
    std::vector<float> pad(L.num_self_pairs);
    long padded_hits = 0, exact_hits = 0, compared = 0;
    for (int n = 0; n < kBatches / 4; ++n) {
      RandomBatch(arm, rng, qv.data());
      ComputeSpheres(arm, qv.data(), &s);
      const uint32_t exact = reference::SelfCollisionBruteForce(arm, s);
      ASSERT_EQ(PaddedSelfCollisionMask(arm, s, zero.data(), false), exact) << arm.name();
      for (float& p : pad) p = std::uniform_real_distribution<float>(0.0f, 0.06f)(rng);
      const uint32_t got = PaddedSelfCollisionMask(arm, s, pad.data(), false);
      ASSERT_EQ(got & exact, exact) << arm.name() << ": not a superset";
      const uint32_t early = PaddedSelfCollisionMask(arm, s, pad.data(), true);
      ASSERT_EQ(early != 0, got != 0) << arm.name();
      ASSERT_EQ(early & ~got, 0u) << arm.name();
      for (std::size_t lane = 0; lane < kW; ++lane) {
        bool near = false, ambiguous = false;
        for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
          const uint32_t ga = L.self_pairs[2 * p], gb = L.self_pairs[2 * p + 1];
          for (uint32_t i = d.groups[ga].begin; i < d.groups[ga].end; ++i) {
            for (uint32_t j = d.groups[gb].begin; j < d.groups[gb].end; ++j) {
              const Vector3 a = s.sphere(i, lane), b = s.sphere(j, lane);
              const double dx = double(a.x) - b.x, dy = double(a.y) - b.y, dz = double(a.z) - b.z;
              const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) -
                                 (double(d.spheres[i].radius) + d.spheres[j].radius + pad[p]);
              near |= gap <= 0;
              ambiguous |= std::abs(gap) < 1e-5;
            }
          }
        }
        if (ambiguous) continue;
        ++compared;
        ASSERT_EQ((got >> lane) & 1u, near ? 1u : 0u) << arm.name() << " lane " << lane;
        padded_hits += near;
        exact_hits += (exact >> lane) & 1u;
      }
    }
    // The pads matter: more lanes are near than collide.
    EXPECT_GT(padded_hits, exact_hits) << arm.name();
    EXPECT_LT(padded_hits, compared) << arm.name();
  }
}

void TestPandaNearTouchingObstacles() {
  const RobotModel panda = PandaModel();
  std::mt19937 rng(22);
  SphereBatch s(panda);
  float q[kPandaDof * kW];
  std::uniform_real_distribution<float> radius(0.005f, 0.1f);
  for (int n = 0; n < kNearCases; ++n) {
    RandomBatch(panda, rng, q);
    ComputeSpheres(panda, q, &s);
    // An obstacle sphere touching (to a few ulps) sphere i of one lane.
    const std::size_t i = rng() % panda.num_spheres(), lane = rng() % kW;
    const float r = radius(rng);
    const float d = NearlyTouching(panda.layout().sphere_radius[i] + r, rng);
    const Vector3 c = s.sphere(i, lane) + d * RandomDirection(rng);
    Environment env_B;
    ASSERT_TRUE(env_B.AddSphere({c, r}).ok());
    // And a capsule and cuboid grazing the same sphere from another side.
    const Vector3 e = s.sphere(i, lane) + NearlyTouching(panda.layout().sphere_radius[i] + r, rng) *
                                              RandomDirection(rng);
    ASSERT_TRUE(env_B.AddCapsule({e, e + Vector3{0.0f, 0.0f, 0.1f}, r}).ok());
    // A cylinder whose side grazes it (the culling's cap and side tests),
    // and a box whose face does (the obstacle boxes).
    const Vector3 u = RandomDirection(rng);
    Vector3 side = RandomDirection(rng);
    side = side - side.Dot(u) * u;
    side = (1.0f / side.Norm()) * side;
    const Vector3 a =
        s.sphere(i, lane) + NearlyTouching(panda.layout().sphere_radius[i] + r, rng) * side;
    ASSERT_TRUE(env_B.AddCylinder({a - 0.2f * u, a + 0.2f * u, r}).ok());
    const float h = 0.05f;
    const Vector3 f = s.sphere(i, lane) +
                      NearlyTouching(panda.layout().sphere_radius[i] + h, rng) * Vector3{0, 0, 1};
    ASSERT_TRUE(env_B.AddCuboid({Pose::FromTranslation(f), {h, h, h}}).ok());
    // Upright ones (the kernels' upright arithmetic): a post whose side
    // grazes it, one whose cap does, and a box turned about z whose face does.
    const float yaw = std::uniform_real_distribution<float>(-3.14f, 3.14f)(rng);
    const Vector3 across{std::cos(yaw), std::sin(yaw), 0.0f};
    const Vector3 up{0.0f, 0.0f, 1.0f};
    const float touch = NearlyTouching(panda.layout().sphere_radius[i] + r, rng);
    const Vector3 post = s.sphere(i, lane) + touch * across;
    ASSERT_TRUE(env_B.AddCylinder({post - 0.2f * up, post + 0.2f * up, r}).ok());
    const float ri = panda.layout().sphere_radius[i];
    const Vector3 cap = s.sphere(i, lane) + NearlyTouching(ri, rng) * up;
    ASSERT_TRUE(env_B.AddCylinder({cap + 0.3f * up, cap, r}).ok());
    const Vector3 face = s.sphere(i, lane) + NearlyTouching(ri + h, rng) * across;
    ASSERT_TRUE(env_B.AddCuboid({Pose::FromRpy(0, 0, yaw, face), {h, 2 * h, h}}).ok());
    // Rails along x and y (the aligned arithmetic of those axes): one whose
    // side grazes it from a random direction across the rail, one whose cap
    // does.
    for (int k = 0; k < 2; ++k) {
      const Vector3 along = k == 0 ? Vector3{1.0f, 0.0f, 0.0f} : Vector3{0.0f, 1.0f, 0.0f};
      Vector3 dir = RandomDirection(rng);
      dir = dir - dir.Dot(along) * along;
      dir = (1.0f / dir.Norm()) * dir;
      const Vector3 rail = s.sphere(i, lane) + NearlyTouching(ri + r, rng) * dir;
      ASSERT_TRUE(env_B.AddCylinder({rail - 0.3f * along, rail + 0.2f * along, r}).ok());
      const Vector3 end = s.sphere(i, lane) - NearlyTouching(ri, rng) * along;
      ASSERT_TRUE(env_B.AddCylinder({end, end - 0.3f * along, r}).ok());
    }
    const EnvironmentView env = env_B.view();
    ASSERT_EQ(env.cylinders.count, 7u);
    EXPECT_EQ(env.cylinders.axis[0], kNoAlignedAxis) << "a random axis";
    EXPECT_EQ(env.cylinders.axis[1], 2);
    EXPECT_EQ(env.cylinders.axis[2], 2);
    EXPECT_EQ(env.cylinders.axis[3], 0);
    EXPECT_EQ(env.cylinders.axis[4], 0);
    EXPECT_EQ(env.cylinders.axis[5], 1);
    EXPECT_EQ(env.cylinders.axis[6], 1);
    EXPECT_EQ(env.cuboids.upright[0], 1);
    EXPECT_EQ(env.cuboids.upright[1], 1);
    ExpectMasks(
        reference::EnvironmentCollisionBruteForce(panda, s, env),
        reference::EnvironmentCollision(panda, s, env),
        [&](bool early) { return EnvironmentCollisionMask(panda, s, env, early); },
        "near-touching environment");
  }
}

void TestArmPairsMatchReference() {
  const RobotModel panda = PandaModel(), ur5 = Ur5Model();
  const RobotModel split = test_models::OrDie(LoadPanda(PandaSpheres::kVamp59, 2));
  const RobotModel many = test_models::ManySpheresArm();  // 71 groups: listed in chunks
  std::mt19937 rng(23);
  // Facing across the cage, side by side on a level, floor vs ceiling, and
  // close enough to collide often.
  const Mount mounts[] = {test_scenes::CageMount(2, false), test_scenes::CageMount(1, true),
                          test_scenes::CageMount(1, false), test_scenes::CageMount(0, true),
                          Mount::Floor({0.0f, 0.0f, 0.0f}, 0.0f)};
  const Mount mount_a = test_scenes::CageMount(0, false);
  const std::pair<const RobotModel*, const RobotModel*> teams[] = {
      {&panda, &panda}, {&panda, &ur5}, {&ur5, &ur5},
      {&split, &panda}, {&many, &many}, {&panda, &many}};
  for (const auto& [ma, mb] : teams) {
    SphereBatch a_B(*ma), b_B(*mb), a_W(*ma), b_W(*mb);
    std::vector<float> qa(ma->dof() * kW), qb(mb->dof() * kW);
    long hits = 0;
    for (int n = 0; n < kBatches; ++n) {
      RandomBatch(*ma, rng, qa.data());
      RandomBatch(*mb, rng, qb.data());
      ComputeSpheres(*ma, qa.data(), &a_B);
      ComputeSpheres(*mb, qb.data(), &b_B);
      SpheresToWorld(*ma, mount_a, a_B, &a_W);
      SpheresToWorld(*mb, mounts[n % 5], b_B, &b_W);
      const uint32_t expected = reference::RobotRobotCollisionBruteForce(*ma, a_W, *mb, b_W);
      ExpectMasks(
          expected, reference::RobotRobotCollision(*ma, a_W, *mb, b_W),
          [&](bool early) { return RobotRobotCollisionMask(*ma, a_W, *mb, b_W, early); },
          "arm-arm");
      hits += __builtin_popcount(expected);
    }
    const long total = kBatches * static_cast<long>(kW);
    std::printf("%s: %s-%s collision rate %.3f\n", hwy::TargetName(HWY_TARGET), ma->name().c_str(),
                mb->name().c_str(), hits / double(total));
    EXPECT_GT(hits, 0);
    EXPECT_LT(hits, total);
  }
}

void TestPointRobotsMatchReference() {
  const RobotModel disc = *MobileSphereModel(0.25f, {-1.0f, -1.0f}, {1.0f, 1.0f});
  const RobotModel ball = *FlyingSphereModel(0.06f, {-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 1.5f});
  const RobotModel panda = PandaModel();
  const Environment cage = test_scenes::CageCylinders();
  const EnvironmentView cage_view = cage.view();
  std::mt19937 rng(24);
  SphereBatch d1(disc), d2(disc), d1w(disc), d2w(disc), b(ball), bw(ball);
  SphereBatch p(panda), pw(panda);
  float q1[2 * kW], q2[2 * kW], q3[3 * kW], qp[kPandaDof * kW];
  const Mount identity;
  for (int n = 0; n < kBatches; ++n) {
    RandomBatch(disc, rng, q1);
    RandomBatch(disc, rng, q2);
    ComputeSpheres(disc, q1, &d1);
    ComputeSpheres(disc, q2, &d2);
    SpheresToWorld(disc, identity, d1, &d1w);
    SpheresToWorld(disc, identity, d2, &d2w);
    ExpectMasks(
        reference::RobotRobotCollisionBruteForce(disc, d1w, disc, d2w),
        reference::RobotRobotCollision(disc, d1w, disc, d2w),
        [&](bool early) { return RobotRobotCollisionMask(disc, d1w, disc, d2w, early); },
        "disc-disc");
    ASSERT_EQ(SelfCollisionMask(disc, d1, false), 0u);

    RandomBatch(ball, rng, q3);
    ComputeSpheres(ball, q3, &b);
    SpheresToWorld(ball, identity, b, &bw);
    ExpectMasks(
        reference::EnvironmentCollisionBruteForce(ball, b, cage_view),
        reference::EnvironmentCollision(ball, b, cage_view),
        [&](bool early) { return EnvironmentCollisionMask(ball, b, cage_view, early); },
        "ball-cage");
    // Heterogeneous: a flying sphere among a Panda's links.
    RandomBatch(panda, rng, qp);
    ComputeSpheres(panda, qp, &p);
    SpheresToWorld(panda, identity, p, &pw);
    ExpectMasks(
        reference::RobotRobotCollisionBruteForce(panda, pw, ball, bw),
        reference::RobotRobotCollision(panda, pw, ball, bw),
        [&](bool early) { return RobotRobotCollisionMask(panda, pw, ball, bw, early); },
        "panda-ball");
  }
}

void TestNearTouchingRobots() {
  const RobotModel disc = *MobileSphereModel(0.25f);
  const RobotModel ball = *FlyingSphereModel(0.06f);
  const RobotModel panda = PandaModel();
  std::mt19937 rng(25);
  SphereBatch d1(disc), d2(disc), p(panda), pw(panda), b(ball), bw(ball);
  float q1[2 * kW], q2[2 * kW], qp[kPandaDof * kW], q3[3 * kW];
  const Mount identity;
  std::uniform_real_distribution<float> u(-3.0f, 3.0f), angle(0.0f, 2 * kPi);
  for (int n = 0; n < kNearCases; ++n) {
    // Discs exactly or nearly touching in every lane.
    for (std::size_t lane = 0; lane < kW; ++lane) {
      const float x = u(rng), y = u(rng), t = angle(rng), d = NearlyTouching(0.5f, rng);
      q1[lane] = x;
      q1[kW + lane] = y;
      q2[lane] = x + d * std::cos(t);
      q2[kW + lane] = y + d * std::sin(t);
    }
    ComputeSpheres(disc, q1, &d1);
    ComputeSpheres(disc, q2, &d2);
    SpheresToWorld(disc, identity, d1, &d1);
    SpheresToWorld(disc, identity, d2, &d2);
    ExpectMasks(
        reference::RobotRobotCollisionBruteForce(disc, d1, disc, d2),
        reference::RobotRobotCollision(disc, d1, disc, d2),
        [&](bool early) { return RobotRobotCollisionMask(disc, d1, disc, d2, early); },
        "near-touching discs");

    // A flying sphere grazing one Panda sphere per lane.
    RandomBatch(panda, rng, qp);
    ComputeSpheres(panda, qp, &p);
    SpheresToWorld(panda, identity, p, &pw);
    for (std::size_t lane = 0; lane < kW; ++lane) {
      const std::size_t i = rng() % panda.num_spheres();
      const Vector3 c =
          pw.sphere(i, lane) +
          NearlyTouching(panda.layout().sphere_radius[i] + 0.06f, rng) * RandomDirection(rng);
      q3[lane] = c.x;
      q3[kW + lane] = c.y;
      q3[2 * kW + lane] = c.z;
    }
    ComputeSpheres(ball, q3, &b);
    SpheresToWorld(ball, identity, b, &bw);
    ExpectMasks(
        reference::RobotRobotCollisionBruteForce(panda, pw, ball, bw),
        reference::RobotRobotCollision(panda, pw, ball, bw),
        [&](bool early) { return RobotRobotCollisionMask(panda, pw, ball, bw, early); },
        "near-touching panda-ball");
  }
}

// The self-collision kernel on a generated model's constants
// (FixedSelfCollision, RobotLayout::self_kernel) gives the generic kernel's
// bits, in both modes, for every generated model: the same tests in the
// same order. (TestArmSelfAndCageMatchReference checks the dispatched
// masks against the brute force.) Random configurations well beyond the
// joint limits too, so many lanes collide.
void TestGeneratedSelfLayoutsGiveTheGenericBits() {
  const RobotModel models[] = {PandaModel(), test_models::OrDie(LoadPanda(PandaSpheres::kOwn50)),
                               test_models::OrDie(LoadPanda(PandaSpheres::kCovering)), Ur5Model()};
  std::mt19937 rng(8);
  for (const RobotModel& m : models) {
    const RobotLayout& L = m.layout();
    ASSERT_NE(L.self_kernel, robots_internal::ChainKernel::kWalk) << m.name();
    SphereBatch s(m);
    std::vector<float> q(m.dof() * kW);
    long hits = 0;
    for (int n = 0; n < kBatches / 4; ++n) {
      RandomBatch(m, rng, q.data());
      if (n % 2 == 1) {
        for (float& v : q) v *= 2.0f;
      }
      ComputeSpheres(m, q.data(), &s);
      for (const bool early : {false, true}) {
        const uint32_t fixed = SelfCollisionKernel(L, s, early).Bits();
        const uint32_t generic =
            robots_collision_internal::SelfCollision<false>(L, s, early, nullptr).Bits();
        ASSERT_EQ(fixed, generic) << m.name() << " batch " << n << " early " << early;
        if (!early) hits += __builtin_popcount(fixed);
      }
    }
    // Both answers occur.
    EXPECT_GT(hits, 0) << m.name();
    EXPECT_LT(hits, static_cast<long>(kBatches / 4) * static_cast<long>(kW)) << m.name();
  }
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {
namespace {
HWY_BEFORE_TEST(CollisionTest);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestArmSelfAndCageMatchReference);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestPaddedSelfMatchesBruteForce);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestPandaNearTouchingObstacles);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestArmPairsMatchReference);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestPointRobotsMatchReference);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestNearTouchingRobots);
HWY_EXPORT_AND_TEST_P(CollisionTest, TestGeneratedSelfLayoutsGiveTheGenericBits);

// Two batches at once, on each target of the pair's dispatch this CPU has
// (AVX3 too, which the other kernels of the default build leave out): the
// one pass over 2 x kBatchWidth lanes (robots/collision_pair.cc) and
// StateCollisionMaskPair, paired or not, against the brute force of each
// batch, in both modes, on random states in the cage (within the joint
// limits, where the self pairs' sphere lists hold).
TEST(CollisionPairTest, BothBatchesMatchBruteForceOnEveryTarget) {
  using namespace collision_test;  // NOLINT
  const Mount mount = test_scenes::CageMount(0, false);
  const Environment env_B = test_scenes::CageCylinders().InFrame(mount.X_WB().Inverse());
  const EnvironmentView env = env_B.view();
  int one_pass_targets = 0;
  ForEachSupportedTarget([&](int64_t target) {
    std::mt19937 rng(17);
    bool ran_one_pass = false;
    for (const RobotModel& arm : test_models::Arms()) {
      StatePairScratch scratch(arm);
      SphereBatch s(arm);
      std::vector<float> q0(arm.dof() * kW), q1(arm.dof() * kW);
      long hits[2] = {0, 0};
      for (int n = 0; n < kBatches / 8; ++n) {
        RandomBatch(arm, rng, q0.data());
        RandomBatch(arm, rng, q1.data());
        uint32_t expected = 0;
        for (int half = 0; half < 2; ++half) {
          ComputeSpheres(arm, (half == 0 ? q0 : q1).data(), &s);
          const uint32_t m = reference::SelfCollisionBruteForce(arm, s) |
                             reference::EnvironmentCollisionBruteForce(arm, s, env);
          hits[half] += __builtin_popcount(m);
          expected |= m << (half * kW);
        }
        const std::string what =
            arm.name() + " on " + hwy::TargetName(target) + ", batch " + std::to_string(n);
        const auto one_pass = [&](bool early, uint32_t* mask) {
          return robots_internal::StateCollisionMaskOnePass(arm.layout(), q0.data(), q1.data(), env,
                                                            early, &scratch.both, mask);
        };
        uint32_t unused;
        if (one_pass(false, &unused)) {
          ran_one_pass = true;
          ASSERT_NO_FATAL_FAILURE(ExpectMasks(
              expected, expected,
              [&](bool early) {
                uint32_t mask = 0;
                EXPECT_TRUE(one_pass(early, &mask));
                return mask;
              },
              (what + ", one pass").c_str()));
        }
        for (const PairedFk mode : {PairedFk::kAlways, PairedFk::kNever}) {
          SetPairedFkForTest(mode);
          ASSERT_NO_FATAL_FAILURE(ExpectMasks(
              expected, expected,
              [&](bool early) {
                return StateCollisionMaskPair(arm, q0.data(), q1.data(), env, early, &scratch);
              },
              (what + (mode == PairedFk::kAlways ? ", paired" : ", unpaired")).c_str()));
        }
        SetPairedFkForTest(PairedFk::kAsMeasured);
      }
      // Both answers occur in both batches, so a constant or swapped
      // half cannot pass.
      const long lanes = static_cast<long>(kBatches / 8) * static_cast<long>(kW);
      for (int half = 0; half < 2; ++half) {
        EXPECT_GT(hits[half], 0) << arm.name() << " batch " << half;
        EXPECT_LT(hits[half], lanes) << arm.name() << " batch " << half;
      }
    }
    one_pass_targets += ran_one_pass ? 1 : 0;
  });
  // One pass needs 2 x kBatchWidth lanes: AVX-512 at 8 per batch, built in
  // the default (dynamic) build and in --config=avx512.
#if (!defined(HWY_COMPILE_ONLY_STATIC) && !defined(HWY_COMPILE_ONLY_EMU128)) || \
    HWY_STATIC_TARGET == HWY_AVX3
  if (kBatchWidth == 8 && (hwy::SupportedTargets() & HWY_AVX3) != 0) {
    EXPECT_GE(one_pass_targets, 1) << "with AVX-512 the pair should run in one pass";
  }
#endif
}

}  // namespace
}  // namespace vamrmp
#endif
