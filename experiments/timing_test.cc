#include "experiments/timing.h"

#include <thread>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

// Behaviour, not speed: the median of a call that sleeps ~0.5 ms is at least
// 0.5 ms, and every sample ran the call (counted).
TEST(TimingTest, MedianCoversTheCall) {
  int calls = 0;
  TimingOptions options;
  options.samples = 3;
  options.long_call_seconds = 10;  // a loaded machine may oversleep: keep the sampled path
  const double s = MedianSeconds(
      [&] {
        ++calls;
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      },
      options);
  EXPECT_GE(s, 5e-4);
  EXPECT_GE(calls, 1 + 1 + 3) << "warm-up, calibration and three samples";
}

// A call far above the clock's resolution is timed once after the warm-up.
TEST(TimingTest, LongCallsAreTimedOnce) {
  int calls = 0;
  TimingOptions options;
  options.long_call_seconds = 1e-3;
  const double s = MedianSeconds(
      [&] {
        ++calls;
        std::this_thread::sleep_for(std::chrono::milliseconds(3));
      },
      options);
  EXPECT_GE(s, 3e-3);
  EXPECT_EQ(calls, 2) << "one warm-up and one timed call";
}

TEST(TimingTest, FastCallsAreRepeatedPerSample) {
  int calls = 0;
  TimingOptions options;
  options.samples = 3;
  options.min_sample_seconds = 1e-4;
  options.long_call_seconds = 10;  // a preempted warm-up must not switch paths
  const double s = MedianSeconds([&] { ++calls; }, options);
  EXPECT_GT(calls, 3 * 10) << "a nanosecond call must be repeated within a sample";
  EXPECT_LT(s, 1e-4);
}

}  // namespace
}  // namespace vamrmp
