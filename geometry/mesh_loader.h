// Reads a triangle mesh from a file (STL, OBJ, DAE and the other formats
// Assimp knows), as URDF collision geometry references it.
//
//   absl::StatusOr<TriangleMesh> link3 = LoadMesh("meshes/collision/link3.stl");
//   if (!link3.ok()) return link3.status();  // names the file and the reason
//   absl::StatusOr<TriangleMesh> scaled = LoadMesh("wheel.dae", {0.001, 0.001, 0.001});
//
// What comes back: every triangle of every mesh in the file, in the file's
// coordinates (the node transforms of a scene format applied, times
// `scale` per axis, as URDF's <mesh scale>), in one TriangleMesh. Vertices
// with exactly equal coordinates are merged (STL repeats each corner once per
// triangle), so a closed surface comes back closed; triangles that merging
// leaves with a repeated corner have no area and are dropped. Points and
// lines in the file are ignored; polygons are split into triangles.
// Nothing else is changed: no smoothing, no epsilon welding, no unit guess.
//
// DAE: Assimp would rotate a Z-up Collada file into Y-up; URDF meshes live
// in their link's frame as written, Z up, so the up-axis rotation is not
// applied (as ROS tools read them). The file's <unit meter> scale is.
//
// Errors (each message names the file): kInvalidArgument for an empty path,
// a scale that is zero or not finite, a file Assimp cannot parse (with its
// reason), a file with no triangle, a vertex that is not finite; kNotFound
// for a file that does not exist or is not a regular file.
//
// Thread-safe: each call uses its own importer.
#ifndef VAMRMP_GEOMETRY_MESH_LOADER_H_
#define VAMRMP_GEOMETRY_MESH_LOADER_H_

#include <string>

#include "absl/status/statusor.h"
#include "geometry/triangle_mesh.h"

namespace vamrmp {

absl::StatusOr<TriangleMesh> LoadMesh(const std::string& path, const Point3d& scale = {1, 1, 1});

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_MESH_LOADER_H_
