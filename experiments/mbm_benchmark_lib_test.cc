#include "experiments/mbm_benchmark_lib.h"

#include <string>

#include "experiments/ompl_benchmark_log.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

using ::testing::HasSubstr;

TEST(MbmBenchmarkTest, RunsEveryMethodOnEveryProblemAndChecksTheSolutions) {
  MbmBenchmarkOptions o;
  o.families = {"third_party/mbm_panda/box_panda", "third_party/mbm_panda/table_pick_panda"};
  o.methods = {"rrt_connect/vamrmp", "rrt_connect/ss", "ompl_rrt_connect/vamrmp"};
  o.reference = "rrt_connect/ss";
  o.max_problems = 3;
  o.time_limit_seconds = 20;
  o.repeats = 3;
  absl::StatusOr<MbmBenchmarkResult> r = RunMbmBenchmark(o, nullptr);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->trials.size(), 2u * 3u * 3u);
  int solved = 0;
  for (const MbmTrial& t : r->trials) {
    if (t.solved) {
      ++solved;
      EXPECT_TRUE(t.checked) << t.problem << " " << t.method;
      EXPECT_GT(t.validity_checks, 0u);
      EXPECT_GT(t.cpu_seconds, 0);
    }
    // Fast trials run three times, none more (the budget stops slow ones).
    EXPECT_GE(t.runs, 1) << t.problem << " " << t.method;
    EXPECT_LE(t.runs, 3);
    if (t.method == "rrt_connect/vamrmp" && t.seconds < 0.1) {
      EXPECT_EQ(t.runs, 3);
    }
  }
  EXPECT_GT(solved, 0);
  // vamrmp and ss share the sphere model: the same seed solves the same
  // problems with the same number of checks.
  for (std::size_t k = 0; k < r->trials.size(); k += 3) {
    EXPECT_EQ(r->trials[k].solved, r->trials[k + 1].solved) << r->trials[k].problem;
    EXPECT_EQ(r->trials[k].validity_checks, r->trials[k + 1].validity_checks);
  }
  // The planner benchmark's form, for its writers and OMPL's log.
  const PlannerBenchmarkResult p = ToPlannerBenchmarkResult(*r, o);
  ASSERT_EQ(p.trials.size(), r->trials.size());
  EXPECT_EQ(p.trials[0].planner, "rrt_connect");
  EXPECT_EQ(p.trials[0].backend, "vamrmp");
  EXPECT_EQ(p.trials[0].scenario, "box_panda");
  EXPECT_EQ(p.trials[0].task, 1);
  EXPECT_EQ(p.trials[8].planner, "ompl_rrt_connect");
  EXPECT_EQ(p.trials[8].task, 3);
  EXPECT_EQ(p.trials[8].primitive_calls, r->trials[8].validity_checks);
  EXPECT_EQ(p.time_limits.at("table_pick_panda"), 20);
  EXPECT_EQ(p.sweep_id.size(), 16u);
  const std::string log = OmplBenchmarkLog(p, "box_panda");
  EXPECT_NE(log.find("ompl_rrt_connect"), std::string::npos) << log;
  EXPECT_NE(log.find("rrt_connect [ss]"), std::string::npos) << log.substr(0, 2000);
  const MarkdownTable table = MbmSummaryTable(*r, o.reference);
  EXPECT_EQ(table.rows(), 2u * 3u);
  EXPECT_EQ(table.cells()[0].size(), 10u);  // ... median CPU, checks, speedups (wall, CPU)
  EXPECT_EQ(table.cells()[0][0], "box_panda");
}

TEST(MbmBenchmarkTest, RejectsBadMethodsAndFamilies) {
  MbmBenchmarkOptions o;
  o.families = {"third_party/mbm_panda/box_panda"};
  o.methods = {"rrt_connect"};
  EXPECT_THAT(RunMbmBenchmark(o, nullptr).status().message(), HasSubstr("not planner/backend"));
  o.methods = {"rrt_connect/gpu"};
  EXPECT_THAT(RunMbmBenchmark(o, nullptr).status().message(), HasSubstr("unknown backend 'gpu'"));
  o.methods = {"astar/vamrmp"};
  EXPECT_THAT(RunMbmBenchmark(o, nullptr).status().message(), HasSubstr("astar"));
  o.methods = {"rrt_connect/vamrmp"};
  o.families = {"no/such/family"};
  EXPECT_EQ(RunMbmBenchmark(o, nullptr).status().code(), absl::StatusCode::kNotFound);
  o.families = {"third_party/mbm_panda/box_panda"};
  o.time_limit_seconds = 0;
  EXPECT_THAT(RunMbmBenchmark(o, nullptr).status().message(), HasSubstr("not positive"));
  o.time_limit_seconds = 1;
  o.repeats = 0;
  EXPECT_THAT(RunMbmBenchmark(o, nullptr).status().message(), HasSubstr("repeats 0"));
  o.repeats = 1;
  o.repeat_budget_seconds = -1;
  EXPECT_THAT(RunMbmBenchmark(o, nullptr).status().message(), HasSubstr("repeat budget"));
}

}  // namespace
}  // namespace vamrmp
