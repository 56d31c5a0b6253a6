// Micro-benchmarks of the SIMD batches against one-lane scalar loops.
//
//   bazel run -c opt //simd:simd_benchmark
//
// Every SIMD benchmark is registered once per target this CPU supports (the
// suffix names it: AVX3 = AVX-512, AVX2, SSE4, EMU128), next to the scalar
// loop, so each ratio is measured in one run of one binary.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "simd/benchmark_main.h"
#include "hwy/targets.h"
#include "simd/simd_benchmark_kernels.h"
#include "simd/peak.h"
#include "simd/simd_benchmark_scalar.h"
#include "simd/width.h"

namespace vamrmp {
namespace bench {
namespace {

constexpr std::size_t kW = kBatchWidth;
constexpr std::size_t kSpheres = 64;

// Two sets of 64 spheres in kW configurations, spread so that pairs are
// mostly apart (as in a collision-free check, where no early exit helps).
struct SphereData {
  std::vector<float> x, y, z, r;
  SphereSetLanes view() const { return {x.data(), y.data(), z.data(), r.data(), kSpheres}; }
};

SphereData MakeSpheres(uint32_t seed, float offset) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-0.5f, 0.5f), rad(0.02f, 0.08f);
  SphereData d;
  for (auto* v : {&d.x, &d.y, &d.z}) v->resize(kSpheres * kW);
  d.r.resize(kSpheres);
  for (std::size_t i = 0; i < kSpheres * kW; ++i) {
    d.x[i] = pos(rng) + offset;
    d.y[i] = pos(rng);
    d.z[i] = pos(rng);
  }
  for (auto& r : d.r) r = rad(rng);
  return d;
}

const SphereData& SetA() {
  static const SphereData d = MakeSpheres(1, 0.0f);
  return d;
}
const SphereData& SetB() {
  static const SphereData d = MakeSpheres(2, 1.2f);
  return d;
}

void BM_AllPairsSpheres_Scalar(benchmark::State& state) {
  const SphereData &a = SetA(), &b = SetB();
  for (auto _ : state) {
    benchmark::DoNotOptimize(AllPairsOverlapScalar(a.x.data(), a.y.data(), a.z.data(),
                                                   a.r.data(), kSpheres, b.x.data(),
                                                   b.y.data(), b.z.data(), b.r.data(),
                                                   kSpheres, kW));
  }
  state.SetItemsProcessed(state.iterations() * kSpheres * kSpheres * kW);
}
BENCHMARK(BM_AllPairsSpheres_Scalar);

void BM_AllPairsSpheres_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  const SphereSetLanes a = SetA().view(), b = SetB().view();
  // The scalar and SIMD kernels must agree before either is timed.
  const SphereData &da = SetA(), &db = SetB();
  const uint32_t expected = AllPairsOverlapScalar(
      da.x.data(), da.y.data(), da.z.data(), da.r.data(), kSpheres, db.x.data(),
      db.y.data(), db.z.data(), db.r.data(), kSpheres, kW);
  if (AllPairsOverlapSimd(a, b) != expected) {
    state.SkipWithError("SIMD and scalar all-pairs results differ");
  }
  for (auto _ : state) benchmark::DoNotOptimize(AllPairsOverlapSimd(a, b));
  state.SetItemsProcessed(state.iterations() * kSpheres * kSpheres * kW);
  hwy::SetSupportedTargetsForTest(0);
}

constexpr std::size_t kAngles = 4096;

const std::vector<float>& Angles() {
  static const std::vector<float> x = [] {
    std::vector<float> v(kAngles);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> d(-6.2831853f, 6.2831853f);
    for (auto& a : v) a = d(rng);
    return v;
  }();
  return x;
}

void BM_SinCos_Scalar(benchmark::State& state) {
  std::vector<float> s(kAngles), c(kAngles);
  for (auto _ : state) {
    SinCosScalar(Angles().data(), s.data(), c.data(), kAngles);
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations() * kAngles);
}
BENCHMARK(BM_SinCos_Scalar);

void BM_SinCos_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  std::vector<float> s(kAngles), c(kAngles);
  for (auto _ : state) {
    SinCosSimd(Angles().data(), s.data(), c.data(), kAngles);
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations() * kAngles);
  hwy::SetSupportedTargetsForTest(0);
}

void BM_SinCosBitExact_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  std::vector<float> s(kAngles), c(kAngles);
  for (auto _ : state) {
    SinCosBitExactSimd(Angles().data(), s.data(), c.data(), kAngles);
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations() * kAngles);
  hwy::SetSupportedTargetsForTest(0);
}

constexpr std::size_t kFmaRounds = 1 << 14;

// Items are floating-point operations (an FMA counts 2): items_per_second
// estimates the core's peak float throughput at this width.
void BM_FmaPeak_Scalar(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(FmaChainsScalar(kFmaRounds));
  state.SetItemsProcessed(state.iterations() * kFmaRounds * 8 * 2);
}
BENCHMARK(BM_FmaPeak_Scalar);

void BM_FmaPeak_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  for (auto _ : state) benchmark::DoNotOptimize(FmaChains(kFmaRounds));
  state.SetItemsProcessed(state.iterations() * kFmaRounds * kFmaChains * kW * 2);
  hwy::SetSupportedTargetsForTest(0);
}

void RegisterPerTarget() {
  RegisterPerSimdTarget("BM_AllPairsSpheres_Simd", BM_AllPairsSpheres_Simd);
  RegisterPerSimdTarget("BM_SinCos_Simd", BM_SinCos_Simd);
  RegisterPerSimdTarget("BM_SinCosBitExact_Simd", BM_SinCosBitExact_Simd);
  RegisterPerSimdTarget("BM_FmaPeak_Simd", BM_FmaPeak_Simd);
}

}  // namespace
}  // namespace bench
}  // namespace vamrmp

int main(int argc, char** argv) {
  return vamrmp::RunBenchmarks(argc, argv, vamrmp::bench::RegisterPerTarget);
}
