#include "experiments/validation_experiment.h"

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

// Three motions per setting on the 4-Panda cage, with and without
// obstacles, timed once each.
ValidationExperimentOptions TinyOptions() {
  ValidationExperimentOptions o;
  o.sizes = {4};
  o.obstacles = {true, false};
  o.motions = 3;
  o.timing.samples = 1;
  o.timing.min_sample_seconds = 1e-6;
  return o;
}

// A tiny run of the main job: the table has a row per (setting, mode,
// method) and the paper's columns, every method ran on every motion, and the
// SIMD variants label every motion exactly as the scalar sphere checker.
TEST(ValidationExperimentTest, TinyRunProducesTheTable) {
  ValidationExperimentOptions o = TinyOptions();
  const absl::StatusOr<ValidationExperimentResult> r = RunValidationExperiment(o, nullptr);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->motions.size(), 6u);
  EXPECT_EQ(r->settings, (std::vector<std::string>{"cage-4", "cage-4-empty"}));
  for (const MotionRecord& m : r->motions) {
    ASSERT_EQ(m.early.size(), o.methods.size());
    ASSERT_EQ(m.exhaustive.size(), o.methods.size());
    EXPECT_GT(m.timesteps, 1u);
    EXPECT_TRUE(m.fcl_ran);
    for (std::size_t k = 0; k < o.methods.size(); ++k) {
      EXPECT_GE(m.early[k].seconds, 0);
      if (o.methods[k].backend != "fcl") {
        EXPECT_EQ(m.early[k].valid, m.sphere_valid) << o.methods[k].Name();
        EXPECT_EQ(m.exhaustive[k].valid, m.sphere_valid) << o.methods[k].Name();
      }
      EXPECT_EQ(m.exhaustive[k].effort.executed, m.exhaustive[k].effort.available)
          << "exhaustive runs execute every check";
      EXPECT_LE(m.early[k].effort.executed, m.early[k].effort.available);
    }
  }
  const MarkdownTable t = ValidationSummaryTable(*r);
  EXPECT_EQ(t.rows(), 2u * 2u * o.methods.size());
  EXPECT_EQ(t.header(),
            (std::vector<std::string>{"setting", "mode", "method", "valid/total", "FCL disagrees",
                                      "time (ms)", "vs FCL", "vs SS", "effort", "pair checks/s"}));
  EXPECT_EQ(t.cells()[0][2], "combined-rake");
  EXPECT_EQ(t.cells()[0][6].back(), 'x') << "a speedup over FCL";

  const std::string dir = ::testing::TempDir();
  ASSERT_TRUE(WriteValidationCsv(*r, dir + "/r.csv").ok());
  ASSERT_TRUE(WriteValidationJson(*r, dir + "/r.json").ok());
  std::ifstream csv(dir + "/r.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 1 + 6 * 2 * static_cast<int>(o.methods.size())) << "header + one row per run";
  EXPECT_FALSE(WriteValidationCsv(*r, "/nonexistent/dir/r.csv").ok());
}

TEST(ValidationExperimentTest, RejectsBadOptions) {
  ValidationExperimentOptions o;
  o.motions = 0;
  EXPECT_FALSE(RunValidationExperiment(o, nullptr).ok());
  o.motions = 1;
  o.sizes = {5};
  EXPECT_FALSE(RunValidationExperiment(o, nullptr).ok());
  EXPECT_FALSE(ParseValidationMethod("combined-zigzag").ok());
  EXPECT_EQ(ParseValidationMethod("hierarchical-linear")->packing, Packing::kLinear);
}

// An interrupted run's motion log gives back every motion it holds, bit for
// bit; a resumed run measures only the rest and tabulates the same labels.
TEST(ValidationExperimentTest, MotionLogResumesAnInterruptedRun) {
  ValidationExperimentOptions o = TinyOptions();
  o.fcl_exhaustive_every = 2;  // some runs are skipped (seconds -1): they round-trip too
  std::vector<std::string> lines = {MotionLogHeader(o)};
  ValidationExperimentHooks record;
  record.on_motion = [&](const MotionRecord& m) {
    lines.push_back(MotionRecordJson(o, m));
    return absl::OkStatus();
  };
  const absl::StatusOr<ValidationExperimentResult> full =
      RunValidationExperiment(o, nullptr, record);
  ASSERT_TRUE(full.ok()) << full.status();
  ASSERT_EQ(lines.size(), 1u + 6u);
  // Interrupted after 4 motions, in the middle of the fifth line.
  const std::string path = ::testing::TempDir() + "/motions.jsonl";
  {
    std::ofstream out(path);
    for (int k = 0; k < 5; ++k) out << lines[k] << "\n";
    out << lines[5].substr(0, 30);
  }
  absl::StatusOr<std::map<std::pair<std::string, int>, MotionRecord>> done = ReadMotionLog(path, o);
  ASSERT_TRUE(done.ok()) << done.status();
  ASSERT_EQ(done->size(), 4u);
  for (const MotionRecord& m : full->motions) {
    auto it = done->find({m.setting, m.motion});
    if (it == done->end()) continue;
    EXPECT_EQ(MotionRecordJson(o, it->second), MotionRecordJson(o, m));
    EXPECT_EQ(it->second.exhaustive.back().seconds, m.exhaustive.back().seconds);
  }
  int measured = 0;
  ValidationExperimentHooks resume;
  resume.done = &*done;
  resume.on_motion = [&](const MotionRecord&) {
    ++measured;
    return absl::OkStatus();
  };
  const absl::StatusOr<ValidationExperimentResult> resumed =
      RunValidationExperiment(o, nullptr, resume);
  ASSERT_TRUE(resumed.ok()) << resumed.status();
  EXPECT_EQ(measured, 2);
  ASSERT_EQ(resumed->motions.size(), full->motions.size());
  for (std::size_t k = 0; k < full->motions.size(); ++k) {
    EXPECT_EQ(resumed->motions[k].sphere_valid, full->motions[k].sphere_valid);
    EXPECT_EQ(resumed->motions[k].timesteps, full->motions[k].timesteps);
  }
  // Another run's log is refused, naming both runs.
  ValidationExperimentOptions other = o;
  other.seed = 2;
  EXPECT_EQ(ReadMotionLog(path, other).status().code(), absl::StatusCode::kFailedPrecondition);
  // A malformed line that is not the last is an error naming it.
  {
    std::ofstream out(path);
    out << lines[0] << "\n{\"record\": \"motion\", \"setting\": 3}\n" << lines[1] << "\n";
  }
  const auto bad = ReadMotionLog(path, o);
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("line 2"), absl::string_view::npos) << bad.status();
  EXPECT_EQ(ReadMotionLog(path + ".missing", o).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace vamrmp
