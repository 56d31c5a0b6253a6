// Builds a covering sphere model from a robot's collision meshes: spheres
// such that no surface point lies more than a tolerance outside their union
// (checked by robots/sphere_coverage_lib.h), with a given number of spheres
// and as little volume outside the meshes as that number allows.
//
//   absl::StatusOr<std::vector<LinkMesh>> meshes = LoadLinkMeshes(*LoadLinkTree(files));
//   std::vector<std::vector<SpherizeTrial>> t;  // per link: SpherizeCounts(mesh, o)
//   absl::StatusOr<std::vector<LinkSpheres>> s = AllocateSpheres(t, /*total=*/100);
//   absl::Status w = WriteSpherizedUrdf(files.urdf, *s, "robot_covering.urdf", "made by ...");
//
// One link with k spheres (SpherizeLink; deterministic for a seed):
//  1. Interior: the points of a grid (spacing `grid_m`, finer for thin
//     links: at most 1/8 of the link's smallest box side) inside the mesh
//     (winding number), with their depths (exact distance to the surface).
//  2. Centres: k points spread over the interior (farthest-point seeding
//     from the deepest point, then k-means): they follow the link's bulk,
//     so spheres around them stick out of the mesh little.
//  3. Cover set: every vertex and `cover_samples` area-weighted surface
//     samples; each goes to its nearest centre; each centre moves to the
//     centre of the smallest sphere around its points (a few rounds of
//     both), and its radius reaches its farthest point: every cover point
//     is covered.
//  4. Shrink: each sphere in turn (largest first) shrinks to the smallest
//     radius that still covers, within cover_tolerance = `cover_fraction` *
//     max_miss, the cover points no other sphere covers, and is dropped if
//     there are none (the rest of the tolerance is for the surface between
//     the samples).
//  5. Refine: fresh surface samples (another seed each round, up to
//     `refine_rounds`) missed by more than the cover tolerance: the sphere
//     that misses each least grows to reach it.
// A robot: every link for k = 1..max_per_link (SpherizeCounts, each with
// its union and outside volume by Monte Carlo), then AllocateSpheres spends
// a total budget greedily where the volume outside the meshes falls most
// per added sphere. Radii are rounded up to 1 um (and centres to 1 um,
// radii grown by 1 um for it) as the URDF stores them.
#ifndef VAMRMP_ROBOTS_SPHERIZE_LIB_H_
#define VAMRMP_ROBOTS_SPHERIZE_LIB_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "robots/sphere_coverage_lib.h"

namespace vamrmp {

struct SpherizeOptions {
  double max_miss_m = 1e-3;
  double cover_fraction = 0.3;
  double grid_m = 0.005;
  int cover_samples = 6000;
  int refine_rounds = 5;
  int refine_samples = 20000;
  int max_per_link = 24;        // SpherizeCounts: k = 1..max_per_link
  int excess_samples = 4000;    // Monte Carlo points per trial's excess
  uint64_t seed = 1;
};

struct LinkSpheres {
  std::string link;
  std::vector<Ball> spheres;  // in the link frame
};

// One link spherized with k centres (at most k spheres: shrinking may drop
// some). Errors: bad options (naming the value), k < 1, a link whose mesh
// has no interior point on the grid (naming the link).
absl::StatusOr<LinkSpheres> SpherizeLink(const LinkMesh& mesh, int spheres,
                                         const SpherizeOptions& options);

// The link for k = 1..max_per_link, each with its volumes.
struct SpherizeTrial {
  LinkSpheres spheres;
  double union_volume = 0, outside_volume = 0;
};
absl::StatusOr<std::vector<SpherizeTrial>> SpherizeCounts(const LinkMesh& mesh,
                                                          const SpherizeOptions& options);

// One trial per link (trials[l]: SpherizeCounts of link l) within `total`
// spheres: each link's first trial, then greedily the trial change that
// removes most outside volume per added sphere. Error: total < links.
absl::StatusOr<std::vector<LinkSpheres>> AllocateSpheres(
    const std::vector<std::vector<SpherizeTrial>>& trials, int total);

// `source_urdf` with every <collision> and <visual> element removed and the
// spheres added as <collision><sphere> elements of their links (joints,
// limits and the rest kept): a spherized URDF for RobotFiles::spheres_urdf
// (or, without meshes, as a URDF of its own). `comment` goes in an XML
// comment at the top. Errors name the file or the link.
absl::Status WriteSpherizedUrdf(const std::string& source_urdf,
                                const std::vector<LinkSpheres>& spheres,
                                const std::string& output, const std::string& comment);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_SPHERIZE_LIB_H_
