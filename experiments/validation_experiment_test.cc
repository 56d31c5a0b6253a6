#include "experiments/validation_experiment.h"

#include <fstream>
#include <sstream>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

// A tiny run of the main job: the table has a row per (setting, mode,
// method) and the paper's columns, every method ran on every motion, and the
// SIMD variants label every motion exactly as the scalar sphere checker.
TEST(ValidationExperimentTest, TinyRunProducesTheTable) {
  ValidationExperimentOptions o;
  o.sizes = {4};
  o.obstacles = {true, false};
  o.motions = 3;
  o.timing.samples = 1;
  o.timing.min_sample_seconds = 1e-6;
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
  EXPECT_EQ(t.header(), (std::vector<std::string>{"setting", "mode", "method", "valid/total",
                                                  "FCL disagrees", "time (ms)", "vs FCL",
                                                  "vs SS", "effort", "pair checks/s"}));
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

}  // namespace
}  // namespace vamrmp
