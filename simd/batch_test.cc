// FloatBatch / MaskBatch against the scalar reference, on every compiled
// target this CPU supports (hwy_gtest runs each test once per target).

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/batch_test.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "gtest/gtest.h"
#include "hwy/highway.h"
#include "hwy/tests/hwy_gtest.h"
#include "simd/batch-inl.h"
#include "simd/scalar_batch.h"

#ifndef VAMRMP_SIMD_BATCH_TEST_SHARED_
#define VAMRMP_SIMD_BATCH_TEST_SHARED_
namespace vamrmp {
namespace batch_test {

constexpr std::size_t kW = kBatchWidth;
constexpr int kRandomCases = 20000;

// Values that break naive implementations: signed zeros, denormals, the
// extremes, infinities. NaN is added only where an operation defines it.
inline float EdgeValue(std::mt19937& rng, bool allow_nan) {
  static const float kEdges[] = {0.0f,
                                 -0.0f,
                                 1.0f,
                                 -1.0f,
                                 0.5f,
                                 1e-40f,  // denormal
                                 -1e-40f,
                                 std::numeric_limits<float>::min(),
                                 std::numeric_limits<float>::max(),
                                 -std::numeric_limits<float>::max(),
                                 std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(),
                                 1e-7f,
                                 -3e7f};
  const std::size_t n = sizeof(kEdges) / sizeof(kEdges[0]);
  std::uniform_int_distribution<std::size_t> pick(0, allow_nan ? n : n - 1);
  const std::size_t i = pick(rng);
  return i == n ? std::numeric_limits<float>::quiet_NaN() : kEdges[i];
}

// Mostly ordinary values over several magnitudes, one lane in eight an edge.
inline void RandomLanes(std::mt19937& rng, float* out, bool allow_nan) {
  std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
  std::uniform_int_distribution<int> exponent(-20, 20);
  std::uniform_int_distribution<int> edge(0, 7);
  for (std::size_t i = 0; i < kW; ++i) {
    out[i] = edge(rng) == 0 ? EdgeValue(rng, allow_nan)
                            : std::ldexp(mantissa(rng), exponent(rng));
  }
}

// Bitwise equality, except that any NaN equals any NaN.
inline bool SameFloat(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  uint32_t ua, ub;
  std::memcpy(&ua, &a, 4);
  std::memcpy(&ub, &b, 4);
  return ua == ub;
}

}  // namespace batch_test
}  // namespace vamrmp
#endif  // VAMRMP_SIMD_BATCH_TEST_SHARED_

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using namespace batch_test;  // NOLINT
using FB = FloatBatch<kW>;
using MB = MaskBatch<kW>;
using SB = ScalarBatch<kW>;
using SM = ScalarMask<kW>;

void ExpectSame(const FB& simd, const SB& ref, const char* op, const SB& a,
                const SB& b) {
  for (std::size_t i = 0; i < kW; ++i) {
    ASSERT_TRUE(SameFloat(simd.Lane(i), ref.lane[i]))
        << op << " lane " << i << ": simd " << simd.Lane(i) << " scalar "
        << ref.lane[i] << " (a=" << a.lane[i] << ", b=" << b.lane[i] << ")";
  }
}

void TestLoadStoreBroadcast() {
  std::mt19937 rng(1);
  float buf[kW + 1];
  for (int c = 0; c < 1000; ++c) {
    RandomLanes(rng, buf + 1, /*allow_nan=*/true);
    // Deliberately misaligned by one float.
    const FB b = FB::Load(buf + 1);
    float out[kW + 3];
    b.Store(out + 3);
    for (std::size_t i = 0; i < kW; ++i) {
      ASSERT_TRUE(SameFloat(out[3 + i], buf[1 + i]));
      ASSERT_TRUE(SameFloat(b.Lane(i), buf[1 + i]));
    }
    const FB s = FB::Broadcast(buf[1]);
    for (std::size_t i = 0; i < kW; ++i) ASSERT_TRUE(SameFloat(s.Lane(i), buf[1]));
  }
  for (std::size_t i = 0; i < kW; ++i) ASSERT_EQ(FB::Zero().Lane(i), 0.0f);
}

