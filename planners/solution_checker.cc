#include "planners/solution_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "absl/strings/str_format.h"

namespace vamrmp {
namespace {

// Interpolated states are a + (t / T)(b - a) rounded to float: a step may
// exceed |b - a| / T <= 1/128 by a few ulps of the coordinates' magnitude
// (2.4e-7 per coordinate near 3 rad). The slack is 4 ulps per coordinate:
// orders of magnitude below any real violation (a skipped timestep doubles
// the step).
double StepTolerance(const float* a, const float* b, int dim) {
  float m = 1.0f;
  for (int j = 0; j < dim; ++j) m = std::max({m, std::fabs(a[j]), std::fabs(b[j])});
  return 4.0 * std::numeric_limits<float>::epsilon() * m * std::sqrt(double(dim));
}
// The same rounding can leave a joint bound by an ulp of the coordinate.
constexpr float kBoundTolerance = 1e-5f;

}  // namespace

absl::Status CheckSolution(const PlanningProblem& problem, const PathSet& paths,
                           ValidationBackend& checker) {
  if (problem.team == nullptr) return absl::InvalidArgumentError("the problem has no team");
  if (&checker.team() != problem.team.get()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the '%s' checker backend was made for a different team than the problem's",
        checker.name()));
  }
  const Team& team = *problem.team;
  if (absl::Status s = ValidatePathSet(paths, team.dimensions()); !s.ok()) return s;
  if (problem.start.size() != team.size() || problem.goal.size() != team.size()) {
    return absl::InvalidArgumentError("start or goal does not have one configuration per robot");
  }
  const std::size_t n = paths[0].size();
  for (std::size_t i = 0; i < team.size(); ++i) {
    const RobotPath& p = paths[i];
    const int dim = p.dimension();
    if (p.size() != n) {
      return absl::InvalidArgumentError(
          absl::StrFormat("robot %d has %d timesteps, robot 0 has %d (paths must be synchronised)",
                          i, p.size(), n));
    }
    if (problem.start[i].size() != std::size_t(dim) || problem.goal[i].size() != std::size_t(dim)) {
      return absl::InvalidArgumentError(
          absl::StrFormat("robot %d: start or goal has the wrong dimension", i));
    }
    for (int j = 0; j < dim; ++j) {
      if (p.StateAt(0)[j] != problem.start[i][j]) {
        return absl::InvalidArgumentError(
            absl::StrFormat("robot %d: path starts at coordinate %d = %f, the start is %f", i, j,
                            p.StateAt(0)[j], problem.start[i][j]));
      }
      if (p.StateAt(n - 1)[j] != problem.goal[i][j]) {
        return absl::InvalidArgumentError(
            absl::StrFormat("robot %d: path ends at coordinate %d = %f, the goal is %f", i, j,
                            p.StateAt(n - 1)[j], problem.goal[i][j]));
      }
    }
    const RobotDescription& d = team.model(i).description();
    for (std::size_t t = 0; t < n; ++t) {
      const float* q = p.StateAt(t);
      for (int j = 0; j < dim; ++j) {
        if (!(q[j] >= d.lower[j] - kBoundTolerance && q[j] <= d.upper[j] + kBoundTolerance)) {
          return absl::InvalidArgumentError(
              absl::StrFormat("robot %d at timestep %d: coordinate %d = %f is outside [%f, %f]", i,
                              t, j, q[j], d.lower[j], d.upper[j]));
        }
      }
      if (t == 0) continue;
      const float* prev = p.StateAt(t - 1);
      double d2 = 0;
      for (int j = 0; j < dim; ++j) {
        const double e = double(q[j]) - double(prev[j]);
        d2 += e * e;
      }
      if (std::sqrt(d2) > 1.0 / kTimestepsPerUnit + StepTolerance(prev, q, dim)) {
        return absl::InvalidArgumentError(
            absl::StrFormat("robot %d moves %g from timestep %d to %d, more than 1/128", i,
                            std::sqrt(d2), t - 1, t));
      }
    }
  }
  MvOptions exhaustive;
  exhaustive.early_termination = false;
  absl::StatusOr<bool> valid = checker.MotionValidation(paths, exhaustive);
  if (!valid.ok()) return valid.status();
  if (*valid) return absl::OkStatus();
  absl::StatusOr<std::optional<Conflict>> conflict = checker.FindFirstConflict(paths);
  if (!conflict.ok()) return conflict.status();
  if (conflict->has_value()) {
    return absl::FailedPreconditionError(
        absl::StrFormat("robot-robot collision: %s", ToString(**conflict)));
  }
  // No robot pair collides: some robot hits the environment or itself; find
  // where for the message.
  for (std::size_t i = 0; i < team.size(); ++i) {
    for (std::size_t t = 0; t < n; ++t) {
      absl::StatusOr<bool> ok =
          checker.StateValid(int(i), {paths[i].StateAt(t), std::size_t(paths[i].dimension())});
      if (ok.ok() && !*ok) {
        return absl::FailedPreconditionError(absl::StrFormat(
            "robot %d collides with the environment or itself at timestep %d", i, t));
      }
    }
  }
  return absl::FailedPreconditionError("the exhaustive check failed");
}

}  // namespace vamrmp
