#include "robots/reference.h"

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "geometry/collision_scalar.h"
#include "geometry/overlap.h"
#include "geometry/shapes.h"
#include "simd/width.h"

namespace vamrmp {
namespace reference {
namespace {
constexpr std::size_t kW = kBatchWidth;

float Fma(bool fused, float a, float b, float c) { return fused ? std::fma(a, b, c) : a * b + c; }
}  // namespace

void SpheresToWorld(const RobotModel& model, const Mount& mount, const SphereBatch& in, bool fused,
                    SphereBatch* out) {
  const Rotation3& R = mount.X_WB().rotation();
  const Vector3& t = mount.X_WB().translation();
  const RobotLayout& L = model.layout();
  const SphereBatchView v = out->view();
  auto transform = [&](const float* x, const float* y, const float* z, std::size_t n, float* ox,
                       float* oy, float* oz) {
    for (std::size_t i = 0; i < n * kW; ++i) {
      const float px = x[i], py = y[i], pz = z[i];
      const float tt[3] = {t.x, t.y, t.z};
      float o[3];
      for (int k = 0; k < 3; ++k) {
        o[k] =
            Fma(fused, R.r[k][0], px, Fma(fused, R.r[k][1], py, Fma(fused, R.r[k][2], pz, tt[k])));
      }
      ox[i] = o[0];
      oy[i] = o[1];
      oz[i] = o[2];
    }
  };
  transform(in.x(), in.y(), in.z(), L.num_spheres, v.x, v.y, v.z);
  transform(in.gx(), in.gy(), in.gz(), L.num_groups, v.gx, v.gy, v.gz);
  // Lane bound: the operations of LaneBoundKernel (kinematics-inl.h).
  constexpr float kLaneBoundPad = 1e-4f;
  for (std::size_t lane = 0; lane < kW; ++lane) {
    float lo[3], hi[3];
    for (std::size_t g = 0; g < L.num_groups; ++g) {
      const float r = L.group_radius[g];
      const float p[3] = {v.gx[g * kW + lane], v.gy[g * kW + lane], v.gz[g * kW + lane]};
      for (int k = 0; k < 3; ++k) {
        const float a = p[k] - r, b = p[k] + r;
        lo[k] = g == 0 ? a : (a < lo[k] ? a : lo[k]);
        hi[k] = g == 0 ? b : (b > hi[k] ? b : hi[k]);
      }
    }
    float c[3];
    for (int k = 0; k < 3; ++k) c[k] = 0.5f * (lo[k] + hi[k]);
    float rad = 0.0f;
    for (std::size_t g = 0; g < L.num_groups; ++g) {
      const float dx = v.gx[g * kW + lane] - c[0];
      const float dy = v.gy[g * kW + lane] - c[1];
      const float dz = v.gz[g * kW + lane] - c[2];
      const float e = std::sqrt((dx * dx + dy * dy) + dz * dz) + L.group_radius[g];
      rad = e > rad ? e : rad;
    }
    v.bx[lane] = c[0];
    v.by[lane] = c[1];
    v.bz[lane] = c[2];
    v.br[lane] = rad + kLaneBoundPad;
  }
}

namespace {
SphereSetLanes Group(const RobotModel& m, const SphereBatch& s, std::size_t g) {
  const RobotLayout& L = m.layout();
  return s.Spheres(L, L.group_begin[g], L.group_begin[g + 1]);
}
Sphere LaneSphere(const RobotModel& m, const SphereBatch& s, std::size_t i, std::size_t lane) {
  return {s.sphere(i, lane), m.layout().sphere_radius[i]};
}
Sphere LaneGroup(const RobotModel& m, const SphereBatch& s, std::size_t g, std::size_t lane) {
  return {s.group(g, lane), m.layout().group_radius[g]};
}
// A cull test only: plain float arithmetic, the margins absorb rounding.
bool BoundsApart(const Vector3& a, float ra, const Vector3& b, float rb) {
  const float rr = ra + rb;
  return (a - b).SquaredNorm() > rr * rr;
}
}  // namespace

uint32_t SelfCollisionBruteForce(const RobotModel& model, const SphereBatch& spheres) {
  uint32_t bits = 0;
  for (const auto& [a, b] : model.description().self_collision_pairs) {
    bits |= SphereSetsOverlapBitsScalar(Group(model, spheres, a), Group(model, spheres, b));
  }
  return bits;
}

uint32_t EnvironmentCollisionBruteForce(const RobotModel& model, const SphereBatch& spheres_B,
                                        const EnvironmentView& env_B) {
  return SphereSetVsEnvironmentBitsScalar(spheres_B.Spheres(model.layout(), 0, model.num_spheres()),
                                          env_B);
}

uint32_t RobotRobotCollisionBruteForce(const RobotModel& model_a, const SphereBatch& a_W,
                                       const RobotModel& model_b, const SphereBatch& b_W) {
  return SphereSetsOverlapBitsScalar(a_W.Spheres(model_a.layout(), 0, model_a.num_spheres()),
                                     b_W.Spheres(model_b.layout(), 0, model_b.num_spheres()));
}

uint32_t SelfCollision(const RobotModel& model, const SphereBatch& s) {
  const RobotDescription& d = model.description();
  uint32_t bits = 0;
  for (std::size_t lane = 0; lane < kW; ++lane) {
    bool hit = false;
    for (const auto& [a, b] : d.self_collision_pairs) {
      if (BoundsApart(s.group(a, lane), d.groups[a].radius, s.group(b, lane), d.groups[b].radius)) {
        continue;
      }
      for (uint32_t i = d.groups[a].begin; i < d.groups[a].end && !hit; ++i) {
        for (uint32_t j = d.groups[b].begin; j < d.groups[b].end && !hit; ++j) {
          hit = SphereSphereOverlap(LaneSphere(model, s, i, lane), LaneSphere(model, s, j, lane));
        }
      }
      if (hit) break;
    }
    bits |= uint32_t{hit} << lane;
  }
  return bits;
}

uint32_t EnvironmentCollision(const RobotModel& model, const SphereBatch& s,
                              const EnvironmentView& env) {
  const RobotDescription& d = model.description();
  uint32_t bits = 0;
  if (env.empty()) return 0;
  for (std::size_t lane = 0; lane < kW; ++lane) {
    bool hit = false;
    for (std::size_t g = 0; g < d.groups.size() && !hit; ++g) {
      if (!SphereOverlapsEnvironmentScalar(LaneGroup(model, s, g, lane), env)) continue;
      for (uint32_t i = d.groups[g].begin; i < d.groups[g].end && !hit; ++i) {
        hit = SphereOverlapsEnvironmentScalar(LaneSphere(model, s, i, lane), env);
      }
    }
    bits |= uint32_t{hit} << lane;
  }
  return bits;
}

uint32_t RobotRobotCollision(const RobotModel& ma, const SphereBatch& a, const RobotModel& mb,
                             const SphereBatch& b) {
  const RobotDescription &da = ma.description(), &db = mb.description();
  uint32_t bits = 0;
  for (std::size_t lane = 0; lane < kW; ++lane) {
    const Vector3 ca{a.bx()[lane], a.by()[lane], a.bz()[lane]};
    const Vector3 cb{b.bx()[lane], b.by()[lane], b.bz()[lane]};
    const float rb = b.br()[lane];
    if (BoundsApart(ca, a.br()[lane], cb, rb)) continue;
    bool hit = false;
    for (std::size_t ga = 0; ga < da.groups.size() && !hit; ++ga) {
      const Vector3 pa = a.group(ga, lane);
      if (BoundsApart(pa, da.groups[ga].radius, cb, rb)) continue;
      for (std::size_t gb = 0; gb < db.groups.size() && !hit; ++gb) {
        if (BoundsApart(pa, da.groups[ga].radius, b.group(gb, lane), db.groups[gb].radius)) {
          continue;
        }
        for (uint32_t i = da.groups[ga].begin; i < da.groups[ga].end && !hit; ++i) {
          for (uint32_t j = db.groups[gb].begin; j < db.groups[gb].end && !hit; ++j) {
            hit = SphereSphereOverlap(LaneSphere(ma, a, i, lane), LaneSphere(mb, b, j, lane));
          }
        }
      }
    }
    bits |= uint32_t{hit} << lane;
  }
  return bits;
}

}  // namespace reference
}  // namespace vamrmp
