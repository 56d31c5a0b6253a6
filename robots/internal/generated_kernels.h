// The programs of the generated FK kernels and the generated self-collision
// layouts (robots/internal/chain_codegen.h), and which kernel runs a
// program. chain_fk.inc needs this header first.
#ifndef VAMRMP_ROBOTS_INTERNAL_GENERATED_KERNELS_H_
#define VAMRMP_ROBOTS_INTERNAL_GENERATED_KERNELS_H_

#include "robots/internal/chain_program.h"
#include "robots/internal/generated/panda50_program.h"         // IWYU pragma: export
#include "robots/internal/generated/panda50_self.h"            // IWYU pragma: export
#include "robots/internal/generated/panda59_program.h"         // IWYU pragma: export
#include "robots/internal/generated/panda59_self.h"            // IWYU pragma: export
#include "robots/internal/generated/panda_covering_program.h"  // IWYU pragma: export
#include "robots/internal/generated/panda_covering_self.h"     // IWYU pragma: export
#include "robots/internal/generated/ur5_program.h"             // IWYU pragma: export
#include "robots/internal/generated/ur5_self.h"                // IWYU pragma: export

namespace vamrmp {

struct RobotLayout;

namespace robots_internal {

// The generated kernel of the program equal to prog (SameProgram), or
// ChainKernel::kWalk.
ChainKernel GeneratedKernelFor(const ChainProgram& prog);

// The generated model whose self-collision layout (<name>_self.h) equals
// layout's, bit for bit, or ChainKernel::kWalk (the generic kernel).
ChainKernel GeneratedSelfKernelFor(const RobotLayout& layout);

}  // namespace robots_internal
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_GENERATED_KERNELS_H_
