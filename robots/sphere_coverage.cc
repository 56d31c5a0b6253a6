// How well a sphere model covers a robot's collision meshes
// (robots/sphere_coverage_lib.h): a table on stdout, JSON with --output.
//
//   bazel run //robots:sphere_coverage -- --urdf=third_party/robots/panda/panda.urdf
//     --spheres=third_party/robots/panda/panda_spherized.urdf
//     --srdf=third_party/robots/panda/panda.srdf --output=coverage.json
//
// Relative paths are taken relative to the directory `bazel run` was typed
// in. Without --group or --base_link/--tip_link the whole robot is loaded
// (root link to its longest chain), as the random configurations need.
#include <iostream>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "io/report_writer.h"
#include "robots/robot_files_flags.h"
#include "robots/robot_loader.h"
#include "robots/sphere_coverage_lib.h"
#include "robots/sphere_coverage_report.h"

ABSL_FLAG(std::string, spheres, "", "spherized URDF with the spheres (empty: those of --urdf)");
ABSL_FLAG(std::string, output, "", "write the report as JSON to this file");
ABSL_FLAG(int, surface_samples, 20000, "area-weighted surface samples per link (besides vertices)");
ABSL_FLAG(int, configurations, 50, "random configurations for the robot-wide miss (0: skip)");
ABSL_FLAG(int, volume_samples, 20000, "Monte Carlo points per link for the excess");
ABSL_FLAG(uint64_t, seed, 1, "seed of every sample");

namespace vamrmp {
namespace {

int Main() {
  auto fail = [](const absl::Status& s) {
    std::cerr << "sphere_coverage: " << s.message() << "\n";
    return s.code() == absl::StatusCode::kInvalidArgument ? 2 : 1;
  };
  RobotFiles f = RobotFilesFromFlags();
  f.spheres_urdf = UserPath(absl::GetFlag(FLAGS_spheres));
  if (f.urdf.empty()) return fail(absl::InvalidArgumentError("--urdf is required"));
  const std::string output = UserPath(absl::GetFlag(FLAGS_output));
  if (!output.empty()) {
    if (absl::Status s = CheckWritable(output); !s.ok()) return fail(s);
  }
  absl::StatusOr<RobotModel> model = LoadRobotModel(f);
  if (!model.ok()) return fail(model.status());
  CoverageOptions o;
  o.surface_samples = absl::GetFlag(FLAGS_surface_samples);
  o.configurations = absl::GetFlag(FLAGS_configurations);
  o.volume_samples = absl::GetFlag(FLAGS_volume_samples);
  o.seed = absl::GetFlag(FLAGS_seed);
  std::cerr << "sphere_coverage: " << model->name() << ", " << model->num_spheres()
            << " spheres, measuring...\n";
  absl::StatusOr<CoverageReport> r = MeasureCoverage(*model, o);
  if (!r.ok()) return fail(r.status());
  std::cout << "# Sphere coverage: " << model->description().source << "\n\n"
            << "Miss: distance of a mesh surface point outside the union of the link's own "
               "spheres (robot: of any sphere, over "
            << o.configurations
            << " random configurations); shares of surface area; excess: share of the "
               "spheres' volume outside the meshes (Monte Carlo, +- one standard error).\n\n"
            << CoverageTable(*r).ToString();
  if (!output.empty()) {
    if (absl::Status s = WriteCoverageJson(*r, output); !s.ok()) return fail(s);
    std::cerr << "sphere_coverage: wrote " << output << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
