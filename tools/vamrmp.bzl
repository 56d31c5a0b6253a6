"""Thin wrappers over the native C++ rules: they add copts and test mains only.

SIMD kernels use Highway. Which instruction sets they are compiled for is set
by `--config` (see .bazelrc and //tools:BUILD.bazel):

| config     | kernel copts                         | Highway targets             |
|------------|--------------------------------------|-----------------------------|
| (default)  | none                                 | AVX2, SSE4, and the portable|
|            |                                      | fallback, chosen at run time|
|            |                                      | (not AVX-512: see below)    |
| avx2       | -march=x86-64-v3 -maes -mpclmul      | AVX2 only (static)          |
| avx512     | -march=x86-64-v4 -maes -mpclmul      | AVX-512 only (static)       |
| avx512_w16 | -march=x86-64-v4 -maes -mpclmul      | AVX-512 only (static), and  |
|            |                                      | kBatchWidth = 16            |
| portable   | none                                 | portable only (static):     |
|            |                                      | EMU128, or SCALAR on GCC<12.3|

The default build leaves AVX-512 out of the dispatch: with 8 configurations
per batch a kernel fills one AVX2 register, and the AVX-512 target ran
FK + self + cage no faster than AVX2 on an AVX-512 Xeon (robots_benchmark,
README "Kernels"), so dispatching to it only risked a slower target. The
AVX-512 width pays with 16 configurations per batch: `--config=avx512_w16`,
and, in the default build, the paired FK of two batches of 8
(robots/kinematics_pair.cc lifts the exclusion for its own dispatch).

In optimised builds (`-c opt`, the default) `simd = True` targets also get
-O3 (vamrmp_kernel_copts).

ISA flags go only on targets declared with `simd = True`, never globally:
Debian builds FCL and OMPL for baseline x86-64, and Eigen types crossing into
them from a TU built with -mavx2 can change alignment and crash.
"""

VAMRMP_COPTS = [
    "-Wall",
    "-Wextra",
    "-Wno-unused-parameter",
    "-Wno-psabi",  # GCC notes about vector ABI changes; we pass no vectors across TUs.
    # No silent a * b + c -> fma contraction: SIMD kernels and their scalar
    # references must do the same IEEE operations to give the same bits on
    # every target (collision labels must not depend on the CPU).
    "-ffp-contract=off",
    # The Python extension links these libraries into a shared object, so
    # they are compiled as PIC; by default GCC then assumes any exported
    # function may be interposed at load time and neither inlines nor
    # specialises calls to it. Nothing of ours is meant to be interposed.
    "-fno-semantic-interposition",
]

def vamrmp_simd_copts():
    """ISA flags for SIMD kernel targets (also used by the CPU check)."""
    return select({
        str(Label("//tools:simd_avx2")): ["-march=x86-64-v3", "-maes", "-mpclmul"],
        str(Label("//tools:simd_avx512")): ["-march=x86-64-v4", "-maes", "-mpclmul"],
        str(Label("//tools:simd_avx512_w16")): ["-march=x86-64-v4", "-maes", "-mpclmul"],
        "//conditions:default": [],
    })

def vamrmp_kernel_copts():
    """Copts of `simd = True` targets: the ISA flags, and -O3 in optimised builds.

    -O3 changes no float operation (-ffp-contract=off stays, no fast-math),
    so no bit of a result. It made the cage check alone 12-14% faster than
    -O2 (robots_benchmark, README "Kernels"). Debug, sanitizer and portable
    builds keep their own levels.
    """
    return vamrmp_simd_copts() + select({
        # The portable build runs Highway's one-lane SCALAR target on GCC
        # 12.2, which -O3 made slower (FK + self + cage 1.4x the time).
        str(Label("//tools:opt_portable_build")): [],
        str(Label("//tools:opt_build")): ["-O3"],
        "//conditions:default": [],
    })

def _copts(simd, copts):
    """The project's copts, the kernel copts where `simd`, then the target's own."""
    return VAMRMP_COPTS + (vamrmp_kernel_copts() if simd else []) + copts

def vamrmp_hwy_defines():
    """Highway's target policy and the batch width; propagated to every user of //simd:width."""
    return select({
        str(Label("//tools:simd_avx2")): ["HWY_COMPILE_ONLY_STATIC=1"],
        str(Label("//tools:simd_avx512")): ["HWY_COMPILE_ONLY_STATIC=1"],
        str(Label("//tools:simd_avx512_w16")): [
            "HWY_COMPILE_ONLY_STATIC=1",
            "VAMRMP_BATCH_WIDTH=16",
        ],
        str(Label("//tools:simd_portable")): ["HWY_COMPILE_ONLY_EMU128=1"],
        # SSSE3 adds compile time and nothing SSE4 lacks for float kernels;
        # a CPU without SSE4 still gets the EMU128 fallback. AVX-512 at 8
        # lanes is no faster than AVX2 (see the module comment).
        "//conditions:default": ["HWY_DISABLED_TARGETS=(HWY_SSSE3|HWY_AVX3|HWY_AVX3_DL)"],
    })

def vamrmp_cc_library(name, simd = False, copts = [], **kwargs):
    """cc_library with project warnings; `simd = True` adds the kernel copts (ISA flags, -O3)."""
    native.cc_library(
        name = name,
        copts = _copts(simd, copts),
        **kwargs
    )

def vamrmp_cc_binary(name, simd = False, copts = [], **kwargs):
    native.cc_binary(
        name = name,
        copts = _copts(simd, copts),
        **kwargs
    )

def vamrmp_cc_test(name, simd = False, copts = [], deps = [], **kwargs):
    """cc_test linked with gtest_main (and //tools:lsan_suppressions)."""
    native.cc_test(
        name = name,
        copts = _copts(simd, copts),
        deps = deps + ["@googletest//:gtest_main", str(Label("//tools:lsan_suppressions"))],
        **kwargs
    )

def vamrmp_cc_benchmark(name, simd = False, copts = [], deps = [], tags = [], args = [], **kwargs):
    """A Google Benchmark binary, plus `<name>_smoke`: a test that runs it once briefly.

    Real numbers come from `bazel run -c opt //pkg:<name>`; the smoke test
    only proves that every benchmark still runs.
    """
    native.cc_binary(
        name = name,
        testonly = True,
        copts = _copts(simd, copts),
        deps = deps + ["@benchmark//:benchmark"],
        tags = tags + ["benchmark"],
        **kwargs
    )
    native.sh_test(
        name = name + "_smoke",
        srcs = [str(Label("//tools:run_benchmark_smoke.sh"))],
        args = ["$(location :%s)" % name] + args,
        data = [":" + name],
        tags = tags + ["benchmark"],
        size = "medium",
    )
