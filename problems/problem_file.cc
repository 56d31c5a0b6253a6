#include "problems/problem_file.h"

#include <fstream>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "problems/internal/scene_fields.h"
#include "problems/internal/yaml_fields.h"
#include "robots/panda.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace {

using problems_internal::YamlField;

std::string Floats(const std::vector<float>& v) {
  return problems_internal::NumberListYaml(std::vector<double>(v.begin(), v.end()));
}

absl::StatusOr<std::vector<float>> ReadFloats(const YamlField& f, std::size_t n) {
  absl::StatusOr<std::vector<double>> v = f.Doubles(static_cast<int>(n));
  if (!v.ok()) return v.status();
  return std::vector<float>(v->begin(), v->end());
}

// The model a robot entry names.
absl::StatusOr<RobotModel> ReadModel(const YamlField& robot) {
  absl::StatusOr<YamlField> model_field = robot.Required("model");
  if (!model_field.ok()) return model_field.status();
  absl::StatusOr<std::string> model = model_field->String();
  if (!model.ok()) return model.status();
  if (*model == "panda") return PandaModel();
  if (*model != "mobile_sphere" && *model != "flying_sphere") {
    return model_field->Error(absl::StrFormat(
        "unknown model '%s' (known: panda, mobile_sphere, flying_sphere)", *model));
  }
  const bool flying = *model == "flying_sphere";
  const std::size_t dof = flying ? 3 : 2;
  absl::StatusOr<YamlField> radius_field = robot.Required("radius");
  if (!radius_field.ok()) return radius_field.status();
  absl::StatusOr<double> radius = radius_field->Double();
  if (!radius.ok()) return radius.status();
  // Bounds default to the model's own.
  absl::StatusOr<RobotModel> defaults =
      flying ? FlyingSphereModel(float(*radius)) : MobileSphereModel(float(*radius));
  if (!defaults.ok()) return radius_field->Error(std::string(defaults.status().message()));
  std::vector<float> lower = defaults->description().lower, upper = defaults->description().upper;
  for (auto [key, out] : {std::make_pair("lower", &lower), std::make_pair("upper", &upper)}) {
    if (const YamlField f = robot.Get(key); f.present()) {
      absl::StatusOr<std::vector<float>> v = ReadFloats(f, dof);
      if (!v.ok()) return v.status();
      *out = *v;
    }
  }
  absl::StatusOr<RobotModel> m =
      flying ? FlyingSphereModel(float(*radius), {lower[0], lower[1], lower[2]},
                                 {upper[0], upper[1], upper[2]})
             : MobileSphereModel(float(*radius), {lower[0], lower[1]}, {upper[0], upper[1]});
  if (!m.ok()) return robot.Error(std::string(m.status().message()));
  return m;
}

absl::StatusOr<PlanningProblem> ProblemFrom(const YamlField& root) {
  if (!root.IsMap()) return root.Error("expected a problem (a map with robots and world)");
  absl::StatusOr<YamlField> robots_field = root.Required("robots");
  if (!robots_field.ok()) return robots_field.status();
  absl::StatusOr<std::vector<YamlField>> robots = robots_field->Elements();
  if (!robots.ok()) return robots.status();
  if (robots->empty()) return robots_field->Error("no robots");
  PlanningProblem p;
  std::vector<TeamMember> members;
  for (const YamlField& robot : *robots) {
    absl::StatusOr<RobotModel> model = ReadModel(robot);
    if (!model.ok()) return model.status();
    Mount mount;
    if (const YamlField base = robot.Get("base"); base.present()) {
      absl::StatusOr<Pose> X_WB = problems_internal::ReadPose(base);
      if (!X_WB.ok()) return X_WB.status();
      absl::StatusOr<Mount> m = Mount::FromPose(*X_WB);
      if (!m.ok()) return base.Error(std::string(m.status().message()));
      mount = *m;
    }
    for (auto [key, out] : {std::make_pair("start", &p.start), std::make_pair("goal", &p.goal)}) {
      absl::StatusOr<YamlField> f = robot.Required(key);
      if (!f.ok()) return f.status();
      absl::StatusOr<std::vector<float>> q = ReadFloats(*f, model->dof());
      if (!q.ok()) return q.status();
      out->push_back(*std::move(q));
    }
    members.push_back({*std::move(model), mount});
  }
  Environment world;
  if (const YamlField w = root.Get("world"); w.present()) {
    if (absl::Status s = problems_internal::ReadWorld(w, {{"world"}}, &world); !s.ok()) return s;
  }
  absl::StatusOr<std::shared_ptr<const Team>> team =
      Team::Create(std::move(members), std::move(world));
  if (!team.ok()) return root.Error(std::string(team.status().message()));
  p.team = *std::move(team);
  return p;
}

}  // namespace

absl::StatusOr<PlanningProblem> LoadProblemFile(const std::string& path) {
  absl::StatusOr<YamlField> root = problems_internal::LoadYamlFile(path);
  if (!root.ok()) return root.status();
  return ProblemFrom(*root);
}

absl::StatusOr<PlanningProblem> ParseProblemFile(const std::string& text, const std::string& name) {
  absl::StatusOr<YamlField> root = problems_internal::ParseYaml(text, name);
  if (!root.ok()) return root.status();
  return ProblemFrom(*root);
}

absl::StatusOr<std::string> ProblemYaml(const PlanningProblem& p) {
  if (p.team == nullptr) return absl::InvalidArgumentError("problem has no team");
  const Team& team = *p.team;
  if (p.start.size() != team.size() || p.goal.size() != team.size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "problem has %d robots but %d starts and %d goals", team.size(), p.start.size(),
        p.goal.size()));
  }
  std::string out = "# A VA-MRMP planning problem (problems/problem_file.h).\nrobots:\n";
  for (std::size_t i = 0; i < team.size(); ++i) {
    const RobotDescription& d = team.model(i).description();
    absl::StrAppend(&out, "  - model: ", d.name, "\n");
    if (d.name == "mobile_sphere" || d.name == "flying_sphere") {
      absl::StrAppend(&out, "    radius: ", absl::StrFormat("%.9g", d.spheres[0].radius), "\n",
                      "    lower: ", Floats(d.lower), "\n", "    upper: ", Floats(d.upper), "\n");
    } else if (d.name != PandaModel().name()) {
      return absl::InvalidArgumentError(
          absl::StrFormat("robot %d: model '%s' has no name in the problem format", i, d.name));
    }
    absl::StrAppend(&out, "    base: ", problems_internal::PoseYaml(team.mount(i).X_WB()), "\n",
                    "    start: ", Floats(p.start[i]), "\n", "    goal: ", Floats(p.goal[i]),
                    "\n");
  }
  absl::StrAppend(&out, "world:\n", problems_internal::CollisionObjectsYaml(team.world(), 2));
  return out;
}

absl::Status SaveProblemFile(const PlanningProblem& problem, const std::string& path) {
  absl::StatusOr<std::string> text = ProblemYaml(problem);
  if (!text.ok()) return text.status();
  std::ofstream out(path);
  if (!out) return absl::PermissionDeniedError(absl::StrCat(path, ": cannot write the file"));
  out << *text;
  out.close();
  if (!out) return absl::DataLossError(absl::StrCat(path, ": writing failed"));
  return absl::OkStatus();
}

}  // namespace vamrmp
