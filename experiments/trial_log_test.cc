#include "experiments/trial_log.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiments/internal/status_test_util.h"
#include "io/report_writer.h"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

// A small sweep that runs in well under a second: 2 planners x 3 backends x
// 3 seeds on cross-4, plus cage-4 (fcl) listed but capped away.
PlannerBenchmarkOptions SmallSweep() {
  PlannerBenchmarkOptions o;
  o.planners = {"composite_rrt_connect", "pp_st_rrt"};
  o.scenarios = {{"cross", 4, true}};
  o.backends = {"vamrmp", "ss", "fcl"};
  o.cross_seeds = 3;
  o.time_limit["cross"] = 2;
  return o;
}

// Runs one shard of `o` into the trial log `path`.
void RunShard(PlannerBenchmarkOptions o, int index, int count, const std::string& path) {
  o.shard_index = index;
  o.shard_count = count;
  absl::StatusOr<TrialLogHeader> header = TrialLogHeaderFor(o);
  ASSERT_TRUE(header.ok()) << header.status();
  TrialLog previous;
  std::remove(path.c_str());
  absl::StatusOr<std::unique_ptr<TrialLogWriter>> log =
      TrialLogWriter::Open(path, *header, /*resume=*/false, &previous);
  ASSERT_TRUE(log.ok()) << log.status();
  PlannerBenchmarkHooks hooks;
  hooks.on_trial = [&](const PlannerTrial& t) { return (*log)->Add(t); };
  absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, nullptr, hooks);
  ASSERT_TRUE(r.ok()) << r.status();
  for (const std::string& note : r->notes) ASSERT_TRUE((*log)->AddNote(note).ok());
  ASSERT_TRUE((*log)->Close().ok());
}

std::set<std::string> Keys(const std::vector<PlannerTrial>& trials) {
  std::set<std::string> keys;
  for (const PlannerTrial& t : trials) keys.insert(t.Key());
  return keys;
}

TEST(TrialLogTest, ThreeShardsMergeIntoTheUnshardedTrialSet) {
  const PlannerBenchmarkOptions o = SmallSweep();
  absl::StatusOr<PlannerBenchmarkResult> whole = RunPlannerBenchmark(o, nullptr);
  ASSERT_TRUE(whole.ok()) << whole.status();
  ASSERT_EQ(whole->trials.size(), 2u * 3u * 3u);
  std::vector<std::string> files;
  std::size_t sum = 0;
  for (int i = 0; i < 3; ++i) {
    files.push_back(Temp("shard-" + std::to_string(i) + ".jsonl"));
    RunShard(o, i, 3, files.back());
    absl::StatusOr<TrialLog> log = ReadTrialLog(files.back());
    ASSERT_TRUE(log.ok()) << log.status();
    EXPECT_EQ(log->header.shard_index, i);
    EXPECT_EQ(log->header.trials_in_sweep, whole->trials.size());
    EXPECT_EQ(log->trials.size(), 6u);  // round robin: 18 / 3
    sum += log->trials.size();
  }
  EXPECT_EQ(sum, whole->trials.size());
  // Any order of the shard files gives the same set.
  std::reverse(files.begin(), files.end());
  absl::StatusOr<PlannerBenchmarkResult> merged = MergeTrialLogs(files);
  ASSERT_TRUE(merged.ok()) << merged.status();
  EXPECT_EQ(Keys(merged->trials), Keys(whole->trials));
  EXPECT_EQ(merged->trials.size(), whole->trials.size());
  EXPECT_EQ(merged->sweep_id, whole->sweep_id);
  for (const PlannerTrial& t : merged->trials) EXPECT_TRUE(t.solved) << t.Key() << t.status;
  // A missing shard merges, and says so.
  absl::StatusOr<PlannerBenchmarkResult> partial = MergeTrialLogs({files[0], files[1]});
  ASSERT_TRUE(partial.ok()) << partial.status();
  EXPECT_EQ(partial->trials.size(), 12u);
  ASSERT_FALSE(partial->notes.empty());
  EXPECT_NE(partial->notes.back().find("12 of the sweep's 18"), std::string::npos)
      << partial->notes.back();
}

