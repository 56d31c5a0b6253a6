#include "primitives/baselines/mesh_certifier.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "primitives/baselines/fcl_backend.h"

namespace vamrmp {

std::string MeshCertificate::ToString() const {
  if (mesh_valid) return "mesh-valid";
  std::vector<std::string> parts;
  if (!robots_hitting_environment.empty()) {
    parts.push_back(absl::StrCat(robots_hitting_environment.size() == 1 ? "robot " : "robots ",
                                 absl::StrJoin(robots_hitting_environment, ", "),
                                 " vs environment/itself"));
  }
  if (first_robot_conflict.has_value()) {
    parts.push_back(absl::StrCat("robots ", first_robot_conflict->robot_i, " and ",
                                 first_robot_conflict->robot_j, " at t=",
                                 first_robot_conflict->t));
  }
  return absl::StrCat("collides as meshes: ", absl::StrJoin(parts, "; "));
}

absl::StatusOr<MeshCertifier> MeshCertifier::Create(std::shared_ptr<const Team> team) {
  absl::StatusOr<std::unique_ptr<ValidationBackend>> fcl = MakeFclBackend(std::move(team));
  if (!fcl.ok()) return fcl.status();
  return MeshCertifier(*std::move(fcl));
}

absl::StatusOr<MeshCertificate> MeshCertifier::Certify(const PathSet& paths) {
  MvOptions exhaustive;
  exhaustive.early_termination = false;
  absl::StatusOr<bool> valid = fcl_->MotionValidation(paths, exhaustive);
  if (!valid.ok()) return valid.status();
  MeshCertificate c;
  c.mesh_valid = *valid;
  if (c.mesh_valid) return c;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    absl::StatusOr<bool> ok = fcl_->RobotMotionValid(static_cast<int>(i), paths[i]);
    if (!ok.ok()) return ok.status();
    if (!*ok) c.robots_hitting_environment.push_back(static_cast<int>(i));
  }
  absl::StatusOr<std::optional<Conflict>> conflict = fcl_->FindFirstConflict(paths);
  if (!conflict.ok()) return conflict.status();
  c.first_robot_conflict = *conflict;
  return c;
}

}  // namespace vamrmp
