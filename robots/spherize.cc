// Builds a covering sphere model from a robot's collision meshes
// (robots/spherize_lib.h) for several sphere budgets, measures each,
// writes the chosen one as a spherized URDF and prints its coverage report.
//
//   bazel run //robots:spherize -- --urdf=third_party/robots/panda/panda.urdf
//     --srdf=third_party/robots/panda/panda.srdf --group=panda_arm
//     --max_miss_mm=1 --output=panda_covering.urdf
//
// Every link is spherized with 1..--max_per_link spheres; each budget of
// --budgets is spent over the links where it removes most volume outside the
// meshes. Each budget's model is measured on fresh samples (another seed
// than the build's): its largest miss over every link's own spheres, its
// sphere count and its excess; the trade-off table lists them all. The model
// written has the fewest spheres among those within --max_miss_mm
// everywhere, with at most --max_spheres spheres and an excess within
// --excess_slack points of the least. Relative paths are taken relative to
// `bazel run`'s directory.
#include <iostream>
#include <string>
#include <vector>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "experiments/markdown_table.h"
#include "io/report_writer.h"
#include "robots/robot_files_flags.h"
#include "robots/robot_loader.h"
#include "robots/sphere_coverage_lib.h"
#include "robots/sphere_coverage_report.h"
#include "robots/spherize_lib.h"

// As typed, for the written file's comment (robot_files_flags.cc).
ABSL_DECLARE_FLAG(std::string, urdf);
ABSL_FLAG(std::string, output, "", "the spherized URDF to write (required)");
ABSL_FLAG(double, max_miss_mm, 1.0, "no surface point farther than this outside the spheres");
ABSL_FLAG(std::string, budgets, "20,30,40,50,60,80,100",
          "comma-separated total sphere counts to build and compare");
ABSL_FLAG(int, max_per_link, 24, "most spheres any one link may get");
ABSL_FLAG(int, max_spheres, 100, "choose among models with at most this many spheres");
ABSL_FLAG(double, excess_slack, 2.0,
          "percentage points of excess worth giving up for fewer spheres when choosing");
ABSL_FLAG(double, grid_mm, 5.0, "candidate centre grid spacing");
ABSL_FLAG(int, cover_samples, 6000, "surface samples per link to cover (besides vertices)");
ABSL_FLAG(int, verify_samples, 20000, "fresh surface samples per link to measure each model");
ABSL_FLAG(uint64_t, seed, 1, "seed of every sample");

