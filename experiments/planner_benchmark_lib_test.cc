#include "experiments/planner_benchmark_lib.h"
#include "problems/problem_file.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_split.h"
#include "experiments/internal/status_test_util.h"
#include "experiments/timing.h"
#include "gtest/gtest.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"
#include "primitives/path.h"

namespace vamrmp {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kTrials = 1;
#else
constexpr int kTrials = 3;
#endif

// The default benchmark planners on the 4-Panda cage: solved, checked,
// and identical with both sphere backends.
TEST(PlannerScenarioTest, CageFourIsSolvedIdenticallyByBothSphereBackends) {
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Scenario cage, MakeScenario({"cage", 4, true}));
  for (const std::string& name : DefaultBenchmarkPlanners()) {
    VAMRMP_ASSERT_OK_AND_ASSIGN(const PlannerParams params, DefaultPlannerParams(name, "cage"));
    VAMRMP_ASSERT_OK_AND_ASSIGN(std::unique_ptr<Planner> planner, MakePlanner(name, params));
    for (int k = 0; k < kTrials; ++k) {
      VAMRMP_ASSERT_OK_AND_ASSIGN(const Task task, SampleTask(cage, 1 + k));
      const PlanningProblem problem{cage.team, task.start, task.goal};
      PlannerOptions o;
      o.seed = 1 + k;
      o.time_limit_seconds = 120;
      o.max_iterations = 20000;  // decides instead of the clock: backend-independent
      VAMRMP_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ValidationBackend> vamrmp,
                                  MakeValidationBackend("vamrmp", cage.team));
      VAMRMP_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ValidationBackend> ss,
                                  MakeValidationBackend("ss", cage.team));
      const PlanResult a = planner->Plan(problem, o, *vamrmp);
      const PlanResult b = planner->Plan(problem, o, *ss);
      EXPECT_EQ(a.status, b.status) << name << " task " << k;
      EXPECT_EQ(a.stats.iterations, b.stats.iterations);
      if (!a.solved()) continue;
      EXPECT_TRUE(IdenticalPaths(a.paths, b.paths)) << name << " task " << k;
      const absl::Status check = CheckSolution(problem, a.paths, *ss);
      EXPECT_TRUE(check.ok()) << name << " task " << k << ": " << check;
    }
  }
}

TEST(PlannerScenarioTest, SixteenPandasHonourAShortTimeLimit) {
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Scenario cage, MakeScenario({"cage", 16, true}));
  VAMRMP_ASSERT_OK_AND_ASSIGN(const Task task, SampleTask(cage, 1));
  const PlanningProblem problem{cage.team, task.start, task.goal};
  VAMRMP_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ValidationBackend> mv,
                              MakeValidationBackend("vamrmp", cage.team));
  for (const std::string& name : DefaultBenchmarkPlanners()) {
    VAMRMP_ASSERT_OK_AND_ASSIGN(const PlannerParams params, DefaultPlannerParams(name, "cage"));
    VAMRMP_ASSERT_OK_AND_ASSIGN(std::unique_ptr<Planner> planner, MakePlanner(name, params));
    PlannerOptions o;
    o.time_limit_seconds = 0.2;
    const double cpu_start = ThreadCpuSeconds();
    const PlanResult r = planner->Plan(problem, o, *mv);
    const double cpu_seconds = ThreadCpuSeconds() - cpu_start;
    // A lucky solve is allowed; what is not allowed is overrunning. An
    // overrun counts only if the planner also spent it on the CPU: wall
    // time alone grows whenever a busy machine (CI runs tests in parallel
    // on two cores) takes the core away, which no deadline check can help.
    EXPECT_LT(std::min(r.stats.wall_seconds, cpu_seconds), 0.2 + 0.1)
        << name << ": wall " << r.stats.wall_seconds << " s, CPU " << cpu_seconds << " s";
    if (!r.solved()) {
      EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << name << r.status;
      EXPECT_GT(r.stats.wall_seconds, 0.2 * 0.9) << name << ": gave up before its limit";
    }
  }
}

