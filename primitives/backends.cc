#include "primitives/backends.h"

#include <utility>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "primitives/baselines/fcl_backend.h"
#include "primitives/baselines/sequential_sphere.h"
#include "primitives/motion_validation.h"

namespace vamrmp {

const std::vector<std::string>& ValidationBackendNames() {
  static const std::vector<std::string> names = {"vamrmp", "ss", "fcl"};
  return names;
}

absl::StatusOr<std::unique_ptr<ValidationBackend>> MakeValidationBackend(
    const std::string& name, std::shared_ptr<const Team> team) {
  if (team == nullptr) return absl::InvalidArgumentError("no team given");
  if (name == "vamrmp") return MakeVamrmpBackend(std::move(team));
  if (name == "ss" || name == "sequential_sphere") {
    return MakeSequentialSphereBackend(std::move(team));
  }
  if (name == "fcl") return MakeFclBackend(std::move(team));
  return absl::InvalidArgumentError(absl::StrFormat(
      "unknown validation backend '%s' (known: %s)", name,
      absl::StrJoin(ValidationBackendNames(), ", ")));
}

}  // namespace vamrmp
