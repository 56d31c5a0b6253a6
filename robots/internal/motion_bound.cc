#include "robots/internal/motion_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace vamrmp {
namespace robots_internal {
namespace {

// Rounds a bound computed in double up to the next float.
float Up(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) >= v ? f : std::nextafter(f, HUGE_VALF);
}

bool Moves(const LinkInfo& l) {
  return l.dof >= 0 && l.joint_type != JointType::kFixed;
}

// The largest |joint value| of link l's joint over the joint bounds.
double MaxAbsValue(const RobotDescription& d, const LinkInfo& l) {
  if (l.dof < 0) return std::abs(l.fixed_value);
  const double lo = d.lower[l.dof] * l.multiplier + l.offset;
  const double hi = d.upper[l.dof] * l.multiplier + l.offset;
  return std::max(std::abs(lo), std::abs(hi));
}

// An upper bound on the distance from link l's parent frame origin to l's
// frame origin, in every configuration.
double OriginStep(const RobotDescription& d, const LinkInfo& l) {
  const double* p = l.X_PJ.p;
  double step = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (l.joint_type == JointType::kPrismatic) step += MaxAbsValue(d, l);
  return step;
}

// Adds to coef (per dof) the bound for point p of link `link` (in its
// frame), over the moving joints from `link` up to (not including) `stop`
// (-1: up to the base). Until the first moving joint the point is carried
// exactly through the fixed joints, so that joint's lever arm is the
// point's distance to its axis; above it, the distance to each joint frame's
// origin is bounded by the triangle inequality.
void AddChain(const RobotDescription& d, int link, int stop, const Vector3& p_link,
              double* coef) {
  double p[3] = {p_link.x, p_link.y, p_link.z};  // in link m's frame while `exact`
  bool exact = true;
  double reach = 0;  // bound on the distance from link m's origin to the point
  for (int m = link; m != stop && m > 0; m = d.links[m].parent) {
    const LinkInfo& l = d.links[m];
    if (exact) reach = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (Moves(l)) {
      double arm = 1.0;  // a prismatic joint moves the point by the joint's travel
      if (l.joint_type != JointType::kPrismatic) {
        arm = reach;
        if (exact) {
          const double along = p[0] * l.axis[0] + p[1] * l.axis[1] + p[2] * l.axis[2];
          arm = std::sqrt(std::max(0.0, reach * reach - along * along));
        }
      }
      coef[l.dof] += std::abs(l.multiplier) * arm;
    }
    if (exact && l.joint_type == JointType::kFixed) {
      const std::array<double, 3> q = l.X_PJ * std::array<double, 3>{p[0], p[1], p[2]};
      p[0] = q[0], p[1] = q[1], p[2] = q[2];
    } else {
      exact = false;
      reach += OriginStep(d, l);
    }
  }
}

bool IsAncestorOrSelf(const RobotDescription& d, int a, int link) {
  for (int m = link; m >= 0; m = d.links[m].parent) {
    if (m == a) return true;
  }
  return false;
}

int CommonAncestor(const RobotDescription& d, int a, int b) {
  for (int m = a; m >= 0; m = d.links[m].parent) {
    if (IsAncestorOrSelf(d, m, b)) return m;
  }
  return -1;
}

// Per dof, the largest coefficient over group g's spheres, for the joints
// from its link up to (not including) `stop`.
std::vector<double> GroupCoefficients(const RobotDescription& d, const SphereGroup& g, int stop) {
  const std::size_t dof = d.dof();
  std::vector<double> best(dof, 0.0), one(dof);
  for (uint32_t s = g.begin; s < g.end; ++s) {
    std::fill(one.begin(), one.end(), 0.0);
    AddChain(d, d.spheres[s].frame, stop, d.spheres[s].p_F, one.data());
    for (std::size_t j = 0; j < dof; ++j) best[j] = std::max(best[j], one[j]);
  }
  return best;
}

}  // namespace

MotionBoundCoefficients ComputeMotionBounds(const RobotDescription& d) {
  const std::size_t dof = d.dof();
  MotionBoundCoefficients c;
  c.group.assign(d.groups.size() * dof, 0.0f);
  c.pair.assign(d.self_collision_pairs.size() * dof, 0.0f);
  if (d.kind != RobotKind::kArm) {
    // The centre is q (z = 0 for a mobile sphere): it moves by |dq| <= sum |dq_j|.
    std::fill(c.group.begin(), c.group.end(), 1.0f);
    std::fill(c.pair.begin(), c.pair.end(), 2.0f);
    return c;
  }
  for (std::size_t g = 0; g < d.groups.size(); ++g) {
    const std::vector<double> coef = GroupCoefficients(d, d.groups[g], -1);
    for (std::size_t j = 0; j < dof; ++j) c.group[g * dof + j] = Up(coef[j]);
  }
  for (std::size_t p = 0; p < d.self_collision_pairs.size(); ++p) {
    const SphereGroup& ga = d.groups[d.self_collision_pairs[p].first];
    const SphereGroup& gb = d.groups[d.self_collision_pairs[p].second];
    const int stop = CommonAncestor(d, ga.frame, gb.frame);
    const std::vector<double> a = GroupCoefficients(d, ga, stop);
    const std::vector<double> b = GroupCoefficients(d, gb, stop);
    for (std::size_t j = 0; j < dof; ++j) c.pair[p * dof + j] = Up(a[j] + b[j]);
  }
  return c;
}

}  // namespace robots_internal
}  // namespace vamrmp