namespace vamrmp {
namespace {

struct Measured {
  int budget = 0;
  std::vector<LinkSpheres> spheres;
  int count = 0;
  double worst_miss = 0, excess = 0, excess_stderr = 0;
  std::string worst_link;
};

int Main() {
  auto fail = [](const absl::Status& s) {
    std::cerr << "spherize: " << s.message() << "\n";
    return s.code() == absl::StatusCode::kInvalidArgument ? 2 : 1;
  };
  RobotFiles f = RobotFilesFromFlags();
  const std::string output = UserPath(absl::GetFlag(FLAGS_output));
  if (f.urdf.empty()) return fail(absl::InvalidArgumentError("--urdf is required"));
  if (output.empty()) return fail(absl::InvalidArgumentError("--output is required"));
  if (absl::Status s = CheckWritable(output); !s.ok()) return fail(s);
  std::vector<int> budgets;
  for (const absl::string_view v : absl::StrSplit(absl::GetFlag(FLAGS_budgets), ',')) {
    int n = 0;
    if (!absl::SimpleAtoi(v, &n) || n < 1) {
      return fail(absl::InvalidArgumentError(
          absl::StrFormat("--budgets: '%s' is not a positive sphere count", std::string(v))));
    }
    budgets.push_back(n);
  }
  const int max_spheres = absl::GetFlag(FLAGS_max_spheres);
  if (max_spheres < 1) return fail(absl::InvalidArgumentError("--max_spheres must be >= 1"));

  absl::StatusOr<std::vector<LinkInfo>> links = LoadLinkTree(f);
  if (!links.ok()) return fail(links.status());
  absl::StatusOr<std::vector<LinkMesh>> meshes = LoadLinkMeshes(*links);
  if (!meshes.ok()) return fail(meshes.status());
  if (meshes->empty()) {
    return fail(absl::InvalidArgumentError(f.urdf + ": no link has a collision mesh"));
  }
  SpherizeOptions o;
  o.max_miss_m = absl::GetFlag(FLAGS_max_miss_mm) / 1000;
  o.grid_m = absl::GetFlag(FLAGS_grid_mm) / 1000;
  o.cover_samples = absl::GetFlag(FLAGS_cover_samples);
  o.seed = absl::GetFlag(FLAGS_seed);
  CoverageOptions verify;
  verify.surface_samples = absl::GetFlag(FLAGS_verify_samples);
  verify.seed = o.seed + 424242;  // not the build's samples

  o.max_per_link = absl::GetFlag(FLAGS_max_per_link);
  std::vector<std::vector<SpherizeTrial>> trials;
  for (const LinkMesh& m : *meshes) {
    std::cerr << absl::StrFormat("spherize: %s: 1..%d spheres...", m.name, o.max_per_link);
    absl::StatusOr<std::vector<SpherizeTrial>> t = SpherizeCounts(m, o);
    if (!t.ok()) return fail(t.status());
    std::cerr << absl::StrFormat(" excess %.0f%% with 1, %.0f%% with %d\n",
                                 100 * t->front().outside_volume / t->front().union_volume,
                                 100 * t->back().outside_volume / t->back().union_volume,
                                 o.max_per_link);
    trials.push_back(*std::move(t));
  }
  std::vector<Measured> models;
  for (const int budget : budgets) {
    absl::StatusOr<std::vector<LinkSpheres>> s = AllocateSpheres(trials, budget);
    if (!s.ok()) return fail(s.status());
    Measured m;
    m.budget = budget;
    m.spheres = *std::move(s);
    double volume = 0, outside = 0, var = 0;
    for (std::size_t k = 0; k < meshes->size(); ++k) {
      absl::StatusOr<LinkCoverage> c =
          MeasureLinkCoverage((*meshes)[k], m.spheres[k].spheres, verify);
      if (!c.ok()) return fail(c.status());
      m.count += c->spheres;
      if (c->own.max_m > m.worst_miss) {
        m.worst_miss = c->own.max_m;
        m.worst_link = c->link;
      }
      volume += c->sphere_volume_m3;
      outside += c->excess_share * c->sphere_volume_m3;
      var += std::pow(c->excess_stderr * c->sphere_volume_m3, 2);
    }
    m.excess = outside / volume;
    m.excess_stderr = std::sqrt(var) / volume;
    std::cerr << absl::StrFormat("spherize: budget %d: %d spheres, max miss %.3f mm, excess %.1f%%\n",
                                 budget, m.count, 1000 * m.worst_miss, 100 * m.excess);
    models.push_back(std::move(m));
  }
  // Choose by measurement: among the models within the miss everywhere and
  // the sphere cap, the fewest spheres whose excess is within
  // --excess_slack of the least (more spheres cost planning time).
  double least = INFINITY;
  for (const Measured& m : models) {
    if (m.worst_miss <= o.max_miss_m && m.count <= max_spheres) least = std::min(least, m.excess);
  }
  int best = -1;
  const double slack = absl::GetFlag(FLAGS_excess_slack) / 100;
  for (std::size_t k = 0; k < models.size(); ++k) {
    const Measured& m = models[k];
    if (m.worst_miss > o.max_miss_m || m.count > max_spheres || m.excess > least + slack) continue;
    if (best < 0 || m.count < models[best].count) best = static_cast<int>(k);
  }
  if (best < 0) {
    return fail(absl::InternalError(absl::StrFormat(
        "no model keeps every miss within %g mm (see the table above)", 1000 * o.max_miss_m)));
  }
  MarkdownTable curve({"budget", "spheres", "max miss mm (link)", "excess (+- s.e.)", "chosen"});
  for (std::size_t k = 0; k < models.size(); ++k) {
    const Measured& m = models[k];
    curve.AddRow({absl::StrFormat("%d", m.budget), absl::StrFormat("%d", m.count),
                  absl::StrFormat("%.3f (%s)", 1000 * m.worst_miss, m.worst_link),
                  absl::StrFormat("%.1f%% +- %.1f", 100 * m.excess, 100 * m.excess_stderr),
                  static_cast<int>(k) == best ? "yes" : ""});
  }
  std::cout << "# Spherize: " << f.urdf << "\n\nTrade-off (measured on fresh samples, "
            << verify.surface_samples << " per link; max miss over every link's own spheres):\n\n"
            << curve.ToString() << "\n";

  const Measured& chosen = models[best];
  const std::string comment = absl::StrFormat(
      "Covering sphere model made by VA-MRMP's spherizer (bazel run //robots:spherize) from the "
      "collision meshes of %s: max_miss_mm=%g budget=%d max_per_link=%d grid_mm=%g cover_samples=%d seed=%d; "
      "%d spheres, measured max miss %.3f mm, excess %.1f%%.",
      absl::GetFlag(FLAGS_urdf), 1000 * o.max_miss_m, chosen.budget, o.max_per_link, 1000 * o.grid_m,
      o.cover_samples, o.seed, chosen.count, 1000 * chosen.worst_miss, 100 * chosen.excess);
  if (absl::Status s = WriteSpherizedUrdf(f.urdf, chosen.spheres, output, comment); !s.ok()) {
    return fail(s);
  }
  std::cerr << "spherize: wrote " << output << "\n";

  // The written file, loaded back as users will, and measured.
  f.spheres_urdf = output;
  absl::StatusOr<RobotModel> model = LoadRobotModel(f);
  if (!model.ok()) return fail(model.status());
  absl::StatusOr<CoverageReport> report = MeasureCoverage(*model, verify);
  if (!report.ok()) return fail(report.status());
  std::cout << "Coverage of the written model (" << output << "):\n\n"
            << CoverageTable(*report).ToString();
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
