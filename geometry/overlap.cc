#include "geometry/overlap.h"

#include "geometry/overlap_internal.h"

namespace vamrmp {

namespace oi = overlap_internal;

bool SphereSphereOverlap(const Sphere& a, const Sphere& b) {
  return oi::SphereSphere(a.center.x, a.center.y, a.center.z, a.radius, b.center.x, b.center.y,
                          b.center.z, b.radius);
}

bool SphereCapsuleOverlap(const Sphere& s, const Capsule& c) {
  return oi::SphereCapsule(s.center.x, s.center.y, s.center.z, s.radius, oi::Prepare(c));
}

bool SphereCylinderOverlap(const Sphere& s, const Cylinder& c) {
  return oi::SphereCylinder(s.center.x, s.center.y, s.center.z, s.radius, oi::Prepare(c));
}

bool SphereCuboidOverlap(const Sphere& s, const Cuboid& c) {
  return oi::SphereCuboid(s.center.x, s.center.y, s.center.z, s.radius, c);
}

}  // namespace vamrmp
