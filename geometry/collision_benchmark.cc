// SphereVsEnvironment over the Panda Cage obstacles (geometry/scene_layouts.h:
// 4 posts of radius 0.025, 8 rails of radius 0.02, all cylinders) against a
// one-lane scalar loop built without auto-vectorisation.
//
//   bazel run -c opt //geometry:collision_benchmark
//
// The SIMD benchmark is registered once per target this CPU supports
// (suffix: AVX3 = AVX-512, AVX2, SSE4, EMU128/SCALAR). Items are spheres
// tested against all 12 cylinders.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "simd/benchmark_main.h"
#include "geometry/collision.h"
#include "geometry/collision_benchmark_scalar.h"
#include "geometry/environment.h"
#include "geometry/scene_layouts.h"
#include "hwy/targets.h"
#include "simd/width.h"

namespace vamrmp {
namespace bench {
namespace {

constexpr std::size_t kW = kBatchWidth;
constexpr std::size_t kBatches = 1024;
// A typical Panda collision-sphere radius.
constexpr float kSphereRadius = 0.05f;

const Environment& Cage() {
  static const Environment* const env = new Environment(CageObstacles());
  return *env;
}

// Sphere centres spread over the cage's bounding box: most lanes are free,
// some touch a post or rail (the fraction is reported as "hit_fraction").
struct Queries {
  std::vector<float> x, y, z;
};
const Queries& CageQueries() {
  static const Queries q = [] {
    Queries out;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> xy(-0.55f, 0.55f), z(0.0f, 1.8f);
    for (std::size_t i = 0; i < kBatches * kW; ++i) {
      out.x.push_back(xy(rng));
      out.y.push_back(xy(rng));
      out.z.push_back(z(rng));
    }
    return out;
  }();
  return q;
}

double HitFraction(const std::vector<uint32_t>& bits) {
  std::size_t hits = 0;
  for (const uint32_t b : bits) hits += __builtin_popcount(b);
  return static_cast<double>(hits) / (bits.size() * kW);
}

void BM_CageSphereVsEnvironment_Scalar(benchmark::State& state) {
  const Queries& q = CageQueries();
  const EnvironmentView view = Cage().view();
  std::vector<uint32_t> bits(kBatches);
  for (auto _ : state) {
    SphereBatchesVsEnvironmentScalar(q.x.data(), q.y.data(), q.z.data(), kBatches, kSphereRadius,
                                     view, bits.data());
    benchmark::DoNotOptimize(bits.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatches * kW);
  state.counters["hit_fraction"] = HitFraction(bits);
}
BENCHMARK(BM_CageSphereVsEnvironment_Scalar);

void BM_CageSphereVsEnvironment_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  const Queries& q = CageQueries();
  const EnvironmentView view = Cage().view();
  std::vector<uint32_t> bits(kBatches), expected(kBatches);
  // SIMD and scalar must agree before either is timed.
  SphereBatchesVsEnvironmentScalar(q.x.data(), q.y.data(), q.z.data(), kBatches, kSphereRadius,
                                   view, expected.data());
  for (std::size_t b = 0; b < kBatches; ++b) {
    const std::size_t k = b * kW;
    if (SphereLanesVsEnvironmentBits(&q.x[k], &q.y[k], &q.z[k], kSphereRadius, view) !=
        expected[b]) {
      state.SkipWithError("SIMD and scalar masks differ");
      break;
    }
  }
  for (auto _ : state) {
    for (std::size_t b = 0; b < kBatches; ++b) {
      const std::size_t k = b * kW;
      bits[b] = SphereLanesVsEnvironmentBits(&q.x[k], &q.y[k], &q.z[k], kSphereRadius, view);
    }
    benchmark::DoNotOptimize(bits.data());
  }
  state.SetItemsProcessed(state.iterations() * kBatches * kW);
  state.counters["hit_fraction"] = HitFraction(bits);
  hwy::SetSupportedTargetsForTest(0);
}

void RegisterPerTarget() {
  RegisterPerSimdTarget("BM_CageSphereVsEnvironment_Simd", BM_CageSphereVsEnvironment_Simd);
}

}  // namespace
}  // namespace bench
}  // namespace vamrmp

int main(int argc, char** argv) {
  return vamrmp::RunBenchmarks(argc, argv, vamrmp::bench::RegisterPerTarget);
}
