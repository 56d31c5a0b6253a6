// kBatchWidth configurations of one set of spheres (e.g. a robot's collision
// spheres), structure of arrays, for the batched sphere-set tests.
//
//   float x[kSpheres * kBatchWidth], y[...], z[...], r[kSpheres];
//   x[s * kBatchWidth + lane] = ...;  // centre of sphere s in configuration `lane`
//   const SphereSetLanes set{x, y, z, r, kSpheres};
#ifndef VAMRMP_GEOMETRY_SPHERE_SET_H_
#define VAMRMP_GEOMETRY_SPHERE_SET_H_

#include <cstddef>

#include "simd/width.h"

namespace vamrmp {

// x[s * kBatchWidth + lane] (likewise y, z) is the centre of sphere s in
// configuration `lane`; r[s] is its radius, the same in every configuration.
// `count` spheres; the arrays need no particular alignment.
struct SphereSetLanes {
  const float* x;
  const float* y;
  const float* z;
  const float* r;
  std::size_t count;
};

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_SPHERE_SET_H_
