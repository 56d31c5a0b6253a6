// A solution viewer: one self-contained HTML page per path set, with
// three.js inlined (third_party/threejs), so it opens from file:// with no
// server and no network. The page draws every robot as its collision
// spheres (one colour per robot) and, where its model has them, its
// collision meshes (the URDF's: Franka's for the Panda), each shown or
// hidden by a checkbox (or `#meshes=0`, `#spheres=0`), and every obstacle (boxes, cylinders,
// capsules, spheres), with a timeline slider, play/pause and `#frame=N` in
// the URL; the first robot-robot conflict (FindFirstConflict) of an invalid
// path set is named in the panel, marked on the timeline, and the spheres in
// contact are drawn red at its timestep. A browser without WebGL gets a
// clear message instead of a blank page.
//
//   SolutionPageOptions o;  o.title = "cage-4, Composite RRT-C, seed 1";
//   absl::Status s = WriteSolutionPage("cage-4.html", team, result.paths, o);
//
// The page writes its state into the DOM for scripts and tests: the element
// #status has the text "frame N of F, timestep T, R robots, S spheres"
// (then ", M mesh parts" when meshes are drawn) and the attributes
// data-frame, data-frames, data-timestep, data-robots, data-spheres,
// data-meshes (mesh parts drawn), data-webgl ("1"/"0") and
// data-conflict-shown ("1" while the conflict's contact spheres are drawn).
#ifndef VAMRMP_VIEWER_SOLUTION_PAGE_H_
#define VAMRMP_VIEWER_SOLUTION_PAGE_H_

#include <cstddef>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "primitives/path.h"
#include "primitives/team.h"

namespace vamrmp {

struct SolutionPageOptions {
  std::string title = "VA-MRMP solution";
  // A line under the title (planner, seed, time, ...); plain text.
  std::string description;
  // The sphere centres of every timestep are stored in the page (16-bit
  // fixed point, ~0.5 mm at a 16 m scene); a longer motion keeps every
  // k-th timestep (always the last one and the conflict's) so that at most
  // this many centre coordinates are stored (~2 bytes each in the page).
  // (Each link pose of a robot drawn with meshes counts as 12 coordinates.)
  std::size_t max_stored_coordinates = 12'000'000;
  // Draw the collision meshes of the models that have them (each file
  // stored once, its link's pose at every stored frame).
  bool meshes = true;
  // More triangles than this in all (~24 bytes each in the page, with their
  // vertices) and the page draws spheres only, saying so in its panel.
  std::size_t max_mesh_triangles = 400'000;
};

// The page's HTML. kInvalidArgument (naming the robot) on paths that do
// not fit the team (ValidatePathSet) or hold non-finite values; the
// loader's error, naming the robot, link and file, for a collision mesh
// that does not load.
absl::StatusOr<std::string> SolutionPageHtml(const std::shared_ptr<const Team>& team,
                                             const PathSet& paths,
                                             const SolutionPageOptions& options = {});

// SolutionPageHtml written to `file` (report_writer's errors: kDataLoss
// naming the path).
absl::Status WriteSolutionPage(const std::string& file, const std::shared_ptr<const Team>& team,
                               const PathSet& paths, const SolutionPageOptions& options = {});

}  // namespace vamrmp

#endif  // VAMRMP_VIEWER_SOLUTION_PAGE_H_
