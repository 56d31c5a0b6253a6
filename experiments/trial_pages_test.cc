#include "experiments/trial_pages.h"

#include <filesystem>
#include <map>
#include <string>

#include "absl/strings/match.h"
#include "experiments/planner_benchmark_lib.h"
#include "experiments/scenarios.h"
#include "io/report_writer.h"
#include "experiments/trial_log.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

using ::testing::HasSubstr;

std::string Temp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

PlannerTrial Trial(const std::string& planner, const std::string& scenario, int task,
                   uint64_t seed, bool solved) {
  PlannerTrial t;
  t.planner = planner;
  t.scenario = scenario;
  t.backend = "vamrmp";
  t.task = task;
  t.seed = seed;
  t.solved = solved;
  return t;
}

TEST(TrialSelectionTest, FirstAllAndKeys) {
  TrialSelection first = *TrialSelection::Parse("first");
  EXPECT_FALSE(first.Take(Trial("a", "cage-4", 0, 1, false))) << "unsolved";
  EXPECT_TRUE(first.Take(Trial("a", "cage-4", 0, 2, true)));
  EXPECT_FALSE(first.Take(Trial("a", "cage-4", 1, 1, true))) << "one per planner x scenario";
  EXPECT_TRUE(first.Take(Trial("b", "cage-4", 0, 1, true)));
  EXPECT_TRUE(first.Take(Trial("a", "cross-4", 0, 1, true)));

  TrialSelection all = *TrialSelection::Parse("all");
  EXPECT_TRUE(all.Take(Trial("a", "cage-4", 0, 1, true)));
  EXPECT_TRUE(all.Take(Trial("a", "cage-4", 0, 1, true)));
  EXPECT_FALSE(all.Take(Trial("a", "cage-4", 0, 1, false)));

  TrialSelection keys = *TrialSelection::Parse("a/cage-4/vamrmp/0/1, b/cross-4/");
  EXPECT_TRUE(keys.Take(Trial("a", "cage-4", 0, 1, false))) << "named: solved or not";
  EXPECT_FALSE(keys.Take(Trial("a", "cage-4", 0, 10, true))) << "seed 1 is not seed 10";
  EXPECT_TRUE(keys.Take(Trial("b", "cross-4", 3, 7, true)));
  EXPECT_FALSE(keys.Take(Trial("b", "cross-40", 0, 1, true)));
  EXPECT_TRUE(TrialSelection::Parse("a/cage-4").value().Take(Trial("a", "cage-4", 0, 1, true)));

  EXPECT_THAT(TrialSelection::Parse("a/b/c/d/e/f").status().message(), HasSubstr("not a key"));
  EXPECT_FALSE(TrialSelection::Parse(" , ").ok());
}

// A small run with non-default task seeds and parameters, whose paths the
// hook keeps: every trial planned again from the trial log and from the
// JSON file must give the same paths, bit for bit.
TEST(ReplayTrialTest, ReproducesTheTrialsOfBothResultFiles) {
  PlannerBenchmarkOptions o;
  o.planners = {"composite_rrt_connect", "pp_st_rrt"};
  o.scenarios = {{"cage", 4, true}};
  o.backends = {"vamrmp"};
  o.cage_tasks = 1;
  o.cage_seeds = 2;
  o.task_seed_base = 3;
  o.seed_base = 5;
  o.time_limit = {{"cage", 30}};
  o.param_overrides["composite_rrt_connect"]["range"] = 1.25;
  o.check_solutions = false;

  const std::string log_path = Temp("replay.jsonl"), json_path = Temp("replay.json");
  std::filesystem::remove(log_path);
  TrialLog previous;
  std::unique_ptr<TrialLogWriter> log =
      *TrialLogWriter::Open(log_path, *TrialLogHeaderFor(o), /*resume=*/false, &previous);
  std::map<std::string, PathSet> planned;
  PlannerBenchmarkHooks hooks;
  hooks.on_trial = [&](const PlannerTrial& t) { return log->Add(t); };
  hooks.on_paths = [&](const PlannerTrial& t, const PlanningProblem&, const PathSet& paths) {
    planned[t.Key()] = paths;
    return absl::OkStatus();
  };
  absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, nullptr, hooks);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_TRUE(log->Close().ok());
  ASSERT_TRUE(WritePlannerTrialsJson(*r, json_path).ok());
  ASSERT_EQ(planned.size(), 4u);

  for (const std::string& file : {log_path, json_path}) {
    absl::StatusOr<TrialLog> read = ReadResultFile(file);
    ASSERT_TRUE(read.ok()) << read.status();
    ASSERT_EQ(read->trials.size(), 4u) << file;
    absl::StatusOr<SweepSettings> sweep = ParseSweepSettings(read->header);
    ASSERT_TRUE(sweep.ok()) << sweep.status();
    EXPECT_EQ(sweep->task_seed_base, 3u);
    EXPECT_EQ(sweep->params["composite_rrt_connect@cage"]["range"], 1.25);
    EXPECT_EQ(sweep->time_limits["cage-4"], 30);
    int solved = 0;
    for (const PlannerTrial& t : read->trials) {
      absl::StatusOr<ReplayedTrial> again = ReplayTrial(t, *sweep);
      ASSERT_TRUE(again.ok()) << again.status();
      EXPECT_TRUE(again->same_as_logged) << t.Key();
      const PathSet& before = planned[t.Key()];
      ASSERT_EQ(again->paths.size(), before.size()) << t.Key();
      for (std::size_t i = 0; i < before.size(); ++i) {
        const absl::Span<const float> a = again->paths[i].states(), b = before[i].states();
        ASSERT_EQ(std::vector<float>(a.begin(), a.end()), std::vector<float>(b.begin(), b.end()))
            << t.Key() << " robot " << i;
      }
      solved += t.solved;
    }
    EXPECT_GT(solved, 0) << "nothing to compare";
  }
}

TEST(WriteTrialPageTest, NamesThePageAfterTheTrial) {
  absl::StatusOr<Scenario> cage = MakeScenario({"cage", 4, true});
  ASSERT_TRUE(cage.ok());
  absl::StatusOr<Task> task = SampleTask(*cage, 2);
  ASSERT_TRUE(task.ok());
  const PlanningProblem problem{cage->team, task->start, task->goal};
  PlannerTrial t = Trial("pp_st_rrt", "cage-4", 1, 7, false);
  t.status = "DEADLINE_EXCEEDED: out of time";
  const std::string dir = Temp("pages/sub");
  absl::StatusOr<std::string> file = WriteTrialPage(dir, t, problem, {}, "A note.");
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_EQ(*file, dir + "/pp_st_rrt_cage-4_vamrmp_task1_seed7.html");
  absl::StatusOr<std::string> html = ReadWholeFile(*file);
  ASSERT_TRUE(html.ok());
  EXPECT_THAT(*html, HasSubstr("<title>cage-4: pp_st_rrt (vamrmp backend), task 1, seed 7</title>"));
  EXPECT_THAT(*html, HasSubstr("Not solved (DEADLINE_EXCEEDED: out of time): the straight start "
                               "-> goal motion. A note."));
}

TEST(ParseSweepSettingsTest, RejectsAHeaderWithoutTheSweep) {
  TrialLogHeader h;
  h.sweep = "something else";
  EXPECT_THAT(ParseSweepSettings(h).status().message(), HasSubstr("no task_seed"));
  EXPECT_THAT(ReadResultFile("x.csv").status().message(), HasSubstr("expected a trial log"));
}

}  // namespace
}  // namespace vamrmp
