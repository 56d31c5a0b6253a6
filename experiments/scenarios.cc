#include "experiments/scenarios.h"

#include <algorithm>
#include <random>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "primitives/motion_validation.h"
#include "robots/panda.h"
#include "robots/point_robots.h"

namespace vamrmp {
namespace {

absl::StatusOr<std::vector<TeamMember>> Pandas(const std::vector<Pose>& mounts,
                                               PandaSpheres spheres) {
  std::vector<TeamMember> robots;
  const RobotModel panda = PandaModelWithSpheres(spheres);
  for (const Pose& X_WB : mounts) {
    absl::StatusOr<Mount> m = Mount::FromPose(X_WB);
    if (!m.ok()) return m.status();
    robots.push_back({panda, *m});
  }
  return robots;
}

// One robot's candidate configuration, uniform in its joint bounds.
std::vector<float> UniformConfig(const RobotModel& m, std::mt19937_64& rng) {
  std::vector<float> q(m.dof());
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = std::uniform_real_distribution<float>(m.description().lower[j],
                                                 m.description().upper[j])(rng);
  }
  return q;
}

bool TcpInside(const Team& team, std::size_t i, const std::vector<float>& q,
               const AxisAlignedBox& region) {
  const Vector3 p_BT = PandaTcpPoseScalar(q.data()).translation();
  return region.Contains(team.mount(i).ToWorld(p_BT));
}

// Fills q[i] for every robot in `order` that `fixed` does not already set:
// rejection sampling until robot i is free of itself, the obstacles and every
// robot placed before it.
absl::Status PlaceRobots(const Scenario& s, ValidationBackend& checker, std::mt19937_64& rng,
                         const std::vector<int>& order, bool region, int max_attempts,
                         std::vector<std::vector<float>>* q) {
  const Team& team = *s.team;
  std::vector<int> placed;
  std::vector<RobotPath> paths(team.size(), RobotPath(1));
  auto place = [&](int i) -> absl::Status {
    absl::StatusOr<RobotPath> p = RobotPath::FromStates(team.dimensions()[i], (*q)[i]);
    if (!p.ok()) return p.status();
    paths[i] = *std::move(p);
    placed.push_back(i);
    return absl::OkStatus();
  };
  for (const int i : order) {
    if (!(*q)[i].empty()) {
      if (absl::Status st = place(i); !st.ok()) return st;
      continue;
    }
    std::vector<const RobotPath*> others;
    for (const int j : placed) others.push_back(&paths[j]);
    bool done = false;
    for (int attempt = 0; attempt < max_attempts && !done; ++attempt) {
      std::vector<float> cand = UniformConfig(team.model(i), rng);
      if (region && team.model(i).kind() == RobotKind::kPanda &&
          !TcpInside(team, i, cand, s.ee_region)) {
        continue;
      }
      const absl::StatusOr<RobotPath> state = RobotPath::FromStates(team.dimensions()[i], cand);
      if (!state.ok()) return state.status();
      const absl::StatusOr<bool> ok = checker.PrioritizedMotionValid(i, *state, 0, placed, others);
      if (!ok.ok()) return ok.status();
      if (*ok) {
        (*q)[i] = std::move(cand);
        done = true;
      }
    }
    if (!done) {
      return absl::ResourceExhaustedError(absl::StrFormat(
          "%s: no valid configuration for robot %d in %d samples", s.label, i, max_attempts));
    }
    if (absl::Status st = place(i); !st.ok()) return st;
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<Scenario> MakeScenario(const ScenarioSpec& spec) {
  Scenario s;
  s.spec = spec;
  s.label = ScenarioLabel(spec);
  std::vector<TeamMember> robots;
  Environment env;
  if (spec.name == "cage") {
    absl::StatusOr<std::vector<Pose>> mounts = CageMounts(spec.size);
    if (!mounts.ok()) return mounts.status();
    absl::StatusOr<std::vector<TeamMember>> pandas = Pandas(*mounts, spec.panda_spheres);
    if (!pandas.ok()) return pandas.status();
    robots = std::move(*pandas);
    if (spec.obstacles) env = CageObstacles();
    s.ee_region = CageInterior();
  } else if (spec.name == "cross") {
    absl::StatusOr<std::vector<PlanarStartGoal>> rows = CrossStartsAndGoals(spec.size);
    if (!rows.ok()) return rows.status();
    const absl::StatusOr<RobotModel> disc = MobileSphereModel(
        kCrossRobotRadius, {-kCrossBound, -kCrossBound}, {kCrossBound, kCrossBound});
    if (!disc.ok()) return disc.status();
    for (std::size_t i = 0; i < rows->size(); ++i) robots.push_back({*disc, Mount()});
  } else if (spec.name == "hetero") {
    if (spec.size != 4 && spec.size != 8) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "the hetero scenario has 4 or 8 Pandas (with 8 or 16 spheres), not %d", spec.size));
    }
    absl::StatusOr<std::vector<Pose>> mounts = HeteroPandaMounts(spec.size);
    if (!mounts.ok()) return mounts.status();
    absl::StatusOr<std::vector<TeamMember>> pandas = Pandas(*mounts, spec.panda_spheres);
    if (!pandas.ok()) return pandas.status();
    robots = std::move(*pandas);
    const AxisAlignedBox b = HeteroSphereBounds();
    const absl::StatusOr<RobotModel> ball = FlyingSphereModel(
        kHeteroSphereRadius, {b.lower.x, b.lower.y, b.lower.z}, {b.upper.x, b.upper.y, b.upper.z});
    if (!ball.ok()) return ball.status();
    for (int k = 0; k < 2 * spec.size; ++k) robots.push_back({*ball, Mount()});
    s.ee_region = HeteroCorridor();
  } else {
    return absl::InvalidArgumentError(
        absl::StrFormat("unknown scenario '%s' (known: cage, cross, hetero)", spec.name));
  }
  if (spec.name != "cage" && !spec.obstacles) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "scenario '%s' has no obstacles to remove: only cage has an empty variant", spec.name));
  }
  absl::StatusOr<std::shared_ptr<const Team>> team =
      Team::Create(std::move(robots), std::move(env));
  if (!team.ok()) return team.status();
  s.team = *std::move(team);
  return s;
}

