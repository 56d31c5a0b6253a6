#include "geometry/environment.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "absl/strings/str_cat.h"
#include "geometry/overlap.h"
#include "geometry/overlap_internal.h"

namespace vamrmp {
namespace {

[[noreturn]] void Die(const std::string& what) {
  std::fprintf(stderr, "vamrmp::Environment: %s\n", what.c_str());
  std::abort();
}

bool SameBits(const Pose& a, const Pose& b) { return std::memcmp(&a, &b, sizeof(Pose)) == 0; }

}  // namespace

void Environment::BoxArrays::Push(const float m[3], const float e[3]) {
  for (int k = 0; k < 3; ++k) {
    const float w = e[k] + kObstacleBoxMargin;
    lo[k].push_back(m[k] - w);
    hi[k].push_back(m[k] + w);
  }
}

ObstacleBoxes Environment::BoxArrays::view() const {
  return {{lo[0].data(), lo[1].data(), lo[2].data()}, {hi[0].data(), hi[1].data(), hi[2].data()}};
}

absl::Status Environment::AddSphere(const Sphere& sphere) {
  if (absl::Status s = Validate(sphere); !s.ok()) return s;
  PushSphere(sphere);
  return absl::OkStatus();
}

absl::Status Environment::AddCapsule(const Capsule& capsule) {
  if (absl::Status s = Validate(capsule); !s.ok()) return s;
  PushCapsule(capsule);
  return absl::OkStatus();
}

absl::Status Environment::AddCylinder(const Cylinder& cylinder) {
  if (absl::Status s = Validate(cylinder); !s.ok()) return s;
  PushCylinder(cylinder);
  return absl::OkStatus();
}

absl::Status Environment::AddCuboid(const Cuboid& cuboid) {
  if (absl::Status s = Validate(cuboid); !s.ok()) return s;
  PushCuboid(cuboid);
  return absl::OkStatus();
}

void Environment::PushSphere(const Sphere& s) {
  spheres_.push_back(s);
  sphere_soa_.cx.push_back(s.center.x);
  sphere_soa_.cy.push_back(s.center.y);
  sphere_soa_.cz.push_back(s.center.z);
  sphere_soa_.radius.push_back(s.radius);
  const float m[3] = {s.center.x, s.center.y, s.center.z};
  const float e[3] = {s.radius, s.radius, s.radius};
  sphere_soa_.box.Push(m, e);
}

void Environment::PushCapsule(const Capsule& c) {
  const overlap_internal::PreparedCapsule p = overlap_internal::Prepare(c);
  capsules_.push_back(c);
  CapsuleArrays& a = capsule_soa_;
  a.p0x.push_back(p.p0.x);
  a.p0y.push_back(p.p0.y);
  a.p0z.push_back(p.p0.z);
  a.dx.push_back(p.d.x);
  a.dy.push_back(p.d.y);
  a.dz.push_back(p.d.z);
  a.inv_length2.push_back(p.inv_length2);
  a.radius.push_back(p.radius);
  // The segment's box grown by the radius.
  const float d[3] = {p.d.x, p.d.y, p.d.z};
  const float p0[3] = {p.p0.x, p.p0.y, p.p0.z};
  float m[3], e[3];
  for (int k = 0; k < 3; ++k) {
    m[k] = p0[k] + 0.5f * d[k];
    e[k] = 0.5f * std::abs(d[k]) + p.radius;
  }
  a.box.Push(m, e);
}

void Environment::PushCylinder(const Cylinder& c) {
  const overlap_internal::PreparedCylinder p = overlap_internal::Prepare(c);
  cylinders_.push_back(c);
  CylinderArrays& a = cylinder_soa_;
  a.cx.push_back(p.center.x);
  a.cy.push_back(p.center.y);
  a.cz.push_back(p.center.z);
  a.ux.push_back(p.axis.x);
  a.uy.push_back(p.axis.y);
  a.uz.push_back(p.axis.z);
  a.half_length.push_back(p.half_length);
  a.radius.push_back(p.radius);
  const float u[3] = {p.axis.x, p.axis.y, p.axis.z};
  uint8_t axis = kNoAlignedAxis;
  for (uint8_t k = 0; k < 3; ++k) {
    if ((u[k] == 1 || u[k] == -1) && u[(k + 1) % 3] == 0 && u[(k + 2) % 3] == 0) axis = k;
  }
  a.axis.push_back(axis);
  // Along axis k the caps reach half_length |u_k| and the rim r sqrt(1 -
  // u_k^2) <= r (no root needed).
  const float m[3] = {p.center.x, p.center.y, p.center.z};
  float e[3];
  for (int k = 0; k < 3; ++k) e[k] = p.half_length * std::abs(u[k]) + p.radius;
  a.box.Push(m, e);
}

void Environment::PushCuboid(const Cuboid& c) {
  cuboids_.push_back(c);
  CuboidArrays& a = cuboid_soa_;
  const Rotation3& R = c.X_WC.rotation();
  const Vector3& t = c.X_WC.translation();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a.rot[3 * i + j].push_back(R.r[i][j]);
  }
  a.tx.push_back(t.x);
  a.ty.push_back(t.y);
  a.tz.push_back(t.z);
  a.hx.push_back(c.half_extents.x);
  a.hy.push_back(c.half_extents.y);
  a.hz.push_back(c.half_extents.z);
  a.upright.push_back(R.r[0][2] == 0 && R.r[1][2] == 0 && R.r[2][0] == 0 && R.r[2][1] == 0 &&
                      R.r[2][2] == 1);
  // Along axis k of this frame: sum_j |R_kj| h_j.
  const float m[3] = {t.x, t.y, t.z};
  const float h[3] = {c.half_extents.x, c.half_extents.y, c.half_extents.z};
  float e[3];
  for (int k = 0; k < 3; ++k) {
    e[k] = 0.0f;
    for (int j = 0; j < 3; ++j) e[k] += std::abs(R.r[k][j]) * h[j];
  }
  a.box.Push(m, e);
}

