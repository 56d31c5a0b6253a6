// The statistics and number formats the experiment tables share: medians,
// percentiles, durations with a unit a reader takes in at a glance.
//
//   const double m = Median(times);                  // NaN for no values
//   table.AddRow({FormatSeconds(m), FormatSeconds(Percentile(times, 95))});
#ifndef VAMRMP_EXPERIMENTS_SUMMARY_STATS_H_
#define VAMRMP_EXPERIMENTS_SUMMARY_STATS_H_

#include <string>
#include <vector>

namespace vamrmp {

// The middle value (the mean of the two middle ones for an even count);
// NaN for an empty list.
double Median(std::vector<double> values);

// The nearest-rank p-th percentile (0 < p <= 100): the smallest value with at
// least p% of the values at or below it; NaN for an empty list.
double Percentile(std::vector<double> values, double p);

// "412 us", "3.4 ms", "1.25 s"; "-" for NaN.
std::string FormatSeconds(double seconds);

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_SUMMARY_STATS_H_
