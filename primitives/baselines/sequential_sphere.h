// The "ss" (sequential sphere) baseline: the same sphere model as "vamrmp",
// evaluated one timestep and one sphere pair at a time with plain scalar
// code; timesteps are scanned in order and the first collision ends the call.
// Against "vamrmp" it measures what SIMD batching and rake packing buy; its
// answers are identical to "vamrmp"'s (same float operations; tested).
//
//   std::unique_ptr<ValidationBackend> ss = MakeSequentialSphereBackend(team);
//
// MvOptions::order and ::packing do not apply (it always scans linearly);
// check_environment and early_termination do.
#ifndef VAMRMP_PRIMITIVES_BASELINES_SEQUENTIAL_SPHERE_H_
#define VAMRMP_PRIMITIVES_BASELINES_SEQUENTIAL_SPHERE_H_

#include <memory>

#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

std::unique_ptr<ValidationBackend> MakeSequentialSphereBackend(std::shared_ptr<const Team> team);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_SEQUENTIAL_SPHERE_H_
