// FK of two batches in one pass (ComputeSpheresPair, robots/kinematics.h).
//
// Unlike the rest of the default build, this kernel's dispatch includes
// AVX-512 (HWY_AVX3): with 8 configurations per batch every other kernel
// fills one AVX2 register and gains nothing from AVX-512 (tools/vamrmp.bzl),
// but two batches fill one 16-lane register, and the FK's per-batch work
// (the frames, the sines and cosines, the walk over the program) is then
// done once for 16 configurations. On every other target, and with 16
// configurations per batch, the pair is two ComputeSpheres calls. Whether
// the one pass is faster than two calls depends on the CPU's 512-bit units,
// so ComputeSpheresPairPays times it (once per FK kernel).
//
// The same float operations per lane as ComputeSpheres (chain_fk.inc, no
// fused multiply-adds, SinCos), so the same bits on every target.

// The static configs (--config=avx2, avx512, portable) compile one target
// and are left alone; the default (dynamic) one disables AVX3 for every
// kernel in tools/vamrmp.bzl, which is lifted here.
#if !defined(HWY_COMPILE_ONLY_STATIC) && !defined(HWY_COMPILE_ONLY_EMU128)
#undef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3_DL)
#endif

// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "robots/kinematics_pair.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hwy/highway.h"
#include "robots/internal/chain_program.h"
#include "robots/kinematics-inl.h"
#include "robots/kinematics.h"
#include "robots/kinematics_pair-inl.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

// Both batches in one pass; false (nothing done) where the target cannot
// (a template, so those targets never compile the 16-lane path).
template <bool kUsePair = kPairOnePass>
HWY_INLINE bool ChainPairOnePass(const robots_internal::ChainProgram& prog, std::size_t dof,
                                 const float* q0, const float* q1, const SphereBatchView& out0,
                                 const SphereBatchView& out1) {
#if HWY_TARGET != HWY_SCALAR
  if constexpr (kUsePair) {
    HWY_ALIGN float q[kMaxRobotDof * kPairWidth];
    chain_fk_pair::InterleavePair(dof, q0, q1, q);
    // Both batches are the same model's, so they share their layout.
    chain_fk_pair::PairSink<chain_fk_pair::Real> sink{out0.x, out1.x,
                                                      static_cast<uint32_t>(out0.y - out0.x)};
    chain_fk_pair::ChainRunFastest(prog, q, sink);
    return true;
  }
#endif
  return false;
}

void RobotSpheresPairImpl(const RobotLayout& layout, const float* q0, const float* q1,
                          SphereBatchView out0, SphereBatchView out1) {
  if (layout.kind == RobotKind::kArm &&
      ChainPairOnePass(*layout.chain, layout.dof, q0, q1, out0, out1)) {
    return;
  }
  // Two passes (and a point robot, whose centre is q).
  RobotSpheresKernel(layout, q0, out0);
  RobotSpheresKernel(layout, q1, out1);
}

bool PairInOnePassImpl() { return kPairOnePass; }

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {

HWY_EXPORT(RobotSpheresPairImpl);
HWY_EXPORT(PairInOnePassImpl);

namespace {

std::atomic<PairedFk> paired_fk{PairedFk::kAsMeasured};

// Per FK kernel (ChainKernel): 0 not measured yet, 1 the one pass pays, 2 not.
constexpr uint8_t kUnmeasured = 0, kPays = 1, kDoesNotPay = 2;
std::array<std::atomic<uint8_t>, 256> one_pass_pays{};

// The best of a few short rounds of each, interleaved so that a change of
// load hits both, after both have run long enough to be warm (the first
// calls of a process take many times longer, and on some CPUs the 512-bit
// units wake up slowly). The one pass must take less time than two calls.
// On a Zen 5 EPYC this measures 0.75-0.92x (whether the inputs vary or
// not; the benchmark finds 0.77x, and cage_validation's combined-rake is
// 7-14% faster paired), and the benchmark about 1.2x on the AVX-512 CPU
// where it does not pay. About 0.2 ms in all.
bool MeasureOnePassPays(const RobotLayout& layout) {
  SphereBatch a(layout.num_spheres, layout.num_groups), b(layout.num_spheres, layout.num_groups);
  std::vector<float> q0(layout.dof * kBatchWidth), q1(layout.dof * kBatchWidth);
  for (std::size_t i = 0; i < q0.size(); ++i) {
    q0[i] = 0.01f * static_cast<float>(i % 97) - 0.4f;  // radians or metres, any will do
    q1[i] = 0.3f - 0.01f * static_cast<float>(i % 89);
  }
  const auto one_pass = [&] {
    HWY_DYNAMIC_DISPATCH(RobotSpheresPairImpl)(layout, q0.data(), q1.data(), a.view(), b.view());
  };
  const auto two_calls = [&] {
    ComputeSpheres(layout, q0.data(), &a);
    ComputeSpheres(layout, q1.data(), &b);
  };
  for (int k = 0; k < 200; ++k) one_pass();  // about 45 us on the Zen 5
  for (int k = 0; k < 100; ++k) two_calls();
  using Clock = std::chrono::steady_clock;
  constexpr int kRounds = 15, kCalls = 16;
  Clock::duration best_one = Clock::duration::max(), best_two = Clock::duration::max();
  for (int round = 0; round < kRounds; ++round) {
    const Clock::time_point t0 = Clock::now();
    for (int k = 0; k < kCalls; ++k) one_pass();
    const Clock::time_point t1 = Clock::now();
    for (int k = 0; k < kCalls; ++k) two_calls();
    const Clock::time_point t2 = Clock::now();
    best_one = std::min(best_one, t1 - t0);
    best_two = std::min(best_two, t2 - t1);
  }
  return best_one < best_two;
}

}  // namespace

void SetPairedFkForTest(PairedFk mode) noexcept {
  paired_fk.store(mode, std::memory_order_relaxed);
}

bool ComputeSpheresPairInOnePass() noexcept { return HWY_DYNAMIC_DISPATCH(PairInOnePassImpl)(); }

bool ComputeSpheresPairPays(const RobotLayout& layout) noexcept {
  switch (paired_fk.load(std::memory_order_relaxed)) {
    case PairedFk::kAlways:
      return true;
    case PairedFk::kNever:
      return false;
    case PairedFk::kAsMeasured:
      break;
  }
  if (layout.kind != RobotKind::kArm || layout.chain == nullptr || !ComputeSpheresPairInOnePass()) {
    return false;
  }
  std::atomic<uint8_t>& known = one_pass_pays[static_cast<uint8_t>(layout.chain->kernel)];
  uint8_t pays = known.load(std::memory_order_relaxed);
  if (pays == kUnmeasured) {
    // Two threads that both get here measure twice; either answer is right.
    pays = MeasureOnePassPays(layout) ? kPays : kDoesNotPay;
    known.store(pays, std::memory_order_relaxed);
  }
  return pays == kPays;
}

void ComputeSpheresPair(const RobotLayout& layout, const float* q0_soa, const float* q1_soa,
                        SphereBatch* out0, SphereBatch* out1) noexcept {
  HWY_DYNAMIC_DISPATCH(RobotSpheresPairImpl)(layout, q0_soa, q1_soa, out0->view(), out1->view());
}

}  // namespace vamrmp
#endif  // HWY_ONCE
