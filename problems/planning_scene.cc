#include "problems/planning_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "problems/internal/scene_fields.h"
#include "problems/internal/yaml_fields.h"

namespace vamrmp {
namespace problems_internal {
namespace {


// The unit quaternion (x, y, z, w) of a rotation matrix (Shepperd's method,
// in double).
std::array<double, 4> Quaternion(const Rotation3& R) {
  const double m00 = R.r[0][0], m11 = R.r[1][1], m22 = R.r[2][2];
  const double trace = m00 + m11 + m22;
  double x, y, z, w;
  if (trace > 0) {
    const double s = 2 * std::sqrt(1 + trace);
    w = s / 4;
    x = (double(R.r[2][1]) - R.r[1][2]) / s;
    y = (double(R.r[0][2]) - R.r[2][0]) / s;
    z = (double(R.r[1][0]) - R.r[0][1]) / s;
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2 * std::sqrt(1 + m00 - m11 - m22);
    w = (double(R.r[2][1]) - R.r[1][2]) / s;
    x = s / 4;
    y = (double(R.r[0][1]) + R.r[1][0]) / s;
    z = (double(R.r[0][2]) + R.r[2][0]) / s;
  } else if (m11 > m22) {
    const double s = 2 * std::sqrt(1 + m11 - m00 - m22);
    w = (double(R.r[0][2]) - R.r[2][0]) / s;
    x = (double(R.r[0][1]) + R.r[1][0]) / s;
    y = s / 4;
    z = (double(R.r[1][2]) + R.r[2][1]) / s;
  } else {
    const double s = 2 * std::sqrt(1 + m22 - m00 - m11);
    w = (double(R.r[1][0]) - R.r[0][1]) / s;
    x = (double(R.r[0][2]) + R.r[2][0]) / s;
    y = (double(R.r[1][2]) + R.r[2][1]) / s;
    z = s / 4;
  }
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  return {x / n, y / n, z / n, w / n};
}

// The rotation of a unit quaternion (x, y, z, w).
Rotation3 UnitQuaternionToRotation(double x, double y, double z, double w) {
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

// The rotation that maps z onto the unit vector u (cylinder and capsule
// axes): the quaternion (z x u, 1 + z.u), normalised; it vanishes for u = -z.
Rotation3 RotationZTo(const Vector3& u) {
  const double x = -u.y, y = u.x, w = 1.0 + u.z;
  const double n = std::sqrt(x * x + y * y + w * w);
  if (n < 1e-9) return Rotation3::RotX(kPi);
  return UnitQuaternionToRotation(x / n, y / n, 0, w / n);
}

}  // namespace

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

namespace {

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
  } else if (t == "capsule") {  // our extension: [length, radius], axis along z
    absl::StatusOr<std::vector<double>> d = dims(2);
    if (!d.ok()) return d.status();
    if (absl::Status s = positive(*d); !s.ok()) return s;
    const Vector3 half = X_WP.RotateVector({0, 0, float((*d)[0] / 2)});
    const Vector3 c = X_WP.translation();
    added = env->AddCapsule({c - half, c + half, float((*d)[1])});
  } else if (t == "sphere") {
    absl::StatusOr<std::vector<double>> d = dims(1);
    if (!d.ok()) return d.status();
    if (absl::Status s = positive(*d); !s.ok()) return s;
    added = env->AddSphere({X_WP.translation(), float((*d)[0])});
  } else {
    return type_field->Error(absl::StrFormat(
        "object '%s': primitive type '%s' is not supported (box, cylinder, sphere, capsule)", object,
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

}  // namespace

absl::Status ReadWorld(const YamlField& world, const PlanningSceneOptions& options,
                       Environment* env) {
  const YamlField objects = world.Get("collision_objects");
  if (!objects.present()) return absl::OkStatus();  // an empty world
  absl::StatusOr<std::vector<YamlField>> list = objects.Elements();
  if (!list.ok()) return list.status();
  for (const YamlField& object : *list) {
    if (absl::Status s = AddObject(object, options, env); !s.ok()) return s;
  }
  return absl::OkStatus();
}

std::string NumberListYaml(const std::vector<double>& values) {
  std::vector<std::string> parts;
  for (double x : values) parts.push_back(absl::StrFormat("%.9g", x));
  return absl::StrCat("[", absl::StrJoin(parts, ", "), "]");
}

std::string PoseYaml(const Pose& X) {
  const Vector3& p = X.translation();
  const std::array<double, 4> q = Quaternion(X.rotation());
  return absl::StrCat("{position: ", NumberListYaml({p.x, p.y, p.z}),
                      ", orientation: ", NumberListYaml({q[0], q[1], q[2], q[3]}), "}");
}

std::string CollisionObjectsYaml(const Environment& env, int indent) {
  const std::string pad(indent, ' ');
  std::string out = pad + "collision_objects:";
  if (env.empty()) return out + " []\n";
  out += "\n";
  int n = 0;
  auto object = [&](const char* kind, const std::string& type, const std::string& dims,
                    const Pose& X) {
    absl::StrAppend(&out, pad, "  - id: ", kind, n++, "\n", pad, "    primitives: [{type: ", type,
                    ", dimensions: ", dims, "}]\n", pad, "    primitive_poses: [", PoseYaml(X),
                    "]\n");
  };
  for (const Cuboid& c : env.cuboids()) {
    const Vector3& h = c.half_extents;
    object("box", "box", NumberListYaml({2.0 * h.x, 2.0 * h.y, 2.0 * h.z}), c.X_WC);
  }
  auto axial = [&](const char* type, const Vector3& p0, const Vector3& p1, float radius) {
    const double dx = double(p1.x) - p0.x, dy = double(p1.y) - p0.y, dz = double(p1.z) - p0.z;
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
    const Vector3 u{float(dx / length), float(dy / length), float(dz / length)};
    const Vector3 c{float((double(p0.x) + p1.x) / 2), float((double(p0.y) + p1.y) / 2),
                    float((double(p0.z) + p1.z) / 2)};
    object(type, type, NumberListYaml({length, radius}), Pose(RotationZTo(u), c));
  };
  for (const Cylinder& c : env.cylinders()) axial("cylinder", c.p0, c.p1, c.radius);
  for (const Capsule& c : env.capsules()) axial("capsule", c.p0, c.p1, c.radius);
  for (const Sphere& s : env.spheres()) {
    object("sphere", "sphere", NumberListYaml({s.radius}), Pose::FromTranslation(s.center));
  }
  return out;
}

}  // namespace problems_internal

namespace {

using problems_internal::YamlField;

absl::StatusOr<Environment> SceneFrom(const YamlField& root, const PlanningSceneOptions& options) {
  if (!root.IsMap()) return root.Error("expected a PlanningScene (a map)");
  absl::StatusOr<YamlField> world = root.Required("world");
  if (!world.ok()) return world.status();
  Environment env;
  if (absl::Status s = problems_internal::ReadWorld(*world, options, &env); !s.ok()) return s;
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
  return problems_internal::UnitQuaternionToRotation(x / n, y / n, z / n, w / n);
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
