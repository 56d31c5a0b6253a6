// The batched FK and world transform against the scalar reference, bit for
// bit, on every compiled target this CPU supports (hwy_gtest runs each test
// once per target).
//
// Why bit-exact is possible: the SIMD kernel and its scalar twin run the
// same program source (internal/chain_fk.inc) with the same float
// operations: SinCos (bit-identical on every target and to ScalarSinCos)
// and unfused multiply-adds everywhere, built with -ffp-contract=off. So the
// answers do not depend on the CPU, and RobotSpheresScalar (the "ss"
// baseline's FK) and Mount::ToWorld give the kernel's bits too. Accuracy
// against an independent Eigen chain of the URDF is fk_reference_test's job.

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "robots/kinematics_test.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "robots/kinematics.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "hwy/highway.h"
#include "hwy/tests/hwy_gtest.h"
#include "robots/internal/test_models.h"
#include "robots/kinematics-inl.h"
#include "robots/mount.h"
#include "robots/reference.h"
#include "robots/scalar_kinematics.h"
#include "simd/batch-inl.h"
#include "simd/every_target.h"

#ifndef VAMRMP_ROBOTS_KINEMATICS_TEST_SHARED_
#define VAMRMP_ROBOTS_KINEMATICS_TEST_SHARED_
namespace vamrmp {
namespace kinematics_test {

constexpr std::size_t kW = kBatchWidth;
#ifdef NDEBUG
constexpr int kConfigs = 100000;  // per robot type, as the model's contract requires
#else
constexpr int kConfigs = 10000;  // sanitizer builds: same coverage pattern, fewer cases
#endif
constexpr int kBatches = kConfigs / static_cast<int>(kW);

inline void RandomBatch(const RobotModel& m, std::mt19937& rng, float* q_soa) {
  for (std::size_t j = 0; j < m.dof(); ++j) {
    std::uniform_real_distribution<float> d(m.description().lower[j], m.description().upper[j]);
    for (std::size_t lane = 0; lane < kW; ++lane) q_soa[j * kW + lane] = d(rng);
  }
}

inline bool SameBits(float a, float b) {
  uint32_t ua, ub;
  std::memcpy(&ua, &a, 4);
  std::memcpy(&ub, &b, 4);
  return ua == ub;
}

inline bool SameBits(const float* a, const float* b, std::size_t n, std::size_t* where) {
  for (std::size_t i = 0; i < n; ++i) {
    if (std::memcmp(a + i, b + i, sizeof(float)) != 0) {
      *where = i;
      return false;
    }
  }
  return true;
}

// Every array of two batches (centres, group centres, lane bounds) equal.
inline void ExpectSameBatch(const SphereBatch& a, const SphereBatch& b, bool lane_bounds) {
  std::size_t where = 0;
  const std::size_t ns = a.num_spheres() * kW, ng = a.num_groups() * kW;
  ASSERT_TRUE(SameBits(a.x(), b.x(), ns, &where))
      << "x[" << where << "] " << a.x()[where] << " vs " << b.x()[where];
  ASSERT_TRUE(SameBits(a.y(), b.y(), ns, &where)) << "y[" << where << "]";
  ASSERT_TRUE(SameBits(a.z(), b.z(), ns, &where)) << "z[" << where << "]";
  ASSERT_TRUE(SameBits(a.gx(), b.gx(), ng, &where)) << "gx[" << where << "]";
  ASSERT_TRUE(SameBits(a.gy(), b.gy(), ng, &where)) << "gy[" << where << "]";
  ASSERT_TRUE(SameBits(a.gz(), b.gz(), ng, &where)) << "gz[" << where << "]";
  if (lane_bounds) {
    ASSERT_TRUE(SameBits(a.bx(), b.bx(), 4 * kW, &where)) << "lane bound [" << where << "]";
  }
}

inline Mount RandomMount(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
  const Vector3 p{u(rng), u(rng), 1.0f + u(rng)};
  if (kind == 0) return Mount::Floor(p, 3 * u(rng));
  if (kind == 1) return Mount::Ceiling(p, 3 * u(rng));
  return *Mount::FromPose(Pose::FromRpy(3 * u(rng), 1.5f * u(rng), 3 * u(rng), p));
}

}  // namespace kinematics_test
}  // namespace vamrmp
#endif  // VAMRMP_ROBOTS_KINEMATICS_TEST_SHARED_

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using namespace kinematics_test;  // NOLINT
using FB = FloatBatch<kBatchWidth>;

