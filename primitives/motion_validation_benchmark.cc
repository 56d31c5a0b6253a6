// MotionValidation and FindFirstConflict of every backend on the same random
// Panda motions, in one binary, so the ratios come from one run:
//
//   bazel run //primitives:motion_validation_benchmark -- --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Teams of 2, 4 and 8 floor-mounted Pandas on a circle of radius 0.75 m
// facing its centre (the arms' workspaces overlap), 64 random straight-line
// motions each between uniformly random configurations, no obstacles. Each
// iteration validates all 64 motions; items_per_second is motions per second.
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "primitives/backends.h"
#include "robots/panda.h"
#include "simd/width.h"

namespace vamrmp {
namespace {

constexpr int kMotions = 64;

struct Fixture {
  std::shared_ptr<const Team> team;
  std::vector<PathSet> motions;
};

const Fixture& Get(int n) {
  static std::map<int, Fixture>* cache = new std::map<int, Fixture>();
  auto it = cache->find(n);
  if (it != cache->end()) return it->second;
  Fixture f;
  std::vector<TeamMember> robots;
  for (int i = 0; i < n; ++i) {
    const float a = 2 * kPi * i / n;
    robots.push_back({PandaModel(), Mount::Floor({0.75f * std::cos(a), 0.75f * std::sin(a), 0}, a + kPi)});
  }
  f.team = *Team::Create(std::move(robots), Environment());
  std::mt19937 rng(42 + n);
  const RobotDescription& panda = f.team->model(0).description();
  for (int k = 0; k < kMotions; ++k) {
    std::vector<std::vector<float>> a(n, std::vector<float>(7)), b = a;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < 7; ++j) {
        std::uniform_real_distribution<float> u(panda.lower[j], panda.upper[j]);
        a[i][j] = u(rng);
        b[i][j] = u(rng);
      }
    }
    f.motions.push_back(*DiscretiseCompositeMotion(a, b));
  }
  return cache->emplace(n, std::move(f)).first->second;
}

void BM_MotionValidation(benchmark::State& state, std::string backend, MvOptions options) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  auto mv = *MakeValidationBackend(backend, f.team);
  int valid = 0;
  for (auto _ : state) {
    for (const PathSet& p : f.motions) valid += *mv->MotionValidation(p, options);
  }
  benchmark::DoNotOptimize(valid);
  state.SetItemsProcessed(state.iterations() * kMotions);
}

void BM_FindFirstConflict(benchmark::State& state, std::string backend) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  auto mv = *MakeValidationBackend(backend, f.team);
  int found = 0;
  for (auto _ : state) {
    for (const PathSet& p : f.motions) found += mv->FindFirstConflict(p)->has_value();
  }
  benchmark::DoNotOptimize(found);
  state.SetItemsProcessed(state.iterations() * kMotions);
}

void Register() {
  const MvOptions rake{MvOrder::kCombined, Packing::kRake, true, true};
  const MvOptions linear{MvOrder::kCombined, Packing::kLinear, true, true};
  const std::vector<std::pair<std::string, std::pair<std::string, MvOptions>>> mv = {
      {"vamrmp_combined_rake", {"vamrmp", rake}},
      {"vamrmp_combined_linear", {"vamrmp", linear}},
      {"ss", {"ss", rake}},
      {"fcl", {"fcl", rake}}};
  for (const auto& [name, spec] : mv) {
    benchmark::RegisterBenchmark(("BM_MV/" + name).c_str(), BM_MotionValidation, spec.first,
                                 spec.second)
        ->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
  }
  for (const std::string b : {"vamrmp", "ss", "fcl"}) {
    benchmark::RegisterBenchmark(("BM_FFC/" + b).c_str(), BM_FindFirstConflict, b)
        ->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("simd_active_target", vamrmp::ActiveSimdTargetName());
  vamrmp::Register();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
