#include "problems/motion_plan_request.h"

#include <algorithm>
#include <optional>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "problems/internal/yaml_fields.h"

namespace vamrmp {
namespace {

using problems_internal::YamlField;

int JointIndex(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

absl::StatusOr<std::vector<float>> ReadStart(const YamlField& root,
                                             const std::vector<std::string>& joints) {
  absl::StatusOr<YamlField> start = root.Required("start_state");
  if (!start.ok()) return start.status();
  absl::StatusOr<YamlField> state = start->Required("joint_state");
  if (!state.ok()) return state.status();
  absl::StatusOr<YamlField> names_field = state->Required("name");
  if (!names_field.ok()) return names_field.status();
  absl::StatusOr<YamlField> positions_field = state->Required("position");
  if (!positions_field.ok()) return positions_field.status();
  absl::StatusOr<std::vector<YamlField>> names = names_field->Elements();
  if (!names.ok()) return names.status();
  absl::StatusOr<std::vector<double>> positions = positions_field->Doubles();
  if (!positions.ok()) return positions.status();
  if (positions->size() != names->size()) {
    return positions_field->Error(absl::StrFormat("%d positions for %d joint names",
                                                  positions->size(), names->size()));
  }
  std::vector<std::optional<float>> q(joints.size());
  for (std::size_t k = 0; k < names->size(); ++k) {
    absl::StatusOr<std::string> name = (*names)[k].String();
    if (!name.ok()) return name.status();
    const int j = JointIndex(joints, *name);
    if (j < 0) continue;  // a joint the robot does not plan (see the header)
    if (q[j].has_value()) return (*names)[k].Error("joint '" + *name + "' appears twice");
    q[j] = static_cast<float>((*positions)[k]);
  }
  std::vector<float> out;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (!q[j].has_value()) {
      return names_field->Error("no position for planning joint '" + joints[j] + "'");
    }
    out.push_back(*q[j]);
  }
  return out;
}

absl::StatusOr<std::vector<float>> ReadGoal(const YamlField& root,
                                            const std::vector<std::string>& joints) {
  const YamlField goals_field = root.Get("goal_constraints");
  if (!goals_field.present()) return root.Error("missing 'goal_constraints': no goal");
  absl::StatusOr<std::vector<YamlField>> goals = goals_field.Elements();
  if (!goals.ok()) return goals.status();
  if (goals->empty()) return goals_field.Error("no goal");
  if (goals->size() > 1) {
    return goals_field.Error(absl::StrFormat(
        "%d alternative goals; only one goal (of joint constraints) is supported", goals->size()));
  }
  const YamlField& goal = (*goals)[0];
  for (const char* other : {"position_constraints", "orientation_constraints",
                            "visibility_constraints"}) {
    const YamlField f = goal.Get(other);
    if (f.present() && !(f.IsSequence() && f.node.size() == 0)) {
      return f.Error("only joint constraints are supported as a goal");
    }
  }
  absl::StatusOr<YamlField> constraints_field = goal.Required("joint_constraints");
  if (!constraints_field.ok()) return constraints_field.status();
  absl::StatusOr<std::vector<YamlField>> constraints = constraints_field->Elements();
  if (!constraints.ok()) return constraints.status();
  std::vector<std::optional<float>> q(joints.size());
  for (const YamlField& c : *constraints) {
    absl::StatusOr<YamlField> name_field = c.Required("joint_name");
    if (!name_field.ok()) return name_field.status();
    absl::StatusOr<std::string> name = name_field->String();
    if (!name.ok()) return name.status();
    const int j = JointIndex(joints, *name);
    if (j < 0) {
      return name_field->Error(absl::StrFormat("unknown joint '%s' (the robot plans %s)", *name,
                                               absl::StrJoin(joints, ", ")));
    }
    if (q[j].has_value()) return name_field->Error("joint '" + *name + "' constrained twice");
    absl::StatusOr<YamlField> position = c.Required("position");
    if (!position.ok()) return position.status();
    absl::StatusOr<double> v = position->Double();
    if (!v.ok()) return v.status();
    q[j] = static_cast<float>(*v);
  }
  std::vector<float> out;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (!q[j].has_value()) {
      return constraints_field->Error("no goal for planning joint '" + joints[j] + "'");
    }
    out.push_back(*q[j]);
  }
  return out;
}

absl::StatusOr<JointRequest> RequestFrom(const YamlField& root,
                                         const std::vector<std::string>& joints) {
  if (!root.IsMap()) return root.Error("expected a MotionPlanRequest (a map)");
  if (joints.empty()) return root.Error("the robot has no planning joints");
  JointRequest r;
  absl::StatusOr<std::vector<float>> start = ReadStart(root, joints);
  if (!start.ok()) return start.status();
  absl::StatusOr<std::vector<float>> goal = ReadGoal(root, joints);
  if (!goal.ok()) return goal.status();
  r.start = *std::move(start);
  r.goal = *std::move(goal);
  if (const YamlField g = root.Get("group_name"); g.present()) {
    absl::StatusOr<std::string> s = g.String();
    if (!s.ok()) return s.status();
    r.group_name = *s;
  }
  return r;
}

}  // namespace

absl::StatusOr<JointRequest> LoadMotionPlanRequest(const std::string& path,
                                                   const std::vector<std::string>& joint_names) {
  absl::StatusOr<YamlField> root = problems_internal::LoadYamlFile(path);
  if (!root.ok()) return root.status();
  return RequestFrom(*root, joint_names);
}

absl::StatusOr<JointRequest> ParseMotionPlanRequest(const std::string& text,
                                                    const std::string& name,
                                                    const std::vector<std::string>& joint_names) {
  absl::StatusOr<YamlField> root = problems_internal::ParseYaml(text, name);
  if (!root.ok()) return root.status();
  return RequestFrom(*root, joint_names);
}

}  // namespace vamrmp