absl::StatusOr<Environment> Environment::TryInFrame(const Pose& X_FW) const {
  if (absl::Status s = ValidateRigidPose(X_FW, "InFrame X_FW"); !s.ok()) return s;
  Environment out;
  for (const Sphere& s : spheres_) {
    if (absl::Status st = out.AddSphere({X_FW * s.center, s.radius}); !st.ok()) return st;
  }
  for (const Capsule& c : capsules_) {
    if (absl::Status st = out.AddCapsule({X_FW * c.p0, X_FW * c.p1, c.radius}); !st.ok()) {
      return st;
    }
  }
  for (const Cylinder& c : cylinders_) {
    // Re-validated: a rigid map keeps the length, but a cylinder of length
    // ~1e-19 could round to zero far from the origin.
    if (absl::Status st = out.AddCylinder({X_FW * c.p0, X_FW * c.p1, c.radius}); !st.ok()) {
      return st;
    }
  }
  for (const Cuboid& c : cuboids_) {
    if (absl::Status st = out.AddCuboid({X_FW * c.X_WC, c.half_extents}); !st.ok()) return st;
  }
  return out;
}

Environment Environment::InFrame(const Pose& X_FW) const {
  absl::StatusOr<Environment> env = TryInFrame(X_FW);
  if (!env.ok()) Die(absl::StrCat("InFrame: ", env.status().message()));
  return *std::move(env);
}

Environment Environment::Near(const Sphere& region) const {
  if (absl::Status s = Validate(region); !s.ok()) Die(absl::StrCat("Near: ", s.message()));
  // The kernels' own scalar tests (overlap.h) against the region grown by
  // the margin, which covers their float rounding. Obstacles already in
  // this environment are valid: Push, not Add.
  const Sphere grown{region.center, region.radius + kNearMargin};
  Environment out;
  for (const Sphere& s : spheres_) {
    if (Overlap(grown, s)) out.PushSphere(s);
  }
  for (const Capsule& c : capsules_) {
    if (Overlap(grown, c)) out.PushCapsule(c);
  }
  for (const Cylinder& c : cylinders_) {
    if (Overlap(grown, c)) out.PushCylinder(c);
  }
  for (const Cuboid& c : cuboids_) {
    if (Overlap(grown, c)) out.PushCuboid(c);
  }
  return out;
}

EnvironmentView Environment::view() const {
  EnvironmentView v;
  const SphereArrays& s = sphere_soa_;
  v.spheres = {s.cx.data(), s.cy.data(), s.cz.data(), s.radius.data(), spheres_.size(),
               s.box.view()};
  const CapsuleArrays& c = capsule_soa_;
  v.capsules = {c.p0x.data(), c.p0y.data(),         c.p0z.data(),    c.dx.data(),     c.dy.data(),
                c.dz.data(),  c.inv_length2.data(), c.radius.data(), capsules_.size(),
                c.box.view()};
  const CylinderArrays& y = cylinder_soa_;
  v.cylinders = {y.cx.data(), y.cy.data(),          y.cz.data(),     y.ux.data(),      y.uy.data(),
                 y.uz.data(), y.half_length.data(), y.radius.data(), cylinders_.size(),
                 y.box.view(), y.axis.data()};
  const CuboidArrays& b = cuboid_soa_;
  for (int k = 0; k < 9; ++k) v.cuboids.rot[k] = b.rot[k].data();
  v.cuboids.tx = b.tx.data();
  v.cuboids.ty = b.ty.data();
  v.cuboids.tz = b.tz.data();
  v.cuboids.hx = b.hx.data();
  v.cuboids.hy = b.hy.data();
  v.cuboids.hz = b.hz.data();
  v.cuboids.count = cuboids_.size();
  v.cuboids.box = b.box.view();
  v.cuboids.upright = b.upright.data();
  return v;
}

const Environment& EnvironmentFrameCache::InFrame(const Pose& X_FW) {
  for (const auto& [pose, env] : frames_) {
    if (SameBits(pose, X_FW)) return env;
  }
  frames_.emplace_back(X_FW, world_.InFrame(X_FW));
  return frames_.back().second;
}

}  // namespace vamrmp
