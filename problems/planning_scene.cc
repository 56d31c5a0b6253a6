#include "problems/planning_scene.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "problems/internal/yaml_fields.h"

namespace vamrmp {
namespace {

using problems_internal::YamlField;

// A pose given as {position, orientation} (sequences or maps).
absl::StatusOr<Pose> ReadPose(const YamlField& f) {
  absl::StatusOr<YamlField> position = f.Required("position");
  if (!position.ok()) return position.status();
  absl::StatusOr<std::vector<double>> p = position->Doubles(3, {"x", "y", "z"});
  if (!p.ok()) return p.status();
  Rotation3 R;
  const YamlField orientation = f.Get("orientation");
  if (orientation.present()) {
    absl::StatusOr<std::vector<double>> q = orientation.Doubles(4, {"x", "y", "z", "w"});
    if (!q.ok()) return q.status();
    absl::StatusOr<Rotation3> r =
        RotationFromQuaternion((*q)[0], (*q)[1], (*q)[2], (*q)[3],
                               absl::StrCat(orientation.file, ": ", orientation.path));
    if (!r.ok()) return r.status();
    R = *r;
  }
  return Pose(R, {float((*p)[0]), float((*p)[1]), float((*p)[2])});
}

absl::Status AddPrimitive(const YamlField& primitive, const Pose& X_WP, const std::string& object,
                          Environment* env) {
  absl::StatusOr<YamlField> type_field = primitive.Required("type");
  if (!type_field.ok()) return type_field.status();
  absl::StatusOr<std::string> type = type_field->String();
  if (!type.ok()) return type.status();
  std::string t = *type;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  absl::StatusOr<YamlField> dims_field = primitive.Required("dimensions");
  if (!dims_field.ok()) return dims_field.status();
  auto dims = [&](int n) { return dims_field->Doubles(n); };
  auto positive = [&](const std::vector<double>& d) -> absl::Status {
    for (double v : d) {
      if (!(v > 0)) {
        return dims_field->Error(absl::StrFormat("object '%s': sizes must be positive, got [%s]",
                                                 object, absl::StrJoin(d, ", ")));
      }
    }
    return absl::OkStatus();
  };
  absl::Status added;
  if (t == "box") {
    absl::StatusOr<std::vector<double>> d = dims(3);
    if (!d.ok()) return d.status();
    if (absl::Status s = positive(*d); !s.ok()) return s;
    added = env->AddCuboid(
        {X_WP, {float((*d)[0] / 2), float((*d)[1] / 2), float((*d)[2] / 2)}});
  } else if (t == "cylinder") {
    absl::StatusOr<std::vector<double>> d = dims(2);  // height, radius
    if (!d.ok()) return d.status();
    if (absl::Status s = positive(*d); !s.ok()) return s;
    const Vector3 half = X_WP.RotateVector({0, 0, float((*d)[0] / 2)});
    const Vector3 c = X_WP.translation();
    added = env->AddCylinder({c - half, c + half, float((*d)[1])});
  } else if (t == "sphere") {
    absl::StatusOr<std::vector<double>> d = dims(1);
    if (!d.ok()) return d.status();
    if (absl::Status s = positive(*d); !s.ok()) return s;
    added = env->AddSphere({X_WP.translation(), float((*d)[0])});
  } else {
    return type_field->Error(absl::StrFormat(
        "object '%s': primitive type '%s' is not supported (box, cylinder, sphere)", object,
        *type));
  }
  if (!added.ok()) {
    return primitive.Error(absl::StrCat("object '", object, "': ", added.message()));
  }
  return absl::OkStatus();
}

absl::Status AddObject(const YamlField& object, const PlanningSceneOptions& options,
                       Environment* env) {
  std::string id = "(no id)";
  if (const YamlField f = object.Get("id"); f.present()) {
    absl::StatusOr<std::string> s = f.String();
    if (!s.ok()) return s.status();
    id = *s;
  }
  for (const char* unsupported : {"meshes", "mesh_poses", "planes", "plane_poses"}) {
    const YamlField f = object.Get(unsupported);
    if (f.present() && !(f.IsSequence() && f.node.size() == 0)) {
      return f.Error(absl::StrFormat("object '%s' has %s: only box, cylinder and sphere "
                                     "primitives are supported",
                                     id, unsupported));
    }
  }
  if (const YamlField op = object.Get("operation"); op.present()) {
    const std::string v = op.IsScalar() ? op.node.Scalar() : "";
    if (v != "0" && v != "ADD" && v != "add") {
      return op.Error(absl::StrFormat("object '%s': operation '%s' is not supported (only ADD)",
                                      id, v));
    }
  }
  if (const YamlField frame = object.Get("header").Get("frame_id"); frame.present()) {
    absl::StatusOr<std::string> name = frame.String();
    if (!name.ok()) return name.status();
    if (!name->empty() && std::find(options.world_frames.begin(), options.world_frames.end(),
                                    *name) == options.world_frames.end()) {
      return frame.Error(absl::StrFormat("object '%s' is in frame '%s'; known frames: %s", id,
                                         *name, absl::StrJoin(options.world_frames, ", ")));
    }
  }
  Pose X_WO;  // the object's pose; primitive poses are relative to it
  if (const YamlField pose = object.Get("pose"); pose.present()) {
    absl::StatusOr<Pose> p = ReadPose(pose);
    if (!p.ok()) return p.status();
    X_WO = *p;
  }
  const YamlField primitives_field = object.Get("primitives");
  if (!primitives_field.present()) {
    return object.Error(absl::StrFormat("object '%s' has no primitives", id));
  }
  absl::StatusOr<std::vector<YamlField>> primitives = primitives_field.Elements();
  if (!primitives.ok()) return primitives.status();
  absl::StatusOr<YamlField> poses_field = object.Required("primitive_poses");
  if (!poses_field.ok()) return poses_field.status();
  absl::StatusOr<std::vector<YamlField>> poses = poses_field->Elements();
  if (!poses.ok()) return poses.status();
  if (poses->size() != primitives->size()) {
    return poses_field->Error(absl::StrFormat("object '%s' has %d primitives but %d poses", id,
                                              primitives->size(), poses->size()));
  }
  for (std::size_t k = 0; k < primitives->size(); ++k) {
    absl::StatusOr<Pose> X_OP = ReadPose((*poses)[k]);
    if (!X_OP.ok()) return X_OP.status();
    if (absl::Status s = AddPrimitive((*primitives)[k], X_WO * *X_OP, id, env); !s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::StatusOr<Environment> SceneFrom(const YamlField& root, const PlanningSceneOptions& options) {
  if (!root.IsMap()) return root.Error("expected a PlanningScene (a map)");
  absl::StatusOr<YamlField> world = root.Required("world");
  if (!world.ok()) return world.status();
  Environment env;
  const YamlField objects = world->Get("collision_objects");
  if (!objects.present()) return env;  // an empty world
  absl::StatusOr<std::vector<YamlField>> list = objects.Elements();
  if (!list.ok()) return list.status();
  for (const YamlField& object : *list) {
    if (absl::Status s = AddObject(object, options, &env); !s.ok()) return s;
  }
  if (const YamlField attached = root.Get("robot_state").Get("attached_collision_objects");
      attached.present() && attached.node.size() > 0) {
    return attached.Error("attached collision objects are not supported");
  }
  return env;
}

}  // namespace

absl::StatusOr<Rotation3> RotationFromQuaternion(double x, double y, double z, double w,
                                                 const std::string& what) {
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  if (!(std::abs(n - 1.0) <= kQuaternionNormTolerance)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: quaternion [%g, %g, %g, %g] has norm %g, not 1", what, x, y, z, w, n));
  }
  x /= n, y /= n, z /= n, w /= n;
  Rotation3 R;
  R.r[0][0] = float(1 - 2 * (y * y + z * z));
  R.r[0][1] = float(2 * (x * y - z * w));
  R.r[0][2] = float(2 * (x * z + y * w));
  R.r[1][0] = float(2 * (x * y + z * w));
  R.r[1][1] = float(1 - 2 * (x * x + z * z));
  R.r[1][2] = float(2 * (y * z - x * w));
  R.r[2][0] = float(2 * (x * z - y * w));
  R.r[2][1] = float(2 * (y * z + x * w));
  R.r[2][2] = float(1 - 2 * (x * x + y * y));
  return R;
}

absl::StatusOr<Environment> LoadPlanningScene(const std::string& path,
                                              const PlanningSceneOptions& options) {
  absl::StatusOr<YamlField> root = problems_internal::LoadYamlFile(path);
  if (!root.ok()) return root.status();
  return SceneFrom(*root, options);
}

absl::StatusOr<Environment> ParsePlanningScene(const std::string& text, const std::string& name,
                                               const PlanningSceneOptions& options) {
  absl::StatusOr<YamlField> root = problems_internal::ParseYaml(text, name);
  if (!root.ok()) return root.status();
  return SceneFrom(*root, options);
}

}  // namespace vamrmp
