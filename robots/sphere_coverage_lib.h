// How well a sphere model covers a robot's collision meshes: per link and
// for the whole robot, how much of the mesh surface lies outside the union
// of the spheres, by how much (the "miss"), and how much of the spheres'
// volume lies outside the meshes (the "excess").
//
//   absl::StatusOr<RobotModel> m = LoadRobotModel(files);           // robot_loader.h
//   absl::StatusOr<CoverageReport> r = MeasureCoverage(*m, {});
//   std::cout << CoverageTable(*r).ToString();                        // sphere_coverage_report.h
//
// What is measured, per link with collision meshes (all of the link's
// meshes together, in the link frame):
//  * Surface points: every vertex, and `surface_samples` points uniform over
//    the surface (area-weighted, seeded). The miss of a point is its
//    distance to the union of the spheres (0 inside it). The shares and the
//    99th percentile are over the area samples (so they estimate shares of
//    surface area); the maximum is over the samples and the vertices.
//  * "own": the link's own spheres only (what a model promises per link).
//  * "robot": any sphere of the robot, at `configurations` configurations
//    uniform in the joint bounds (a neighbour's spheres can cover a link's
//    joint housing); statistics over all (configuration, point) pairs.
//  * Excess: the share of the volume of the union of the link's spheres that
//    lies outside the link's meshes, by Monte Carlo: `volume_samples` points
//    uniform in that union (rejection from its bounding box), each tested
//    with a winding-number point-in-mesh test (geometry/mesh_sampling.h).
//    The standard error sqrt(p (1 - p) / n) is reported with it.
// The robot row pools every link (shares weighted by area, excess by sphere
// volume). Percentiles come from a histogram of 0.01 mm bins (rounded up:
// an upper bound within 0.01 mm); maxima are exact.
//
// Errors (each names the model, link or file): a link with collision meshes
// but no spheres, a link with spheres but no mesh (its excess is
// undefined), a mesh that fails to load, a model with no mesh at all, bad
// options.
#ifndef VAMRMP_ROBOTS_SPHERE_COVERAGE_LIB_H_
#define VAMRMP_ROBOTS_SPHERE_COVERAGE_LIB_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "geometry/triangle_mesh.h"
#include "robots/robot_model.h"

namespace vamrmp {

// A point is outside the union when its miss exceeds this (1 um): a surface
// point on a sphere's boundary is covered whatever the rounding.
inline constexpr double kCoveredWithin = 1e-6;

// A sphere in double precision (the coverage arithmetic is all double).
struct Ball {
  Point3d center;
  double radius = 0;
};

// The collision meshes of one link, merged, in the link frame (each mesh
// scaled and placed at its <origin>), with its box and area.
struct LinkMesh {
  int link = -1;  // index into RobotDescription::links
  std::string name;
  TriangleMesh mesh;
  std::array<Point3d, 2> box;
  double area = 0;
};

// Every link of `links` that has collision meshes, in order. Errors name
// the link and the file.
absl::StatusOr<std::vector<LinkMesh>> LoadLinkMeshes(const std::vector<LinkInfo>& links);

struct CoverageOptions {
  int surface_samples = 20000;  // per link, besides its vertices
  int configurations = 50;      // for the "robot" statistics; 0: skip them
  int volume_samples = 20000;   // per link, for the excess
  uint64_t seed = 1;
};

struct MissStats {
  double outside_share = 0;  // of the surface: miss > kCoveredWithin
  double over_1mm_share = 0, over_5mm_share = 0;
  double p99_m = 0;  // 99th percentile of the miss (an upper bound within 0.01 mm)
  double max_m = 0;
};

struct LinkCoverage {
  std::string link;
  int spheres = 0;
  std::size_t vertices = 0, surface_samples = 0;
  double area_m2 = 0;
  MissStats own;
  MissStats robot;  // equal to own when no configuration was measured
  double sphere_volume_m3 = 0;  // of the union of the link's spheres
  double excess_share = 0, excess_stderr = 0;
  std::size_t volume_samples = 0;
};

struct CoverageReport {
  std::string model;
  CoverageOptions options;
  std::vector<LinkCoverage> links;
  LinkCoverage robot;  // "(robot)": every link pooled
};

// The own-sphere statistics and the excess of one mesh and its spheres
// (robot = own). Errors: no spheres, a mesh without area, bad options.
absl::StatusOr<LinkCoverage> MeasureLinkCoverage(const LinkMesh& link, absl::Span<const Ball> spheres,
                                                 const CoverageOptions& options);

absl::StatusOr<CoverageReport> MeasureCoverage(const RobotModel& model,
                                               const CoverageOptions& options);

// The distance from p to the union of `spheres` (0 inside; +inf for none).
double MissDistance(const Point3d& p, absl::Span<const Ball> spheres);

// A model's spheres on link `link`, as Balls in the link frame.
std::vector<Ball> LinkBalls(const RobotDescription& d, int link);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_SPHERE_COVERAGE_LIB_H_
