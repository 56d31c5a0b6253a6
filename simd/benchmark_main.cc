#include "simd/benchmark_main.h"

#include "hwy/targets.h"
#include "simd/width.h"

namespace vamrmp {

void RegisterPerSimdTarget(const std::string& name, PerTargetBenchmark fn,
                           int64_t also_targets) {
  // This TU carries the same Highway target policy as the kernels (from
  // //simd:width), so these are the targets the kernels were built for.
  int64_t targets = 0;
  for (const int64_t target : hwy::SupportedAndGeneratedTargets()) targets |= target;
  targets |= also_targets & hwy::SupportedTargets();
  // Best target first, as SupportedAndGeneratedTargets lists them.
  for (int64_t rest = targets; rest != 0; rest &= rest - 1) {
    const int64_t target = rest & -rest;
    benchmark::RegisterBenchmark((name + "/" + hwy::TargetName(target)).c_str(), fn, target);
  }
}

int RunBenchmarks(int argc, char** argv, void (*register_benchmarks)()) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("simd_config", SimdBuildConfig());
  benchmark::AddCustomContext("simd_active_target", ActiveSimdTargetName());
  register_benchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace vamrmp