void TestArithmetic() {
  std::mt19937 rng(2);
  float pa[kW], pb[kW];
  for (int c = 0; c < kRandomCases; ++c) {
    RandomLanes(rng, pa, true);
    RandomLanes(rng, pb, true);
    const FB a = FB::Load(pa), b = FB::Load(pb);
    const SB sa = SB::Load(pa), sb = SB::Load(pb);
    ExpectSame(a + b, sa + sb, "add", sa, sb);
    ExpectSame(a - b, sa - sb, "sub", sa, sb);
    ExpectSame(a * b, sa * sb, "mul", sa, sb);
    ExpectSame(a / b, sa / sb, "div", sa, sb);
    ExpectSame(-a, -sa, "neg", sa, sb);
    ExpectSame(Abs(a), Abs(sa), "abs", sa, sb);
    ExpectSame(Sqrt(a), Sqrt(sa), "sqrt", sa, sb);
    FB acc = a;
    acc += b;
    ExpectSame(acc, sa + sb, "+=", sa, sb);
    acc = a;
    acc -= b;
    ExpectSame(acc, sa - sb, "-=", sa, sb);
    acc = a;
    acc *= b;
    ExpectSame(acc, sa * sb, "*=", sa, sb);
  }
}

// Targets without FMA (SSE4, EMU128) round the product and the sum
// separately; targets with FMA round once. Both are correct for MulAdd.
void TestMulAdd() {
  std::mt19937 rng(3);
  float pa[kW], pb[kW], pc[kW];
  for (int c = 0; c < kRandomCases; ++c) {
    RandomLanes(rng, pa, true);
    RandomLanes(rng, pb, true);
    RandomLanes(rng, pc, true);
    const FB a = FB::Load(pa), b = FB::Load(pb), cc = FB::Load(pc);
    const FB fma = MulAdd(a, b, cc);
    const FB nfma = NegMulAdd(a, b, cc);
    for (std::size_t i = 0; i < kW; ++i) {
      const float fused = std::fma(pa[i], pb[i], pc[i]);
      const float prod = pa[i] * pb[i];
      const float unfused = prod + pc[i];
      ASSERT_TRUE(SameFloat(fma.Lane(i), fused) || SameFloat(fma.Lane(i), unfused))
          << "MulAdd(" << pa[i] << ", " << pb[i] << ", " << pc[i] << ") = " << fma.Lane(i);
      const float nfused = std::fma(-pa[i], pb[i], pc[i]);
      const float nunfused = pc[i] - prod;
      ASSERT_TRUE(SameFloat(nfma.Lane(i), nfused) || SameFloat(nfma.Lane(i), nunfused))
          << "NegMulAdd(" << pa[i] << ", " << pb[i] << ", " << pc[i] << ") = " << nfma.Lane(i);
    }
  }
}

// Min/Max are compared by value: with a NaN operand the result is
// unspecified, and which zero Min(-0, +0) returns differs between targets.
void TestMinMax() {
  std::mt19937 rng(4);
  float pa[kW], pb[kW];
  for (int c = 0; c < kRandomCases; ++c) {
    RandomLanes(rng, pa, false);
    RandomLanes(rng, pb, false);
    if (c % 16 == 0) std::memcpy(pb, pa, sizeof(pa));  // equal operands
    const FB a = FB::Load(pa), b = FB::Load(pb);
    const SB sa = SB::Load(pa), sb = SB::Load(pb);
    const FB mn = Min(a, b), mx = Max(a, b);
    const SB smn = Min(sa, sb), smx = Max(sa, sb);
    for (std::size_t i = 0; i < kW; ++i) {
      ASSERT_EQ(mn.Lane(i), smn.lane[i]) << pa[i] << " " << pb[i];
      ASSERT_EQ(mx.Lane(i), smx.lane[i]) << pa[i] << " " << pb[i];
    }
    ASSERT_EQ(ReduceMin(a), ReduceMin(sa));
    ASSERT_EQ(ReduceMax(a), ReduceMax(sa));
  }
}

