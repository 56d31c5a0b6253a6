// The scalar reference of every kernel in collision-inl.h / collision.h: one
// lane and one obstacle at a time, with the same float operations, so the
// results are equal bit for bit. Also the building block of the sequential
// sphere ("SS") baseline.
//
//   uint32_t ref = SphereLanesVsEnvironmentBitsScalar(x, y, z, r, env.view());
//   bool hit = SphereOverlapsEnvironmentScalar({{0, 0, 1}, 0.05f}, env.view());
//
// Same preconditions and conventions as collision.h.
#ifndef VAMRMP_GEOMETRY_COLLISION_SCALAR_H_
#define VAMRMP_GEOMETRY_COLLISION_SCALAR_H_

#include <cstddef>
#include <cstdint>

#include "geometry/environment_view.h"
#include "geometry/shapes.h"
#include "geometry/sphere_set.h"

namespace vamrmp {

// One sphere against each obstacle type, and against all of them.
bool SphereOverlapsSpheresScalar(const Sphere& s, const SphereObstacles& o);
bool SphereOverlapsCapsulesScalar(const Sphere& s, const CapsuleObstacles& o);
bool SphereOverlapsCylindersScalar(const Sphere& s, const CylinderObstacles& o);
bool SphereOverlapsCuboidsScalar(const Sphere& s, const CuboidObstacles& o);
bool SphereOverlapsEnvironmentScalar(const Sphere& s, const EnvironmentView& env);

// kBatchWidth lanes, as the functions of collision.h without "Scalar".
uint32_t SphereLanesVsEnvironmentBitsScalar(const float* x, const float* y, const float* z,
                                            float radius, const EnvironmentView& env);
uint32_t SphereLanesVsSpheresBitsScalar(const float* x, const float* y, const float* z,
                                        float radius, const EnvironmentView& env);
uint32_t SphereLanesVsCapsulesBitsScalar(const float* x, const float* y, const float* z,
                                         float radius, const EnvironmentView& env);
uint32_t SphereLanesVsCylindersBitsScalar(const float* x, const float* y, const float* z,
                                          float radius, const EnvironmentView& env);
uint32_t SphereLanesVsCuboidsBitsScalar(const float* x, const float* y, const float* z,
                                        float radius, const EnvironmentView& env);
uint32_t SphereSetVsEnvironmentBitsScalar(const SphereSetLanes& set, const EnvironmentView& env);
uint32_t SphereSetsOverlapBitsScalar(const SphereSetLanes& a, const SphereSetLanes& b);

}  // namespace vamrmp

#endif  // VAMRMP_GEOMETRY_COLLISION_SCALAR_H_
