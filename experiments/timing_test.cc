#include "experiments/timing.h"

#include <thread>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

// Behaviour, not speed: the median of a call that sleeps ~2 ms is at least
// 2 ms, and every sample ran the call (counted).
TEST(TimingTest, MedianCoversTheCall) {
  int calls = 0;
  TimingOptions options;
  options.samples = 3;
  const double s = MedianSeconds(
      [&] {
        ++calls;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      },
      options);
  EXPECT_GE(s, 2e-3);
  EXPECT_GE(calls, 1 + 1 + 3) << "warm-up, calibration and three samples";
}

TEST(TimingTest, FastCallsAreRepeatedPerSample) {
  int calls = 0;
  TimingOptions options;
  options.samples = 3;
  options.min_sample_seconds = 1e-4;
  const double s = MedianSeconds([&] { ++calls; }, options);
  EXPECT_GT(calls, 3 * 10) << "a nanosecond call must be repeated within a sample";
  EXPECT_LT(s, 1e-4);
}

}  // namespace
}  // namespace vamrmp