TEST(TrialLogTest, MergeRefusesOtherSweepsRepeatedShardsAndDuplicatedTrials) {
  const PlannerBenchmarkOptions o = SmallSweep();
  RunShard(o, 0, 2, Temp("a0.jsonl"));
  RunShard(o, 1, 2, Temp("a1.jsonl"));
  PlannerBenchmarkOptions other = o;
  other.cross_seeds = 2;  // another sweep
  RunShard(other, 1, 2, Temp("b1.jsonl"));
  absl::StatusOr<PlannerBenchmarkResult> r = MergeTrialLogs({Temp("a0.jsonl"), Temp("b1.jsonl")});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(r.status().message().find("different sweeps"), absl::string_view::npos) << r.status();
  EXPECT_NE(r.status().message().find("b1.jsonl"), absl::string_view::npos);

  r = MergeTrialLogs({Temp("a0.jsonl"), Temp("a0.jsonl")});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(r.status().message().find("both hold shard 0"), absl::string_view::npos) << r.status();

  // Shard 1's header over shard 0's trials: the trials are duplicated.
  VAMRMP_ASSERT_OK_AND_ASSIGN(const std::string a0, ReadWholeFile(Temp("a0.jsonl")));
  VAMRMP_ASSERT_OK_AND_ASSIGN(const std::string a1, ReadWholeFile(Temp("a1.jsonl")));
  const std::string forged = a1.substr(0, a1.find('\n') + 1) + a0.substr(a0.find('\n') + 1);
  ASSERT_TRUE(WriteWholeFile(Temp("forged1.jsonl"), forged).ok());
  r = MergeTrialLogs({Temp("a0.jsonl"), Temp("forged1.jsonl")});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(r.status().message().find("a trial may be in one shard file only"),
            absl::string_view::npos)
      << r.status();
  EXPECT_TRUE(MergeTrialLogs({Temp("a0.jsonl"), Temp("a1.jsonl")}).ok());

  // A broken line that is not the last is an error naming file and line.
  const std::size_t second = a0.find('\n') + 1;
  ASSERT_TRUE(WriteWholeFile(Temp("broken.jsonl"),
                             a0.substr(0, second) + "{\"record\": \n" + a0.substr(second))
                  .ok());
  r = MergeTrialLogs({Temp("broken.jsonl")});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("broken.jsonl line 2"), absl::string_view::npos)
      << r.status();
  EXPECT_EQ(MergeTrialLogs({Temp("nonexistent.jsonl")}).status().code(),
            absl::StatusCode::kNotFound);
  EXPECT_EQ(MergeTrialLogs({}).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(TrialLogTest, ResumeKeepsFinishedTrialsAndSkipsThem) {
  const PlannerBenchmarkOptions o = SmallSweep();
  const std::string path = Temp("resume.jsonl");
  RunShard(o, 0, 1, path);
  VAMRMP_ASSERT_OK_AND_ASSIGN(const std::string text, ReadWholeFile(path));
  // Interrupt after 7 trials: header, 7 trial lines, then half a line.
  std::size_t end = 0;
  for (int line = 0; line < 8; ++line) end = text.find('\n', end) + 1;
  ASSERT_TRUE(
      WriteWholeFile(path, text.substr(0, end) + "{\"record\": \"trial\", \"planner\": \"pp").ok());
  // Strip the trailing newline WriteWholeFile adds to a line without one.
  {
    VAMRMP_ASSERT_OK_AND_ASSIGN(std::string cut, ReadWholeFile(path));
    cut.pop_back();
    std::ofstream(path, std::ios::trunc) << cut;
  }
  absl::StatusOr<TrialLog> read = ReadTrialLog(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_TRUE(read->truncated);
  EXPECT_EQ(read->trials.size(), 7u);

  absl::StatusOr<TrialLogHeader> header = TrialLogHeaderFor(o);
  ASSERT_TRUE(header.ok());
  TrialLog previous;
  // Without resume an existing log is never overwritten.
  EXPECT_EQ(TrialLogWriter::Open(path, *header, false, &previous).status().code(),
            absl::StatusCode::kFailedPrecondition);
  // Another sweep cannot resume it.
  PlannerBenchmarkOptions other = o;
  other.seed_base = 100;
  absl::StatusOr<TrialLogHeader> other_header = TrialLogHeaderFor(other);
  absl::StatusOr<std::unique_ptr<TrialLogWriter>> wrong =
      TrialLogWriter::Open(path, *other_header, true, &previous);
  EXPECT_EQ(wrong.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(wrong.status().message().find("cannot resume"), absl::string_view::npos);

  absl::StatusOr<std::unique_ptr<TrialLogWriter>> log =
      TrialLogWriter::Open(path, *header, /*resume=*/true, &previous);
  ASSERT_TRUE(log.ok()) << log.status();
  ASSERT_EQ(previous.trials.size(), 7u);
  std::set<std::string> done = Keys(previous.trials);
  int ran = 0;
  PlannerBenchmarkHooks hooks;
  hooks.skip = &done;
  hooks.on_trial = [&](const PlannerTrial& t) {
    ++ran;
    EXPECT_EQ(done.count(t.Key()), 0u) << "ran a finished trial again: " << t.Key();
    return (*log)->Add(t);
  };
  absl::StatusOr<PlannerBenchmarkResult> r = RunPlannerBenchmark(o, nullptr, hooks);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_TRUE((*log)->Close().ok());
  EXPECT_EQ(ran, 18 - 7);
  absl::StatusOr<TrialLog> resumed = ReadTrialLog(path);
  ASSERT_TRUE(resumed.ok()) << resumed.status();
  EXPECT_FALSE(resumed->truncated);
  EXPECT_EQ(resumed->trials.size(), 18u);
  EXPECT_EQ(Keys(resumed->trials).size(), 18u);
}

TEST(TrialLogTest, TrialsRoundTripExactly) {
  PlannerTrial t;
  t.planner = "pp_st_rrt";
  t.scenario = "hetero-4+8";
  t.backend = "fcl";
  t.task = 3;
  t.seed = 18446744073709551615ull;
  t.solved = true;
  t.checked = true;
  t.wall_seconds = 0.125;
  t.mv_ffc_seconds = 1.0 / 3;
  t.primitive_seconds = 2e-7;
  t.iterations = 123456789012ull;
  t.nodes = 7;
  t.primitive_calls = 99;
  t.path_timesteps = 1611;
  t.path_length = 34.25;
  t.status = "DEADLINE_EXCEEDED: \"quoted\", comma\nnewline";
  PlannerBenchmarkOptions o = SmallSweep();
  absl::StatusOr<TrialLogHeader> header = TrialLogHeaderFor(o);
  ASSERT_TRUE(header.ok());
  const std::string path = Temp("roundtrip.jsonl");
  std::remove(path.c_str());
  TrialLog previous;
  auto log = TrialLogWriter::Open(path, *header, false, &previous);
  ASSERT_TRUE(log.ok());
  ASSERT_TRUE((*log)->Add(t).ok());
  ASSERT_TRUE((*log)->AddNote("a note, with \"quotes\"").ok());
  ASSERT_TRUE((*log)->Close().ok());
  absl::StatusOr<TrialLog> read = ReadTrialLog(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->trials.size(), 1u);
  const PlannerTrial& u = read->trials[0];
  EXPECT_EQ(u.Key(), t.Key());
  EXPECT_EQ(u.seed, t.seed);
  EXPECT_EQ(u.status, t.status);
  EXPECT_EQ(u.iterations, t.iterations);
  EXPECT_EQ(u.path_timesteps, t.path_timesteps);
  EXPECT_FLOAT_EQ(u.mv_ffc_seconds, t.mv_ffc_seconds);
  EXPECT_DOUBLE_EQ(u.wall_seconds, t.wall_seconds);
  EXPECT_EQ(read->notes, std::vector<std::string>{"a note, with \"quotes\""});
  EXPECT_EQ(read->header.sweep_id, SweepId(o));
  EXPECT_EQ(read->header.time_limits.at("cross-4"), 2);
}

TEST(TrialLogTest, TheSweepIdFollowsTheTrialsNotTheShard) {
  const PlannerBenchmarkOptions o = SmallSweep();
  PlannerBenchmarkOptions shard = o;
  shard.shard_index = 2;
  shard.shard_count = 5;
  EXPECT_EQ(SweepId(o), SweepId(shard));
  std::set<std::string> ids = {SweepId(o)};
  PlannerBenchmarkOptions v = o;
  v.cross_seeds = 4;
  ids.insert(SweepId(v));
  v = o;
  v.time_limit["cross"] = 3;
  ids.insert(SweepId(v));
  v = o;
  v.backends = {"vamrmp"};
  ids.insert(SweepId(v));
  v = o;
  v.param_overrides["pp_st_rrt"]["range"] = 1.5;
  ids.insert(SweepId(v));
  v = o;
  v.task_seed_base = 2;
  ids.insert(SweepId(v));
  v = o;
  v.trials_for_label["cross-4"] = {1, 2};
  ids.insert(SweepId(v));
  EXPECT_NE(SweepDescription(v).find("hetero:10,cross-4=2;"), std::string::npos)
      << SweepDescription(v);
  EXPECT_EQ(ids.size(), 7u);
  EXPECT_EQ(SweepId(o).size(), 16u);
}

TEST(TrialLogTest, TrialListIsCheckedAndShardsAreValidated) {
  PlannerBenchmarkOptions o = SmallSweep();
  o.scenarios.push_back({"cross", 4, true});
  EXPECT_EQ(ListTrials(o).status().code(), absl::StatusCode::kInvalidArgument);  // listed twice
  o = SmallSweep();
  o.shard_index = 3;
  o.shard_count = 3;
  EXPECT_EQ(RunPlannerBenchmark(o, nullptr).status().code(), absl::StatusCode::kInvalidArgument);
  o = SmallSweep();
  o.scenarios = {{"cage", 16, true}};
  o.max_robots_for_backend["fcl"] = 8;
  absl::StatusOr<TrialList> list = ListTrials(o);
  ASSERT_TRUE(list.ok());
  for (const TrialSpec& t : list->trials) EXPECT_NE(t.backend, "fcl");
  ASSERT_EQ(list->notes.size(), 1u);
  EXPECT_NE(list->notes[0].find("fcl skipped on cage-16"), std::string::npos);
}

// Per-scenario counts replace the family's for that label only, as a
// direct enumeration of (task, seed) pairs gives them.
TEST(TrialLogTest, ScenarioTrialsOverrideTheFamilyCountsOfOneLabel) {
  PlannerBenchmarkOptions o = SmallSweep();
  o.backends = {"vamrmp"};
  o.scenarios = {{"cross", 4, true}, {"cross", 8, true}, {"cage", 4, true}, {"cage", 8, true}};
  o.cage_tasks = 2;
  o.cage_seeds = 2;
  o.trials_for_label = {{"cross-8", {1, 1}}, {"cage-8", {3, 1}}};
  VAMRMP_ASSERT_OK_AND_ASSIGN(const TrialList list, ListTrials(o));
  std::map<std::string, std::set<std::pair<int, uint64_t>>> runs;
  for (const TrialSpec& t : list.trials) runs[t.scenario].insert({t.task, t.seed});
  using Runs = std::set<std::pair<int, uint64_t>>;
  EXPECT_EQ(runs["cross-4"], (Runs{{0, 1}, {0, 2}, {0, 3}}));  // the family's 3 seeds
  EXPECT_EQ(runs["cross-8"], (Runs{{0, 1}}));
  EXPECT_EQ(runs["cage-4"], (Runs{{0, 1}, {0, 2}, {1, 1}, {1, 2}}));
  EXPECT_EQ(runs["cage-8"], (Runs{{0, 1}, {1, 1}, {2, 1}}));
  EXPECT_EQ(list.trials.size(), o.planners.size() * (3 + 1 + 4 + 3));

  o.trials_for_label = {{"cross-16", {1, 1}}};  // not in the sweep
  absl::Status bad = ListTrials(o).status();
  EXPECT_EQ(bad.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(bad.message().find("'cross-16'"), absl::string_view::npos) << bad;
  o.trials_for_label = {{"cross-4", {2, 1}}};  // tasks only on the cage
  EXPECT_EQ(ListTrials(o).status().code(), absl::StatusCode::kInvalidArgument);
  o.trials_for_label = {{"cage-4", {1, 0}}};
  EXPECT_EQ(ListTrials(o).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(TrialLogTest, ScenarioTrialsParseAndFormat) {
  VAMRMP_ASSERT_OK_AND_ASSIGN(auto t,
                              ParseTrialsForLabel("cage-16=1x2,cross-32=5,hetero-8+16=3"));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t["cage-16"].tasks, 1);
  EXPECT_EQ(t["cage-16"].seeds, 2);
  EXPECT_EQ(t["cross-32"].tasks, 1);
  EXPECT_EQ(t["cross-32"].seeds, 5);
  EXPECT_EQ(t["hetero-8+16"].seeds, 3);
  EXPECT_EQ(FormatTrialsForLabel(t), "cage-16=1x2,cross-32=5,hetero-8+16=3");
  EXPECT_TRUE(ParseTrialsForLabel("")->empty());
  for (const std::string bad : {"cage-16=2", "cross-4=1x2", "cross-4=0", "cross-4=-1",
                                "cross-4=x", "=3", "cross-4", "cage-4=1x1,cage-4=2x2",
                                "cage-4=1x2x3"}) {
    absl::StatusOr<std::map<std::string, PlannerBenchmarkOptions::Trials>> r =
        ParseTrialsForLabel(bad);
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument) << bad;
  }
  EXPECT_NE(ParseTrialsForLabel("cross-4=1x2").status().message().find("cross-4=1x2"),
            absl::string_view::npos);
}

}  // namespace
}  // namespace vamrmp
