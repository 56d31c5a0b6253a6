#include "robots/sphere_coverage_report.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "io/report_writer.h"

namespace vamrmp {
namespace {

std::string Percent(double share) { return absl::StrFormat("%.1f%%", 100 * share); }
std::string Mm(double m) { return absl::StrFormat("%.1f", 1000 * m); }

std::vector<std::string> Row(const LinkCoverage& c) {
  return {c.link,
          absl::StrCat(c.spheres),
          Percent(c.own.outside_share),
          Percent(c.own.over_1mm_share),
          Percent(c.own.over_5mm_share),
          Mm(c.own.p99_m),
          Mm(c.own.max_m),
          Percent(c.robot.outside_share),
          Mm(c.robot.p99_m),
          Mm(c.robot.max_m),
          absl::StrFormat("%.1f%% +- %.1f", 100 * c.excess_share, 100 * c.excess_stderr)};
}

std::string StatsJson(const MissStats& s) {
  return absl::StrFormat(
      "{\"outside_share\": %.6g, \"over_1mm_share\": %.6g, \"over_5mm_share\": %.6g, "
      "\"p99_miss_mm\": %.6g, \"max_miss_mm\": %.6g}",
      s.outside_share, s.over_1mm_share, s.over_5mm_share, 1000 * s.p99_m, 1000 * s.max_m);
}

std::string LinkJson(const LinkCoverage& c) {
  return absl::StrFormat(
      "{\"link\": %s, \"spheres\": %d, \"vertices\": %d, \"surface_samples\": %d, "
      "\"area_m2\": %.6g, \"own\": %s, \"robot\": %s, \"sphere_volume_m3\": %.6g, "
      "\"excess_share\": %.6g, \"excess_stderr\": %.6g, \"volume_samples\": %d}",
      JsonString(c.link), c.spheres, c.vertices, c.surface_samples, c.area_m2, StatsJson(c.own),
      StatsJson(c.robot), c.sphere_volume_m3, c.excess_share, c.excess_stderr, c.volume_samples);
}

}  // namespace

MarkdownTable CoverageTable(const CoverageReport& report) {
  MarkdownTable t({"link", "spheres", "outside", "> 1 mm", "> 5 mm", "p99 mm", "max mm",
                   "robot: outside", "robot p99 mm", "robot max mm", "excess (+- s.e.)"});
  for (const LinkCoverage& c : report.links) t.AddRow(Row(c));
  t.AddRow(Row(report.robot));
  return t;
}

std::string CoverageJson(const CoverageReport& r) {
  std::vector<std::string> links;
  for (const LinkCoverage& c : r.links) links.push_back(LinkJson(c));
  return absl::StrFormat(
      "{\"model\": %s, \"options\": {\"surface_samples\": %d, \"configurations\": %d, "
      "\"volume_samples\": %d, \"seed\": %d},\n \"links\": [\n  %s],\n \"robot\": %s}\n",
      JsonString(r.model), r.options.surface_samples, r.options.configurations,
      r.options.volume_samples, r.options.seed, absl::StrJoin(links, ",\n  "),
      LinkJson(r.robot));
}

absl::Status WriteCoverageJson(const CoverageReport& report, const std::string& path) {
  return WriteWholeFile(path, CoverageJson(report));
}

}  // namespace vamrmp
