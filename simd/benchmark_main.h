// What every SIMD micro-benchmark binary shares: registering a benchmark
// once per SIMD target this CPU supports (the suffix names it: AVX3 =
// AVX-512, AVX2, SSE4, SCALAR), and a main() that records the build config
// and active target in the report.
//
//   void Register() { RegisterPerSimdTarget("BM_Foo_Simd", BM_Foo_Simd); }
//   int main(int argc, char** argv) { return vamrmp::RunBenchmarks(argc, argv, Register); }
//
// A per-target benchmark receives the target's bit and should bracket its
// work with hwy::SetSupportedTargetsForTest(target) / (0).
#ifndef VAMRMP_SIMD_BENCHMARK_MAIN_H_
#define VAMRMP_SIMD_BENCHMARK_MAIN_H_

#include <cstdint>
#include <string>

#include "benchmark/benchmark.h"

namespace vamrmp {

using PerTargetBenchmark = void (*)(benchmark::State&, int64_t target);

// Registers `fn` as "<name>/<TARGET>" for every target the kernels were
// compiled for that this CPU supports, and for those of `also_targets`
// (bits) this CPU supports: for a kernel whose dispatch has targets the
// others lack (ComputeSpheresPair's AVX3).
void RegisterPerSimdTarget(const std::string& name, PerTargetBenchmark fn,
                           int64_t also_targets = 0);

// Initialises Google Benchmark, calls `register_benchmarks`, runs.
int RunBenchmarks(int argc, char** argv, void (*register_benchmarks)());

}  // namespace vamrmp

#endif  // VAMRMP_SIMD_BENCHMARK_MAIN_H_
