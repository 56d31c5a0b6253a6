#include "experiments/single_robot_benchmark_lib.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "absl/strings/str_format.h"
#include "experiments/scenarios.h"
#include "experiments/summary_stats.h"
#include "experiments/timing.h"
#include "geometry/scene_layouts.h"
#include "primitives/backends.h"
#include "primitives/motion_validation.h"
#include "robots/panda.h"

namespace vamrmp {

absl::StatusOr<CageEndpoints> ParseCageEndpoints(const std::string& name) {
  if (name == "tcp_in_cage") return CageEndpoints::kTcpInCage;
  if (name == "any_valid") return CageEndpoints::kAnyValid;
  return absl::InvalidArgumentError(absl::StrFormat(
      "unknown endpoint rule '%s' (known: tcp_in_cage, any_valid)", name));
}

namespace {

// A uniform configuration of robot 0 that `checker` finds valid.
absl::StatusOr<std::vector<float>> AnyValid(ValidationBackend& checker, std::mt19937_64& rng) {
  const RobotDescription& d = checker.team().model(0).description();
  std::vector<float> q(d.lower.size());
  for (int attempt = 0; attempt < 100000; ++attempt) {
    for (std::size_t j = 0; j < q.size(); ++j) {
      q[j] = std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
    }
    absl::StatusOr<bool> free = checker.StateValid(0, q);
    if (!free.ok()) return free.status();
    if (*free) return q;
  }
  return absl::ResourceExhaustedError("no valid configuration in 100000 samples");
}

}  // namespace

absl::StatusOr<SingleRobotQueries> CageQueries(int count, uint64_t seed, int motions_per_query,
                                               CageEndpoints endpoints) {
  if (count < 1) return absl::InvalidArgumentError(absl::StrFormat("%d queries", count));
  if (motions_per_query < 0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%d motions per query is negative", motions_per_query));
  }
  // The cage scenario's sampler, on a team of its first Panda alone.
  absl::StatusOr<Scenario> cage = MakeScenario({"cage", 4, /*obstacles=*/true});
  if (!cage.ok()) return cage.status();
  absl::StatusOr<std::shared_ptr<const Team>> team =
      Team::Create({{PandaModel(), cage->team->mount(0)}}, CageObstacles());
  if (!team.ok()) return team.status();
  Scenario one = *cage;
  one.spec.size = 1;
  one.label = "cage-1";
  one.team = *team;
  std::unique_ptr<ValidationBackend> checker = MakeVamrmpBackend(*team);
  // Every endpoint from its own seed, all drawn from `seed`.
  std::mt19937_64 seeds(seed);
  auto pair = [&]() -> absl::StatusOr<Task> {
    if (endpoints == CageEndpoints::kTcpInCage) return SampleTask(one, seeds());
    std::mt19937_64 rng(seeds());
    Task t;
    for (std::vector<std::vector<float>>* q : {&t.start, &t.goal}) {
      absl::StatusOr<std::vector<float>> c = AnyValid(*checker, rng);
      if (!c.ok()) return c.status();
      q->push_back(*std::move(c));
    }
    return t;
  };
  SingleRobotQueries out;
  out.team = *team;
  for (int k = 0; k < count; ++k) {
    absl::StatusOr<Task> task = pair();
    if (!task.ok()) return task.status();
    out.problems.push_back({*team, task->start, task->goal});
  }
  for (int k = 0; k < count * motions_per_query; ++k) {
    absl::StatusOr<Task> ends = pair();
    if (!ends.ok()) return ends.status();
    out.motions.emplace_back(ends->start[0], ends->goal[0]);
  }
  return out;
}

absl::StatusOr<std::vector<QueryTiming>> TimeRrtConnect(
    const std::vector<PlanningProblem>& problems, const RrtConnectParams& params,
    const PlannerOptions& options, const std::string& backend_name, int repeats) {
  if (repeats < 1) return absl::InvalidArgumentError(absl::StrFormat("%d repeats", repeats));
  if (absl::Status s = CheckRrtConnectParams(params); !s.ok()) return s;
  RrtConnectPlanner planner(params);
  std::vector<QueryTiming> out;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const PlanningProblem& p = problems[k];
    absl::StatusOr<std::unique_ptr<ValidationBackend>> backend =
        MakeValidationBackend(backend_name, p.team);
    if (!backend.ok()) return backend.status();
    QueryTiming q;
    std::vector<double> seconds, cpu_seconds, shares;
    for (int run = 0; run < repeats; ++run) {
      const double cpu_start = ThreadCpuSeconds();
      PlanResult r = planner.Plan(p, options, **backend);
      cpu_seconds.push_back(ThreadCpuSeconds() - cpu_start);
      seconds.push_back(r.stats.wall_seconds);
      shares.push_back(r.stats.primitives.total_seconds() / r.stats.wall_seconds);
      if (run == 0) {
        q.solved = r.solved();
        q.status = r.solved() ? "OK" : std::string(r.status.message());
        q.validity_checks = r.stats.primitives.total_calls();
        q.states_checked = r.stats.primitives.effort.executed;
        q.path_timesteps = r.solved() ? r.paths[0].size() : 0;
        q.paths = std::move(r.paths);
      } else if (r.solved() != q.solved ||
                 r.stats.primitives.total_calls() != q.validity_checks) {
        return absl::InternalError(absl::StrFormat(
            "query %d: run %d ended differently (%s, %d checks) from the first (%s, %d checks)",
            k, run, r.status.ToString(), r.stats.primitives.total_calls(), q.status,
            q.validity_checks));
      }
    }
    q.seconds = Median(seconds);
    q.cpu_seconds = Median(cpu_seconds);
    q.primitive_share = Median(shares);
    out.push_back(std::move(q));
  }
  return out;
}