void ExpectMask(const MB& simd, const SM& ref, const char* op) {
  ASSERT_EQ(simd.Bits(), ref.Bits()) << op;
  for (std::size_t i = 0; i < kW; ++i) ASSERT_EQ(simd.Lane(i), ref.lane[i]) << op;
  ASSERT_EQ(simd.AnyTrue(), ref.AnyTrue()) << op;
  ASSERT_EQ(simd.AllTrue(), ref.AllTrue()) << op;
  ASSERT_EQ(simd.NoneTrue(), ref.NoneTrue()) << op;
  ASSERT_EQ(simd.CountTrue(), ref.CountTrue()) << op;
  ASSERT_EQ(simd.FirstSetLane(), ref.FirstSetLane()) << op;
}

void TestCompareAndSelect() {
  std::mt19937 rng(5);
  float pa[kW], pb[kW];
  for (int c = 0; c < kRandomCases; ++c) {
    RandomLanes(rng, pa, true);
    RandomLanes(rng, pb, true);
    if (c % 8 == 0) std::memcpy(pb, pa, sizeof(pa) / 2);  // some equal lanes
    const FB a = FB::Load(pa), b = FB::Load(pb);
    const SB sa = SB::Load(pa), sb = SB::Load(pb);
    ExpectMask(a < b, sa < sb, "<");
    ExpectMask(a <= b, sa <= sb, "<=");
    ExpectMask(a > b, sa > sb, ">");
    ExpectMask(a >= b, sa >= sb, ">=");
    ExpectMask(a == b, sa == sb, "==");
    ExpectMask(a != b, sa != sb, "!=");
    ExpectSame(Select(a < b, a, b), Select(sa < sb, sa, sb), "select", sa, sb);
  }
}

void TestMaskLogic() {
  // Every pattern when W is small enough to enumerate, else random ones.
  std::mt19937 rng(6);
  const uint32_t all = kW >= 32 ? ~0u : (1u << kW) - 1u;
  for (int c = 0; c < 4096; ++c) {
    const uint32_t x = c < 256 ? static_cast<uint32_t>(c) & all : rng() & all;
    const uint32_t y = rng() & all;
    const MB a = MB::FromBits(x), b = MB::FromBits(y);
    const SM sa = SM::FromBits(x), sb = SM::FromBits(y);
    ExpectMask(a, sa, "FromBits");
    ExpectMask(a & b, sa & sb, "and");
    ExpectMask(a | b, sa | sb, "or");
    ExpectMask(a ^ b, sa ^ sb, "xor");
    ExpectMask(~a, ~sa, "not");
    ExpectMask(AndNot(a, b), AndNot(sa, sb), "andnot");
    MB acc = a;
    acc |= b;
    ExpectMask(acc, sa | sb, "|=");
    acc = a;
    acc &= b;
    ExpectMask(acc, sa & sb, "&=");
  }
  ExpectMask(MB::None(), SM::FromBits(0), "None");
  ExpectMask(MB::All(), SM::FromBits(all), "All");
  for (std::size_t lane = 0; lane < kW; ++lane) {
    const MB one = MB::FromBits(1u << lane);
    ASSERT_EQ(one.FirstSetLane(), static_cast<int>(lane));
    ASSERT_EQ(one.CountTrue(), 1u);
  }
}

// The bound holds over [-8 pi, 8 pi], four times the range the kernels use
// (joint angles lie within [-2 pi, 2 pi]); the reference is std::sin in double.
constexpr double kTrigMaxAbsError = 1e-6;

void TestSinCos() {
  const double kPi = 3.14159265358979323846;
  double max_err = 0.0;
  float xs[kW];
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> wide(-8 * kPi, 8 * kPi);
  const int kSweep = 200000;
  for (int c = 0; c < kSweep / static_cast<int>(kW) + 1000; ++c) {
    for (std::size_t i = 0; i < kW; ++i) {
      const int k = c * static_cast<int>(kW) + static_cast<int>(i);
      // A dense sweep of [-2 pi, 2 pi] first, then random points of the wider range.
      xs[i] = k < kSweep ? static_cast<float>(-2 * kPi + 4 * kPi * k / (kSweep - 1))
                         : wide(rng);
    }
    const FB x = FB::Load(xs);
    const FB s = Sin(x), co = Cos(x);
    for (std::size_t i = 0; i < kW; ++i) {
      const double es = std::fabs(s.Lane(i) - std::sin(static_cast<double>(xs[i])));
      const double ec = std::fabs(co.Lane(i) - std::cos(static_cast<double>(xs[i])));
      ASSERT_LE(es, kTrigMaxAbsError) << "sin(" << xs[i] << ")";
      ASSERT_LE(ec, kTrigMaxAbsError) << "cos(" << xs[i] << ")";
      max_err = std::max(max_err, std::max(es, ec));
    }
  }
  // Exact points the kinematics rely on.
  const FB zero = FB::Zero();
  for (std::size_t i = 0; i < kW; ++i) {
    ASSERT_EQ(Sin(zero).Lane(i), 0.0f);
    ASSERT_EQ(Cos(zero).Lane(i), 1.0f);
  }
  ::testing::Test::RecordProperty("max_abs_error", std::to_string(max_err));
}

