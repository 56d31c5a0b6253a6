#include "planners/search_context.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "primitives/backends.h"

namespace vamrmp {
namespace {

// A search's parts on a two-disc team: the context's borrowed state.
class SearchContextTest : public ::testing::Test {
 protected:
  SearchContextTest()
      : problem(planners_testing::DiscSwap(2)),
        backend(*MakeValidationBackend("ss", problem.team)),
        metered(*backend, &stats.primitives) {}
  PlanningProblem problem;
  std::unique_ptr<ValidationBackend> backend;
  PlannerStats stats;
  MeteredBackend metered;
  Rng rng{1};
};

TEST_F(SearchContextTest, CheckLimitsReportsIterationsNodesAndTheDeadline) {
  PlannerOptions o;
  o.max_iterations = 10;
  o.max_nodes = 100;
  const SearchContext ctx(o, Deadline(60), metered, rng, stats);
  EXPECT_TRUE(ctx.CheckLimits(99).ok());
  EXPECT_EQ(ctx.CheckLimits(100).code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(ctx.CheckLimits(100).message().find("node cap 100"), absl::string_view::npos);
  stats.iterations = 10;
  const absl::Status s = ctx.CheckLimits(0);
  EXPECT_EQ(s.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(s.message().find("iteration cap 10"), absl::string_view::npos) << s;

  const SearchContext expired(o, Deadline(1e-9), metered, rng, stats);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(expired.CheckLimits(0).code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_EQ(&expired.rng(), &ctx.rng());
  EXPECT_EQ(&expired.stats(), &stats);
  EXPECT_EQ(&ctx.team(), problem.team.get());
}

TEST_F(SearchContextTest, ABackendErrorComesFirst) {
  const PlannerOptions o;
  const SearchContext ctx(o, Deadline(60), metered, rng, stats);
  EXPECT_TRUE(ctx.BackendStatus().ok());
  const float q[] = {0, 0, 0};  // wrong dimension: the backend fails
  EXPECT_FALSE(metered.StateValid(0, q));
  EXPECT_FALSE(metered.ok());
  EXPECT_EQ(ctx.CheckLimits(0).code(), absl::StatusCode::kInternal);
  EXPECT_EQ(stats.primitives.state_calls, 1u);
}

TEST_F(SearchContextTest, ChildrenShareStateButNarrowTheirLimits) {
  PlannerOptions o;
  o.max_iterations = 100;
  const SearchContext ctx(o, Deadline(60), metered, rng, stats);
  stats.iterations = 40;
  const SearchContext budget = ctx.WithIterationBudget(5);
  stats.iterations = 44;
  EXPECT_TRUE(budget.CheckLimits(0).ok());
  stats.iterations = 45;
  EXPECT_EQ(budget.CheckLimits(0).code(), absl::StatusCode::kResourceExhausted);
  EXPECT_TRUE(ctx.CheckLimits(0).ok());
  // A budget beyond the parent's cap stops at the cap; a zero budget at once.
  EXPECT_TRUE(ctx.WithIterationBudget(1000).CheckLimits(0).ok());
  stats.iterations = 100;
  EXPECT_FALSE(ctx.WithIterationBudget(1000).CheckLimits(0).ok());
  stats.iterations = 0;
  EXPECT_FALSE(ctx.WithIterationBudget(0).CheckLimits(0).ok());
  EXPECT_TRUE(ctx.WithIterationBudget(~uint64_t{0}).CheckLimits(0).ok());

  const SearchContext soon = ctx.WithTimeLimit(1e-9);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(soon.CheckLimits(0).code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_TRUE(ctx.CheckLimits(0).ok());
  // A longer limit cannot extend the parent's deadline.
  const SearchContext short_parent(o, Deadline(1e-9), metered, rng, stats);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FALSE(short_parent.WithTimeLimit(100).CheckLimits(0).ok());
  EXPECT_GT(ctx.deadline().Remaining(), 50);
  EXPECT_LE(ctx.WithTimeLimit(2).deadline().Remaining(), 2);

  // Another backend, metered into the same statistics.
  std::unique_ptr<ValidationBackend> other = *MakeValidationBackend("vamrmp", problem.team);
  MeteredBackend other_metered(*other, &stats.primitives);
  const SearchContext swapped = ctx.WithBackend(other_metered);
  EXPECT_EQ(&swapped.backend(), &other_metered);
  EXPECT_TRUE(swapped.backend().StateValid(0, problem.start[0]));
  EXPECT_EQ(stats.primitives.state_calls, 1u);
  EXPECT_EQ(&ctx.backend(), &metered);
}

TEST(DeadlineTest, TreatsHugeAndInfiniteLimitsAsAYear) {
  EXPECT_FALSE(Deadline(std::numeric_limits<double>::infinity()).Expired());
  EXPECT_FALSE(Deadline(1e300).Expired());
  EXPECT_GT(Deadline(1e300).Remaining(), 364.0 * 24 * 3600);
  EXPECT_LT(Deadline(10).Elapsed(), 1.0);
}

// Expired() answers as steady_clock does, though a coarser clock answers
// most calls: never before the end, always after it (checked against
// steady_clock read just before each call), for limits below and above the
// coarse clock's margin.
TEST(DeadlineTest, ExpiresExactlyWhenSteadyClockPassesTheEnd) {
  using Clock = std::chrono::steady_clock;
  for (const double limit : {0.002, 0.03}) {
    const Clock::time_point before = Clock::now();
    const Deadline d(limit);
    const Clock::time_point after = Clock::now();
    const auto length = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(limit));
    int early = 0, late = 0, calls = 0;
    for (;;) {
      const Clock::time_point t = Clock::now();
      const bool expired = d.Expired();
      const Clock::time_point t_after = Clock::now();
      ++calls;
      early += expired && t_after < before + length;  // the end is after before + length
      late += !expired && t >= after + length;        // ... and not after after + length
      if (t >= after + length + std::chrono::milliseconds(20)) break;
    }
    EXPECT_EQ(early, 0) << limit << " s, " << calls << " calls";
    EXPECT_EQ(late, 0) << limit << " s, " << calls << " calls";
  }
}

}  // namespace
}  // namespace vamrmp
