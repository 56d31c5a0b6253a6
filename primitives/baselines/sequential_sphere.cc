#include "primitives/baselines/sequential_sphere.h"

#include <algorithm>
#include <vector>

#include "geometry/collision_scalar.h"
#include "geometry/overlap.h"
#include "primitives/baselines/sequential_scan.h"
#include "robots/scalar_kinematics.h"

namespace vamrmp {
namespace {

class SequentialSphereBackend final : public SequentialScanBackend {
 public:
  explicit SequentialSphereBackend(std::shared_ptr<const Team> team)
      : SequentialScanBackend(std::move(team)) {
    const std::size_t n = this->team().size();
    scratch_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const RobotModel& m = this->team().model(i);
      scratch_[i].spheres_B.resize(m.num_spheres());
      scratch_[i].groups_B.resize(m.num_groups());
      scratch_[i].spheres_W.resize(m.num_spheres());
      scratch_[i].groups_W.resize(m.num_groups());
      env_B_.push_back(this->team().environment_in_base(i).view());
    }
  }

  std::string name() const override { return "ss"; }

 private:
  struct Scratch {
    std::vector<Vector3> spheres_B, groups_B, spheres_W, groups_W;
    Sphere bound_W;  // contains every group bound
    const float* q = nullptr;  // the configuration of the current timestep
    bool ready = false;        // spheres_* hold q's spheres
  };

  // A sphere around all group bounds: centre of their bounding box, radius
  // to the farthest bound's surface, padded (like the SIMD lane bound) so
  // rounding cannot leave a bound outside it.
  static Sphere RobotBound(const RobotLayout& L, const std::vector<Vector3>& groups) {
    Vector3 lo = groups[0], hi = groups[0];
    for (const Vector3& g : groups) {
      lo = {std::min(lo.x, g.x), std::min(lo.y, g.y), std::min(lo.z, g.z)};
      hi = {std::max(hi.x, g.x), std::max(hi.y, g.y), std::max(hi.z, g.z)};
    }
    const Vector3 c = 0.5f * (lo + hi);
    float r = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      r = std::max(r, (groups[g] - c).Norm() + L.group_radius[g]);
    }
    return {c, r + 1e-4f};
  }

  // Forward kinematics is lazy: a robot's spheres are computed when a check
  // first needs them, as a sequential checker would.
  void SetState(std::size_t i, const float* q) override {
    scratch_[i].q = q;
    scratch_[i].ready = false;
  }
  const Scratch& Spheres(std::size_t i) {
    Scratch& s = scratch_[i];
    if (!s.ready) Fk(i, s.q);
    return s;
  }

  // Spheres of robot i at configuration q, in its base frame and the world.
  void Fk(std::size_t i, const float* q) {
    const RobotModel& m = team().model(i);
    Scratch& s = scratch_[i];
    RobotSpheresScalar(m, q, s.spheres_B.data(), s.groups_B.data());
    const Mount& mount = team().mount(i);
    mount.ToWorld(s.spheres_B.data(), s.spheres_B.size(), s.spheres_W.data());
    mount.ToWorld(s.groups_B.data(), s.groups_B.size(), s.groups_W.data());
    s.bound_W = RobotBound(team().model(i).layout(), s.groups_W);
    s.q = q;
    s.ready = true;
  }

  // Robot i (after Fk) against the environment and itself, sphere by sphere.
  bool EnvironmentOrSelf(std::size_t i) override {
    const RobotLayout& L = team().model(i).layout();
    const Scratch& s = Spheres(i);
    for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
      const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
      // Group bounding spheres first, as the SIMD kernels do: a fair scalar
      // checker culls too. Culling never changes the answer (every sphere
      // lies inside its group's bound).
      if (!SphereSphereOverlap({s.groups_B[a], L.group_radius[a]},
                               {s.groups_B[b], L.group_radius[b]})) {
        continue;
      }
      for (uint32_t x = L.group_begin[a]; x < L.group_begin[a + 1]; ++x) {
        for (uint32_t y = L.group_begin[b]; y < L.group_begin[b + 1]; ++y) {
          if (SphereSphereOverlap({s.spheres_B[x], L.sphere_radius[x]},
                                  {s.spheres_B[y], L.sphere_radius[y]})) {
            return true;
          }
        }
      }
    }
    if (env_B_[i].empty()) return false;
    for (std::size_t g = 0; g < L.num_groups; ++g) {
      if (!SphereOverlapsEnvironmentScalar({s.groups_B[g], L.group_radius[g]}, env_B_[i])) continue;
      for (uint32_t x = L.group_begin[g]; x < L.group_begin[g + 1]; ++x) {
        if (SphereOverlapsEnvironmentScalar({s.spheres_B[x], L.sphere_radius[x]}, env_B_[i])) {
          return true;
        }
      }
    }
    return false;
  }

  // Robots i < j (after Fk), every sphere pair, in the world frame.
  bool Pair(std::size_t i, std::size_t j) override {
    const RobotLayout& La = team().model(i).layout();
    const RobotLayout& Lb = team().model(j).layout();
    const Scratch& a = Spheres(i);
    const Scratch& b = Spheres(j);
    // Whole-robot bounds, then group bounds, then spheres.
    if (!SphereSphereOverlap(a.bound_W, b.bound_W)) return false;
    for (std::size_t ga = 0; ga < La.num_groups; ++ga) {
      const Sphere bound_a{a.groups_W[ga], La.group_radius[ga]};
      if (!SphereSphereOverlap(bound_a, b.bound_W)) continue;
      for (std::size_t gb = 0; gb < Lb.num_groups; ++gb) {
        if (!SphereSphereOverlap(bound_a, {b.groups_W[gb], Lb.group_radius[gb]})) continue;
        for (uint32_t x = La.group_begin[ga]; x < La.group_begin[ga + 1]; ++x) {
          const Sphere sa{a.spheres_W[x], La.sphere_radius[x]};
          for (uint32_t y = Lb.group_begin[gb]; y < Lb.group_begin[gb + 1]; ++y) {
            if (SphereSphereOverlap(sa, {b.spheres_W[y], Lb.sphere_radius[y]})) return true;
          }
        }
      }
    }
    return false;
  }

  std::vector<Scratch> scratch_;
  std::vector<EnvironmentView> env_B_;
};

}  // namespace

std::unique_ptr<ValidationBackend> MakeSequentialSphereBackend(std::shared_ptr<const Team> team) {
  return std::make_unique<SequentialSphereBackend>(std::move(team));
}

}  // namespace vamrmp