std::string ScenarioLabel(const ScenarioSpec& spec) {
  if (spec.name == "hetero") return absl::StrFormat("hetero-%d+%d", spec.size, 2 * spec.size);
  return absl::StrFormat("%s-%d%s", spec.name, spec.size, spec.obstacles ? "" : "-empty");
}

absl::StatusOr<ScenarioSpec> ParseScenarioLabel(const std::string& label) {
  const std::vector<std::string> parts = absl::StrSplit(label, '-');
  ScenarioSpec spec;
  if (parts.size() < 2 || parts.size() > 3 || (parts.size() == 3 && parts[2] != "empty") ||
      !absl::SimpleAtoi(parts[1], &spec.size)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "malformed scenario '%s' (expected e.g. cage-8, cage-8-empty, cross-16, hetero-4)", label));
  }
  spec.name = parts[0];
  spec.obstacles = parts.size() == 2;
  return spec;
}

absl::StatusOr<std::vector<std::vector<float>>> SampleValidComposite(const Scenario& s,
                                                                     uint64_t seed,
                                                                     bool goal_region,
                                                                     int max_attempts) {
  const Team& team = *s.team;
  const std::size_t n = team.size();
  std::unique_ptr<ValidationBackend> checker = MakeVamrmpBackend(s.team);
  std::mt19937_64 rng(seed);
  std::vector<std::vector<float>> q(n);
  std::vector<int> order;
  if (s.spec.name == "cross") {
    const absl::StatusOr<std::vector<PlanarStartGoal>> rows = CrossStartsAndGoals(s.spec.size);
    if (!rows.ok()) return rows.status();
    for (std::size_t i = 0; i < n; ++i) {
      const PlanarStartGoal& r = (*rows)[i];
      q[i] = goal_region ? std::vector<float>{r.goal_x, r.goal_y}
                         : std::vector<float>{r.start_x, r.start_y};
      order.push_back(static_cast<int>(i));
    }
  } else if (s.spec.name == "hetero") {
    // The spheres' places are fixed; Pandas are sampled around them.
    const absl::StatusOr<std::vector<SpatialStartGoal>> spheres =
        HeteroSphereStartsAndGoals(2 * s.spec.size);
    if (!spheres.ok()) return spheres.status();
    for (std::size_t k = 0; k < spheres->size(); ++k) {
      const Vector3& p = goal_region ? (*spheres)[k].goal : (*spheres)[k].start;
      q[s.spec.size + k] = {p.x, p.y, p.z};
      order.push_back(static_cast<int>(s.spec.size + k));
    }
    for (int i = 0; i < s.spec.size; ++i) order.push_back(i);
  } else {
    for (std::size_t i = 0; i < n; ++i) order.push_back(static_cast<int>(i));
  }
  const bool region = s.spec.name == "cage" || (s.spec.name == "hetero" && goal_region);
  // An arm placed early can block a later robot whatever that robot does
  // (reaching over its base): after a few thousand failed samples of one
  // robot, start the whole composite again from the robots' fixed places.
  constexpr int kAttemptsBeforeRestart = 2000;
  const std::vector<std::vector<float>> fixed = q;
  const int restarts = std::max(1, max_attempts / kAttemptsBeforeRestart);
  absl::Status st;
  for (int r = 0; r < restarts; ++r) {
    q = fixed;
    st = PlaceRobots(s, *checker, rng, order, region,
                     std::min(max_attempts, kAttemptsBeforeRestart), &q);
    if (st.ok() || st.code() != absl::StatusCode::kResourceExhausted) break;
  }
  if (!st.ok()) return st;
  if (absl::Status st = team.CheckComposite(q); !st.ok()) return st;
  return q;
}

absl::StatusOr<Task> SampleTask(const Scenario& s, uint64_t seed, int max_attempts) {
  // Two streams from one seed, so the start does not depend on the goal.
  uint64_t seeds[2];
  std::mt19937_64 split(seed);
  seeds[0] = split();
  seeds[1] = split();
  Task task;
  absl::StatusOr<std::vector<std::vector<float>>> start =
      SampleValidComposite(s, seeds[0], /*goal_region=*/false, max_attempts);
  if (!start.ok()) return start.status();
  absl::StatusOr<std::vector<std::vector<float>>> goal =
      SampleValidComposite(s, seeds[1], /*goal_region=*/true, max_attempts);
  if (!goal.ok()) return goal.status();
  task.start = *std::move(start);
  task.goal = *std::move(goal);
  return task;
}

}  // namespace vamrmp
