#include "experiments/summary_stats.h"

#include <cmath>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

TEST(SummaryStatsTest, MedianOfOddEvenAndEmptyLists) {
  EXPECT_EQ(Median({3, 1, 2}), 2);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(Median({})));
}

TEST(SummaryStatsTest, PercentileIsTheNearestRank) {
  std::vector<double> v;
  for (int k = 100; k >= 1; --k) v.push_back(k);  // 1..100, unsorted
  EXPECT_EQ(Percentile(v, 95), 95);
  EXPECT_EQ(Percentile(v, 100), 100);
  EXPECT_EQ(Percentile(v, 0.5), 1);
  EXPECT_EQ(Percentile({7, 9}, 50), 7);
  EXPECT_EQ(Percentile({7, 9}, 51), 9);
  EXPECT_TRUE(std::isnan(Percentile({}, 95)));
}

TEST(SummaryStatsTest, SecondsCarryAReadableUnit) {
  EXPECT_EQ(FormatSeconds(412e-6), "412 us");
  EXPECT_EQ(FormatSeconds(3.4e-3), "3.4 ms");
  EXPECT_EQ(FormatSeconds(1.254), "1.25 s");
  EXPECT_EQ(FormatSeconds(NAN), "-");
}

}  // namespace
}  // namespace vamrmp