absl::Status CheckStatesPerUnit(double states_per_unit) {
  if (states_per_unit >= 0 && states_per_unit <= kMaxStatesPerUnit) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrFormat("states per unit must be 0 (the paper's grid) or in (0, %g], got %g",
                      kMaxStatesPerUnit, states_per_unit));
}

absl::StatusOr<MotionTiming> TimeMotions(
    const std::shared_ptr<const Team>& team,
    const std::vector<std::pair<std::vector<float>, std::vector<float>>>& motions,
    const std::string& backend_name, int repeats, double states_per_unit) {
  if (repeats < 1) return absl::InvalidArgumentError(absl::StrFormat("%d repeats", repeats));
  if (motions.empty()) return absl::InvalidArgumentError("no motions");
  if (absl::Status st = CheckStatesPerUnit(states_per_unit); !st.ok()) return st;
  absl::StatusOr<std::unique_ptr<ValidationBackend>> backend =
      MakeValidationBackend(backend_name, team);
  if (!backend.ok()) return backend.status();
  MotionTiming out;
  // The coarser grid's paths, built before the clock starts.
  std::vector<RobotPath> paths;
  double states = 0;
  for (const auto& [a, b] : motions) {
    if (states_per_unit == 0) {
      states += MotionTimesteps(a, b) + 1;
      continue;
    }
    double d2 = 0;
    for (std::size_t j = 0; j < a.size(); ++j) d2 += (double(b[j]) - a[j]) * (double(b[j]) - a[j]);
    const double d = std::sqrt(d2);
    const int steps = std::max(1, static_cast<int>(std::ceil(states_per_unit * d)));
    RobotPath p(static_cast<int>(a.size()));
    p.AssignMotion(a.data(), b.data(), steps);
    states += steps + 1;
    paths.push_back(std::move(p));
  }
  out.mean_states = states / static_cast<double>(motions.size());
  std::vector<double> passes, cpu_passes;
  for (int pass = 0; pass <= repeats; ++pass) {  // pass 0 warms up and counts
    int valid = 0;
    const double cpu_start = ThreadCpuSeconds();
    const Clock::time_point start = Clock::now();
    for (std::size_t k = 0; k < motions.size(); ++k) {
      absl::StatusOr<bool> ok =
          paths.empty() ? (*backend)->RobotMotionValid(0, motions[k].first, motions[k].second)
                        : (*backend)->RobotMotionValid(0, paths[k]);
      if (!ok.ok()) return ok.status();
      valid += *ok;
    }
    const double s = SecondsSince(start);
    if (pass == 0) {
      out.valid = valid;
    } else {
      passes.push_back(s);
      cpu_passes.push_back(ThreadCpuSeconds() - cpu_start);
    }
  }
  out.mean_seconds = Median(passes) / static_cast<double>(motions.size());
  out.mean_cpu_seconds = Median(cpu_passes) / static_cast<double>(motions.size());
  return out;
}

}  // namespace vamrmp
