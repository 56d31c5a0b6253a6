// Timing that can be trusted on a noisy 2-core machine: a monotonic clock,
// warm-up, and the median of repeats for anything shorter than the clock's
// useful resolution.
//
//   const double s = MedianSeconds([&] { backend.MotionValidation(paths, opts); });
#ifndef VAMRMP_EXPERIMENTS_TIMING_H_
#define VAMRMP_EXPERIMENTS_TIMING_H_

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace vamrmp {

using Clock = std::chrono::steady_clock;  // monotonic, unaffected by clock changes

inline double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// This thread's CPU time in seconds: what a loaded machine's waits for a core
// do not inflate (a long run is preempted more often than a short one, so
// wall-time ratios between them grow with the load).
inline double ThreadCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct TimingOptions {
  // One warm-up call (caches, branch predictors, lazy dispatch) is not timed.
  int warmup_calls = 1;
  // Each sample runs the call enough times to last at least this long, so
  // sub-microsecond calls are not lost in the clock's resolution.
  double min_sample_seconds = 20e-6;
  // Number of samples whose median is reported.
  int samples = 5;
  // Calls of one sample are capped so a very fast call cannot spin forever.
  int max_calls_per_sample = 1 << 16;
  // A call that takes longer than this (in the warm-up) is far above the
  // clock's resolution: it is timed once more and that time is reported.
  double long_call_seconds = 2e-3;
};

// Median over `samples` of the mean time of one call of `f`, in seconds.
template <class F>
double MedianSeconds(F&& f, const TimingOptions& options = {}) {
  {
    const Clock::time_point start = Clock::now();
    for (int i = 0; i < options.warmup_calls; ++i) f();
    if (options.warmup_calls > 0 &&
        SecondsSince(start) / options.warmup_calls >= options.long_call_seconds) {
      const Clock::time_point once = Clock::now();
      f();
      return SecondsSince(once);
    }
  }
  // Calibrate: how many calls make one sample last min_sample_seconds.
  int calls = 1;
  for (;;) {
    const Clock::time_point start = Clock::now();
    for (int i = 0; i < calls; ++i) f();
    const double s = SecondsSince(start);
    if (s >= options.min_sample_seconds || calls >= options.max_calls_per_sample) break;
    calls = std::min(options.max_calls_per_sample, calls * (s > 0 ? 2 : 16));
  }
  std::vector<double> per_call(options.samples);
  for (double& sample : per_call) {
    const Clock::time_point start = Clock::now();
    for (int i = 0; i < calls; ++i) f();
    sample = SecondsSince(start) / calls;
  }
  std::nth_element(per_call.begin(), per_call.begin() + per_call.size() / 2, per_call.end());
  return per_call[per_call.size() / 2];
}

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_TIMING_H_