void TestArmFkMatchesScalarExactly() {
  std::mt19937 rng(11);
  for (const RobotModel& arm : test_models::Arms()) {
    SphereBatch simd(arm), scalar(arm), dispatched(arm);
    std::vector<float> q(arm.dof() * kW);
    std::vector<Vector3> sp(arm.num_spheres()), gp(arm.num_groups());
    for (int n = 0; n < kBatches; ++n) {
      RandomBatch(arm, rng, q.data());
      RobotSpheresKernel(arm.layout(), q.data(), simd.view());
      RobotSpheresBatchScalar(arm, q.data(), &scalar);
      ExpectSameBatch(simd, scalar, false);
      // The dispatched entry point runs this same target (hwy_gtest sets it).
      ComputeSpheres(arm, q.data(), &dispatched);
      ExpectSameBatch(simd, dispatched, false);
      if (n % 4 != 0) continue;
      // The one-configuration scalar FK of the "ss" baseline: the same bits.
      for (std::size_t lane = 0; lane < kW; ++lane) {
        std::vector<float> ql(arm.dof());
        for (std::size_t j = 0; j < arm.dof(); ++j) ql[j] = q[j * kW + lane];
        RobotSpheresScalar(arm, ql.data(), sp.data(), gp.data());
        for (std::size_t i = 0; i < arm.num_spheres(); ++i) {
          const Vector3 v = simd.sphere(i, lane);
          ASSERT_TRUE(SameBits(sp[i].x, v.x) && SameBits(sp[i].y, v.y) && SameBits(sp[i].z, v.z))
              << arm.name() << " sphere " << i << " lane " << lane;
        }
        for (std::size_t g = 0; g < arm.num_groups(); ++g) {
          const Vector3 v = simd.group(g, lane);
          ASSERT_TRUE(SameBits(gp[g].x, v.x) && SameBits(gp[g].y, v.y) && SameBits(gp[g].z, v.z))
              << arm.name() << " group " << g << " lane " << lane;
        }
      }
    }
  }
}

void TestPointRobotFkMatchesScalarExactly() {
  std::mt19937 rng(12);
  for (const RobotModel& m : test_models::PointRobots()) {
    SphereBatch simd(m), scalar(m);
    float q[3 * kW];
    for (int n = 0; n < kBatches; ++n) {
      RandomBatch(m, rng, q);
      ComputeSpheres(m, q, &simd);
      RobotSpheresBatchScalar(m, q, &scalar);
      ExpectSameBatch(simd, scalar, false);
      // The centre is the configuration; mobile robots live in the plane.
      for (std::size_t lane = 0; lane < kW; ++lane) {
        ASSERT_EQ(simd.x()[lane], q[lane]);
        ASSERT_EQ(simd.y()[lane], q[kW + lane]);
        ASSERT_EQ(simd.z()[lane], m.dof() == 3 ? q[2 * kW + lane] : 0.0f);
      }
    }
  }
}