// SinCos must give the same bits as ScalarSinCos on every target, and be
// accurate to this bound over [-8 pi, 8 pi] and at large arguments.
constexpr double kSinCosMaxAbsError = 5e-7;

void TestSinCosBitExact() {
  const double kPi = 3.14159265358979323846;
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> wide(-8 * kPi, 8 * kPi), huge(-1e4f, 1e4f);
  float xs[kW];
  const int kSweep = 200000;
  for (int c = 0; c < kSweep / static_cast<int>(kW) + 4000; ++c) {
    for (std::size_t i = 0; i < kW; ++i) {
      const int k = c * static_cast<int>(kW) + static_cast<int>(i);
      xs[i] = k < kSweep ? static_cast<float>(-2 * kPi + 4 * kPi * k / (kSweep - 1))
                         : (c % 2 ? wide(rng) : huge(rng));
    }
    // Multiples of pi/4 and their neighbours: the quadrant boundaries.
    if (c % 97 == 0) {
      for (std::size_t i = 0; i < kW; ++i) {
        const float m = static_cast<float>((static_cast<int>(c / 97 % 64) - 32) * kPi / 4);
        xs[i] = std::nextafter(m, i % 2 ? 1e9f : -1e9f);
        if (i == 0) xs[i] = m;
      }
    }
    FB s, co;
    SinCos(FB::Load(xs), &s, &co);
    for (std::size_t i = 0; i < kW; ++i) {
      float ss, sc;
      ScalarSinCos(xs[i], &ss, &sc);
      ASSERT_TRUE(SameFloat(s.Lane(i), ss)) << "sin(" << xs[i] << "): " << s.Lane(i) << " vs " << ss;
      ASSERT_TRUE(SameFloat(co.Lane(i), sc)) << "cos(" << xs[i] << "): " << co.Lane(i) << " vs " << sc;
      ASSERT_LE(std::fabs(ss - std::sin(static_cast<double>(xs[i]))), kSinCosMaxAbsError)
          << "sin(" << xs[i] << ")";
      ASSERT_LE(std::fabs(sc - std::cos(static_cast<double>(xs[i]))), kSinCosMaxAbsError)
          << "cos(" << xs[i] << ")";
    }
  }
  FB s, co;
  SinCos(FB::Zero(), &s, &co);
  for (std::size_t i = 0; i < kW; ++i) {
    ASSERT_EQ(s.Lane(i), 0.0f);
    ASSERT_EQ(co.Lane(i), 1.0f);
  }
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {
namespace {
HWY_BEFORE_TEST(BatchTest);
HWY_EXPORT_AND_TEST_P(BatchTest, TestLoadStoreBroadcast);
HWY_EXPORT_AND_TEST_P(BatchTest, TestArithmetic);
HWY_EXPORT_AND_TEST_P(BatchTest, TestMulAdd);
HWY_EXPORT_AND_TEST_P(BatchTest, TestMinMax);
HWY_EXPORT_AND_TEST_P(BatchTest, TestCompareAndSelect);
HWY_EXPORT_AND_TEST_P(BatchTest, TestMaskLogic);
HWY_EXPORT_AND_TEST_P(BatchTest, TestSinCos);
HWY_EXPORT_AND_TEST_P(BatchTest, TestSinCosBitExact);
}  // namespace
}  // namespace vamrmp
#endif
