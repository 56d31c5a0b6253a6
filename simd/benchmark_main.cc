#include "simd/benchmark_main.h"

#include "hwy/targets.h"
#include "simd/width.h"

namespace vamrmp {

void RegisterPerSimdTarget(const std::string& name, PerTargetBenchmark fn) {
  // This TU carries the same Highway target policy as the kernels (from
  // //simd:width), so these are the targets the kernels were built for.
  for (const int64_t target : hwy::SupportedAndGeneratedTargets()) {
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
