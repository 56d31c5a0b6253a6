// Source of a generated FK kernel: one ChainProgram written out as
// constants, and the kernel that runs it without walking it; and the
// model's self-collision layout as constants, for the self-collision
// kernel on constants (FixedSelfCollision, robots/collision-inl.h).
//
// The walk over a program (ChainRun, chain_fk.inc) spends about as many
// instructions on reading the program (loop counters, point and row
// pointers, store offsets, one broadcast per constant) as on the float
// operations themselves. A kernel generated for one program calls the same
// functions of chain_fk.inc on constants the compiler can see, with their
// point loops unrolled (ChainEmitStep<kStraight = true>), so the walk is
// folded away, and the float operations, the same ones in the same order,
// give the same bits.
//
//   bazel run //robots:chain_codegen -- --out_dir=$PWD/robots/internal/generated
//
// writes those of kGeneratedKernels below (every arm shipped in
// third_party/robots: the Panda with each of its sphere models, the UR5;
// checked in); chain_codegen_test fails while the checked-in files differ
// from what the tool would write. CompileChain marks a program equal to a
// generated one (ChainProgram::kernel), and the SIMD kernels then run the
// generated code; the scalar twin always walks. Likewise RobotModel marks a
// layout whose self-collision arrays equal a generated one's
// (RobotLayout::self_kernel), and the SIMD self-collision kernel then runs
// on that model's constants, the same tests in the same order.
#ifndef VAMRMP_ROBOTS_INTERNAL_CHAIN_CODEGEN_H_
#define VAMRMP_ROBOTS_INTERNAL_CHAIN_CODEGEN_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "robots/internal/chain_program.h"
#include "robots/robot_model.h"

namespace vamrmp {
namespace robots_internal {

struct ChainKernelSource {
  // <name>_program.h: the program's constants (a normal header).
  std::string program_header;
  // <name>_fk.inc: the kernel, ChainRun<Name> (included by chain_fk.inc).
  std::string kernel;
  // <name>_self.h: the self-collision layout, struct SelfLayout (a normal
  // header).
  std::string self_header;
};

// `name`: lower case with underscores, used in file, namespace and function
// names ("panda_covering" -> generated_panda_covering, ChainRunPandaCovering); `what`: one line
// saying which model the program is (for the files' comments). The FK
// program is *layout.chain.
ChainKernelSource GenerateChainKernel(const RobotLayout& layout, absl::string_view name,
                                      absl::string_view what);

// The float operations of one configuration's FK by a program (one lane of
// the walk or of its generated kernel: the same operations), the sines and
// cosines apart. Written into each generated kernel's comment; on a CPU
// that issues one full-width multiply per cycle (Zen 1), the multiplies
// alone bound the FK of a batch from below (robots_benchmark,
// BM_FkMultiplyFloor_Simd).
struct ChainOperationCount {
  int multiplies = 0;
  int adds = 0;  // and subtractions
  int negations = 0;
  int sincos = 0;
  int points = 0;  // stored (spheres and group centres, constants included)
};
// Multiplies of one SinCos (simd/batch-inl.h; and 12 adds).
inline constexpr int kSinCosMultiplies = 14;
ChainOperationCount CountChainOperations(const ChainProgram& prog);

// The kernels generated today (robots/internal/generated/), one per
// ChainKernel but kWalk: the program of the model `load` returns.
struct GeneratedKernel {
  const char* name;
  const char* what;
  ChainKernel kernel;
  absl::StatusOr<RobotModel> (*load)();
};
inline constexpr int kNumGeneratedKernels = 4;
extern const GeneratedKernel kGeneratedKernels[kNumGeneratedKernels];

}  // namespace robots_internal
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_CHAIN_CODEGEN_H_
