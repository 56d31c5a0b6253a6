// Refuses, before main() runs, to start a binary whose SIMD kernels were
// built for an instruction set this CPU lacks (`--config=avx2` or
// `--config=avx512` on an older CPU), with a message that names the config to
// use instead. The default build dispatches at run time and never fails here.
//
// This file is compiled without ISA flags, so it runs on any x86-64 CPU.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "hwy/targets.h"

namespace vamrmp {
namespace {

// Priority 101 runs before any ordinary static initialiser, so no kernel
// code (which may have been compiled for AVX2) has run yet.
__attribute__((constructor(101))) void CheckCpuSupportsSimdBuild() {
#if defined(VAMRMP_REQUIRED_HWY_TARGET)
  const int64_t required = VAMRMP_REQUIRED_HWY_TARGET;
  if ((hwy::SupportedTargets() & required) == 0) {
    std::fprintf(stderr,
                 "VA-MRMP: this binary was built with --config=%s, whose SIMD "
                 "kernels need the %s instruction set, which this CPU lacks.\n"
                 "Rebuild without --config=%s (kernels for every x86 CPU, "
                 "chosen at run time) or with --config=portable.\n",
                 VAMRMP_SIMD_CONFIG, hwy::TargetName(required), VAMRMP_SIMD_CONFIG);
    std::exit(EXIT_FAILURE);
  }
#endif
}

}  // namespace
}  // namespace vamrmp
