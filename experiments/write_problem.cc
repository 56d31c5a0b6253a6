// Writes a built-in scenario's task as a problem file (problems/problem_file.h),
// for sharing, editing, or planning with `planner_benchmark --problem=FILE`.
//
//   bazel run //experiments:write_problem -- --scenario=cage-4 --task_seed=1 --output=/tmp/cage-4.yaml
#include <iostream>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "experiments/scenarios.h"
#include "problems/problem_file.h"

ABSL_FLAG(std::string, scenario, "cage-4", "scenario label (cage-N, cage-N-empty, cross-N, hetero-N)");
ABSL_FLAG(uint64_t, task_seed, 1, "seed of the sampled task");
ABSL_FLAG(std::string, output, "", "the problem file to write (default: stdout)");

namespace vamrmp {
namespace {

int Fail(const std::string& message) {
  std::cerr << "write_problem: " << message << "\n";
  return 2;
}

int Main() {
  absl::StatusOr<ScenarioSpec> spec = ParseScenarioLabel(absl::GetFlag(FLAGS_scenario));
  if (!spec.ok()) return Fail("--scenario: " + std::string(spec.status().message()));
  absl::StatusOr<Scenario> scenario = MakeScenario(*spec);
  if (!scenario.ok()) return Fail(std::string(scenario.status().message()));
  absl::StatusOr<Task> task = SampleTask(*scenario, absl::GetFlag(FLAGS_task_seed));
  if (!task.ok()) return Fail(std::string(task.status().message()));
  const PlanningProblem problem{scenario->team, task->start, task->goal};
  const std::string output = absl::GetFlag(FLAGS_output);
  if (output.empty()) {
    absl::StatusOr<std::string> text = ProblemYaml(problem);
    if (!text.ok()) return Fail(std::string(text.status().message()));
    std::cout << *text;
    return 0;
  }
  if (absl::Status s = SaveProblemFile(problem, output); !s.ok()) {
    return Fail(std::string(s.message()));
  }
  std::cerr << "write_problem: wrote " << output << "\n";
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("Writes a scenario task as a problem file (see the file comment).");
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