void TestSpheresToWorldMatchesScalarExactly() {
  const RobotModel panda = PandaModel();
  std::mt19937 rng(13);
  SphereBatch base(panda), simd(panda), scalar(panda), in_place(panda);
  float q[kPandaDof * kW];
  for (int n = 0; n < kBatches / 8; ++n) {
    RandomBatch(panda, rng, q);
    ComputeSpheres(panda, q, &base);
    const Mount mount = RandomMount(rng);
    SpheresToWorld(panda, mount, base, &simd);
    reference::SpheresToWorld(panda, mount, base, /*fused=*/false, &scalar);
    ExpectSameBatch(simd, scalar, true);
    // In place gives the same result.
    ComputeSpheres(panda, q, &in_place);
    SpheresToWorld(panda, mount, in_place, &in_place);
    ExpectSameBatch(simd, in_place, true);
    // The lane bound holds every group bound (so every sphere).
    for (std::size_t lane = 0; lane < kW; ++lane) {
      const Vector3 c{simd.bx()[lane], simd.by()[lane], simd.bz()[lane]};
      for (std::size_t g = 0; g < panda.num_groups(); ++g) {
        ASSERT_LE((simd.group(g, lane) - c).Norm() + panda.layout().group_radius[g],
                  simd.br()[lane]);
      }
    }
  }
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {
namespace {

using namespace kinematics_test;  // NOLINT

// ComputeSpheresPair on each target its dispatch has that this CPU supports
// (AVX3 too, which the other kernels of the default build leave out): both
// batches get the scalar twin's bits, whether the target computes them in
// one pass or in two.
TEST(KinematicsPairTest, BothBatchesMatchScalarExactlyOnEveryTarget) {
  int one_pass_targets = 0;
  // A target the pair's dispatch lacks falls to the next it has.
  ForEachSupportedTarget([&](int64_t target) {
    one_pass_targets += ComputeSpheresPairInOnePass() ? 1 : 0;
    std::mt19937 rng(13);
    std::vector<RobotModel> models = test_models::Arms();
    for (RobotModel& m : test_models::PointRobots()) models.push_back(std::move(m));
    for (const RobotModel& m : models) {
      SphereBatch a(m), b(m), ref_a(m), ref_b(m);
      std::vector<float> q0(m.dof() * kW), q1(m.dof() * kW);
      for (int n = 0; n < kBatches / 16; ++n) {
        RandomBatch(m, rng, q0.data());
        RandomBatch(m, rng, q1.data());
        ComputeSpheresPair(m.layout(), q0.data(), q1.data(), &a, &b);
        RobotSpheresBatchScalar(m, q0.data(), &ref_a);
        RobotSpheresBatchScalar(m, q1.data(), &ref_b);
        ASSERT_NO_FATAL_FAILURE(ExpectSameBatch(a, ref_a, false))
            << m.name() << " on " << hwy::TargetName(target) << ", first batch";
        ASSERT_NO_FATAL_FAILURE(ExpectSameBatch(b, ref_b, false))
            << m.name() << " on " << hwy::TargetName(target) << ", second batch";
      }
    }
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

// Whether pairing pays is timed only where the pair can run in one pass:
// never for a point robot, nor on a target whose registers hold one batch.
// The test hook decides regardless of the CPU.
TEST(KinematicsPairTest, PaysOnlyWhereTheOnePassCanRun) {
  const RobotModel arm = test_models::Arms().front();
  const RobotModel point = test_models::PointRobots().front();
  EXPECT_FALSE(ComputeSpheresPairPays(point.layout())) << point.name();
  ForEachSupportedTarget([&](int64_t target) {
    if (!ComputeSpheresPairInOnePass()) {
      EXPECT_FALSE(ComputeSpheresPairPays(arm.layout()))
          << arm.name() << " on " << hwy::TargetName(target);
    }
  });
  SetPairedFkForTest(PairedFk::kAlways);
  EXPECT_TRUE(ComputeSpheresPairPays(point.layout()));
  SetPairedFkForTest(PairedFk::kNever);
  EXPECT_FALSE(ComputeSpheresPairPays(arm.layout()));
  SetPairedFkForTest(PairedFk::kAsMeasured);
}

HWY_BEFORE_TEST(KinematicsTest);
HWY_EXPORT_AND_TEST_P(KinematicsTest, TestArmFkMatchesScalarExactly);
HWY_EXPORT_AND_TEST_P(KinematicsTest, TestPointRobotFkMatchesScalarExactly);
HWY_EXPORT_AND_TEST_P(KinematicsTest, TestSpheresToWorldMatchesScalarExactly);
}  // namespace
}  // namespace vamrmp
#endif
