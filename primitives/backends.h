// Validation backends by name, for experiments and planners that take a
// `--backend` flag.
//
//   absl::StatusOr<std::unique_ptr<ValidationBackend>> mv = MakeValidationBackend("ss", team);
#ifndef VAMRMP_PRIMITIVES_BACKENDS_H_
#define VAMRMP_PRIMITIVES_BACKENDS_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

// "vamrmp", "ss" (also "sequential_sphere") or "fcl"; anything else is
// kInvalidArgument naming the value and the known names.
absl::StatusOr<std::unique_ptr<ValidationBackend>> MakeValidationBackend(
    const std::string& name, std::shared_ptr<const Team> team);

// The canonical names, in the order experiments list them.
const std::vector<std::string>& ValidationBackendNames();

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BACKENDS_H_
