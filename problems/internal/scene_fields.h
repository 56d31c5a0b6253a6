// Reading and writing MoveIt collision objects and poses, shared by the
// PlanningScene reader and our multi-robot problem files.
#ifndef VAMRMP_PROBLEMS_INTERNAL_SCENE_FIELDS_H_
#define VAMRMP_PROBLEMS_INTERNAL_SCENE_FIELDS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "geometry/environment.h"
#include "geometry/pose.h"
#include "problems/internal/yaml_fields.h"
#include "problems/planning_scene.h"

namespace vamrmp {
namespace problems_internal {

// {position, orientation} as sequences ([x, y, z], [x, y, z, w]) or maps.
absl::StatusOr<Pose> ReadPose(const YamlField& f);
// The obstacles of a `world` map (its collision_objects) added to `env`.
absl::Status ReadWorld(const YamlField& world, const PlanningSceneOptions& options,
                       Environment* env);

// "[a, b, c]" with every value at 9 significant digits (a float survives
// the round trip through text).
std::string NumberListYaml(const std::vector<double>& values);

// "{position: [..], orientation: [x, y, z, w]}" with every float exact
// (%.9g) and the quaternion of the rotation (to double precision).
std::string PoseYaml(const Pose& X);
// The environment as a `collision_objects:` list at `indent` spaces: boxes,
// cylinders and spheres in MoveIt's schema, capsules as our "capsule"
// extension (see planning_scene.h).
std::string CollisionObjectsYaml(const Environment& env, int indent);

}  // namespace problems_internal
}  // namespace vamrmp

#endif  // VAMRMP_PROBLEMS_INTERNAL_SCENE_FIELDS_H_