// The default planners (the registry's five team planners) on the 4-disc
// cross: every trial solved and checked, one table row per planner and
// backend, one CSV line per trial.
TEST(PlannerBenchmarkTest, RunsAndReports) {
  PlannerBenchmarkOptions o;
  ASSERT_EQ(o.planners, DefaultBenchmarkPlanners());
  ASSERT_EQ(o.planners.size(), 5u);
  o.scenarios = {{"cross", 4, true}};
  o.cross_seeds = 2;
  o.time_limit["cross"] = 2;
  std::ostringstream progress;
  absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, &progress);
  ASSERT_TRUE(r.ok()) << r.status();
  const std::size_t trials = o.planners.size() * 2u * 2u;  // planners x backends x seeds
  EXPECT_EQ(r->trials.size(), trials);
  std::map<std::string, int> per_planner;
  for (const PlannerTrial& t : r->trials) {
    EXPECT_TRUE(t.solved) << t.planner << " " << t.backend << " " << t.status;
    EXPECT_TRUE(t.checked);
    ++per_planner[t.planner];
  }
  for (const std::string& name : o.planners) EXPECT_EQ(per_planner[name], 4) << name;
  const std::string table = PlannerSummaryTable(*r).ToString();
  // Row cells by (planner, scenario, backend), from the printed table.
  std::map<std::string, std::vector<std::string>> rows;
  for (absl::string_view line : absl::StrSplit(table, '\n', absl::SkipEmpty())) {
    std::vector<std::string> cells;
    for (absl::string_view c : absl::StrSplit(line, '|')) {
      cells.emplace_back(absl::StripAsciiWhitespace(c));
    }
    if (cells.size() > 4) rows[cells[1] + "/" + cells[2] + "/" + cells[3]] = cells;
  }
  EXPECT_EQ(rows.size(), 2 + o.planners.size() * 2) << table;  // + header and rule
  for (const std::string& name : o.planners) {
    for (const std::string backend : {"vamrmp", "ss"}) {
      auto row = rows.find(name + "/cross-4/" + backend);
      ASSERT_NE(row, rows.end()) << name << " " << backend << "\n" << table;
      EXPECT_EQ(row->second[4], "2/2") << name << " " << backend;
    }
  }
  EXPECT_NE(progress.str().find("cross-4"), std::string::npos);
  const std::string csv = ::testing::TempDir() + "/trials.csv";
  ASSERT_TRUE(WritePlannerTrialsCsv(*r, csv).ok());
  std::ifstream in(csv);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 1 + int(trials));
  EXPECT_TRUE(WritePlannerTrialsJson(*r, ::testing::TempDir() + "/trials.json").ok());
}

TEST(PlannerBenchmarkTest, RejectsUnknownNames) {
  PlannerBenchmarkOptions o;
  o.scenarios = {{"cross", 4, true}};
  o.planners = {"st_cbs_not_yet"};
  EXPECT_EQ(RunPlannerBenchmark(o, nullptr).status().code(), absl::StatusCode::kInvalidArgument);
  o.planners = {"pp_st_rrt"};
  o.backends = {"bullet"};  // not a backend
  EXPECT_EQ(RunPlannerBenchmark(o, nullptr).status().code(), absl::StatusCode::kInvalidArgument);
}

// A problem file instead of a scenario: every planner x backend x seed,
// checked, and identical on the two sphere backends.
TEST(ProblemBenchmarkTest, PlansAShippedProblemFile) {
  VAMRMP_ASSERT_OK_AND_ASSIGN(const PlanningProblem problem,
                              LoadProblemFile("experiments/problems/cross-8.yaml"));
  PlannerBenchmarkOptions o;
  o.planners = {"pp_st_rrt", "arc"};
  o.backends = {"vamrmp", "ss"};
  ProblemBenchmarkOptions p;
  p.label = "cross-8.yaml";
  p.family = "cross";
  p.seeds = 2;
  p.time_limit_seconds = 30;
  VAMRMP_ASSERT_OK_AND_ASSIGN(const PlannerBenchmarkResult r,
                              RunProblemBenchmark(problem, p, o, nullptr));
  ASSERT_EQ(r.trials.size(), 2u * 2u * 2u);
  for (std::size_t k = 0; k < r.trials.size(); k += 2) {
    const PlannerTrial& a = r.trials[k];
    const PlannerTrial& b = r.trials[k + 1];
    EXPECT_TRUE(a.solved && a.checked) << a.planner << " " << a.status;
    EXPECT_EQ(a.backend, "vamrmp");
    EXPECT_EQ(b.backend, "ss");
    EXPECT_EQ(a.solved, b.solved);
    EXPECT_EQ(a.iterations, b.iterations) << a.planner;
    EXPECT_EQ(a.path_timesteps, b.path_timesteps) << a.planner;
  }
  p.seeds = 0;
  EXPECT_EQ(RunProblemBenchmark(problem, p, o, nullptr).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace vamrmp
