// The coverage report (robots/sphere_coverage_lib.h) as a Markdown table and
// as JSON: what `bazel run //robots:sphere_coverage` prints and writes.
//
//   absl::StatusOr<CoverageReport> r = MeasureCoverage(model, {});
//   std::cout << CoverageTable(*r).ToString();
//   absl::Status s = WriteCoverageJson(*r, "coverage.json");
#ifndef VAMRMP_ROBOTS_SPHERE_COVERAGE_REPORT_H_
#define VAMRMP_ROBOTS_SPHERE_COVERAGE_REPORT_H_

#include <string>

#include "absl/status/status.h"
#include "experiments/markdown_table.h"
#include "robots/sphere_coverage_lib.h"

namespace vamrmp {

// One row per link and one for the robot: spheres, share of surface outside
// the link's own spheres (any miss, > 1 mm, > 5 mm), p99 and maximum miss
// (mm), the same against any sphere of the robot, and the excess.
MarkdownTable CoverageTable(const CoverageReport& report);

// The report as one JSON object: model, options, links[], robot.
std::string CoverageJson(const CoverageReport& report);
absl::Status WriteCoverageJson(const CoverageReport& report, const std::string& path);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_SPHERE_COVERAGE_REPORT_H_
