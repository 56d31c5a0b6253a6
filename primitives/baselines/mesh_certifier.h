// Certifies planned paths on the robots' meshes: re-checks a solution found
// with the sphere model ("vamrmp" or "ss") with FCL on the collision meshes
// ("fcl", baselines/fcl_backend.h) at the same timesteps, so a user learns
// whether a sphere-valid path also holds for the real geometry. Obstacles
// are the team's primitives (cylinders, boxes, ...), checked exactly.
//
//   absl::StatusOr<MeshCertifier> cert = MeshCertifier::Create(team);
//   absl::StatusOr<MeshCertificate> c = cert->Certify(result.paths);
//   if (!c->mesh_valid) std::cerr << c->ToString();  // where the meshes collide
//
// The answer is the FCL backend's exhaustive MotionValidation of the
// padded paths (every relation at every timestep): exactly what
// `--backends=fcl` would say of them. When it fails, the report says which
// robots hit the environment or themselves (RobotMotionValid per robot) and
// the first robot-robot contact (FindFirstConflict). FCL meshes are surfaces:
// a shape wholly inside a link mesh is not seen (geometry/fcl_geometry.h).
// A model without collision meshes is checked as its spheres.
#ifndef VAMRMP_PRIMITIVES_BASELINES_MESH_CERTIFIER_H_
#define VAMRMP_PRIMITIVES_BASELINES_MESH_CERTIFIER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "primitives/path.h"
#include "primitives/team.h"
#include "primitives/validation_backend.h"

namespace vamrmp {

struct MeshCertificate {
  bool mesh_valid = false;
  // When not valid: robots colliding with the environment or themselves at
  // some timestep, and the first robot-robot contact.
  std::vector<int> robots_hitting_environment;
  std::optional<Conflict> first_robot_conflict;

  // "mesh-valid", or what collides ("robot 2 vs environment/itself; robots
  // 0 and 3 at t=41").
  std::string ToString() const;
};

class MeshCertifier {
 public:
  // Loads the team's meshes once (errors: no team, a mesh that fails to
  // load, naming the model, link and file).
  static absl::StatusOr<MeshCertifier> Create(std::shared_ptr<const Team> team);

  // Errors: the paths do not fit the team (as MotionValidation's).
  absl::StatusOr<MeshCertificate> Certify(const PathSet& paths);

 private:
  explicit MeshCertifier(std::unique_ptr<ValidationBackend> fcl) : fcl_(std::move(fcl)) {}
  std::unique_ptr<ValidationBackend> fcl_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_BASELINES_MESH_CERTIFIER_H_
