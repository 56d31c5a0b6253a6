// The motion bounds of robots/internal/motion_bound.h against the model's
// own double-precision FK (RobotModel::LinkPoses): on random straight
// motions of every model we ship, no sphere moves farther than its group's
// bound and the spheres of a self pair move relative to each other (in the
// frame of the link that carries both, so also in distance) by no more than
// the pair's bound; and the bounds are not vacuous (some motion comes
// within a small factor of each).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "robots/internal/test_models.h"
#include "robots/robot_model.h"

namespace vamrmp {
namespace {

using Point = std::array<double, 3>;

// Sphere centres in the base frame, and the link poses.
std::vector<Point> SphereCentres(const RobotModel& m, const std::vector<float>& q,
                                 std::vector<LinkPose>* poses) {
  *poses = m.LinkPoses(q);
  std::vector<Point> c;
  for (const LinkSphere& s : m.description().spheres) {
    c.push_back((*poses)[s.frame] * Point{s.p_F.x, s.p_F.y, s.p_F.z});
  }
  return c;
}

// a - b in the frame of pose X (base-frame points).
Point DifferenceIn(const LinkPose& X, const Point& a, const Point& b) {
  const Point v = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  Point r;
  for (int i = 0; i < 3; ++i) r[i] = X.R[0][i] * v[0] + X.R[1][i] * v[1] + X.R[2][i] * v[2];
  return r;
}

// The lowest link that carries both a and b (0, the base, for point robots).
int CommonAncestor(const RobotDescription& d, int a, int b) {
  if (d.links.empty()) return 0;
  std::vector<bool> above_a(d.links.size(), false);
  for (int m = a; m >= 0; m = d.links[m].parent) above_a[m] = true;
  int m = b;
  while (!above_a[m]) m = d.links[m].parent;
  return m;
}

double Distance(const Point& a, const Point& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

void CheckModel(const RobotModel& m) {
  SCOPED_TRACE(m.name());
  const RobotLayout& L = m.layout();
  const RobotDescription& d = m.description();
  const std::size_t dof = m.dof();
  ASSERT_NE(L.group_motion, nullptr);
  if (L.num_self_pairs > 0) {
    ASSERT_NE(L.pair_motion, nullptr);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // The largest ratio of a displacement to its bound, per group and pair.
  std::vector<double> group_ratio(L.num_groups, 0.0), pair_ratio(L.num_self_pairs, 0.0);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<float> qa(dof), qb(dof);
    const double length = std::pow(10.0, -3.0 + 3.0 * u(rng));  // 1e-3 .. 1 of the range
    for (std::size_t j = 0; j < dof; ++j) {
      const double lo = d.lower[j], hi = d.upper[j];
      qa[j] = static_cast<float>(lo + (hi - lo) * u(rng));
      const double step = (hi - lo) * length * (2.0 * u(rng) - 1.0);
      qb[j] = static_cast<float>(std::clamp(qa[j] + step, lo, hi));
    }
    std::vector<LinkPose> pa, pb;
    const std::vector<Point> ca = SphereCentres(m, qa, &pa), cb = SphereCentres(m, qb, &pb);
    for (std::size_t g = 0; g < L.num_groups; ++g) {
      double bound = 0;
      for (std::size_t j = 0; j < dof; ++j) {
        bound += L.group_motion[g * dof + j] * std::abs(double(qb[j]) - qa[j]);
      }
      for (uint32_t s = L.group_begin[g]; s < L.group_begin[g + 1]; ++s) {
        const double moved = Distance(ca[s], cb[s]);
        ASSERT_LE(moved, bound * (1 + 1e-9) + 1e-9) << "group " << g << " sphere " << s;
        if (bound > 0) group_ratio[g] = std::max(group_ratio[g], moved / bound);
      }
    }
    for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
      double bound = 0;
      for (std::size_t j = 0; j < dof; ++j) {
        bound += L.pair_motion[p * dof + j] * std::abs(double(qb[j]) - qa[j]);
      }
      const uint32_t ga = L.self_pairs[2 * p], gb = L.self_pairs[2 * p + 1];
      const int c = CommonAncestor(d, d.groups[ga].frame, d.groups[gb].frame);
      for (uint32_t s = L.group_begin[ga]; s < L.group_begin[ga + 1]; ++s) {
        for (uint32_t t = L.group_begin[gb]; t < L.group_begin[gb + 1]; ++t) {
          // The vector between them in the frame of the link that carries
          // both (the joints above it turn it, which changes no distance),
          // and so their distance.
          const double moved = Distance(DifferenceIn(pa[c], ca[s], ca[t]),
                                        DifferenceIn(pb[c], cb[s], cb[t]));
          ASSERT_LE(moved, bound * (1 + 1e-9) + 1e-9) << "pair " << p;
          const double distance_change =
              std::abs(Distance(ca[s], ca[t]) - Distance(cb[s], cb[t]));
          ASSERT_LE(distance_change, bound * (1 + 1e-9) + 1e-9) << "pair " << p;
          if (bound > 0) pair_ratio[p] = std::max(pair_ratio[p], moved / bound);
        }
      }
    }
  }
  // Not vacuous: a bound far above every displacement would certify
  // nothing. (The bound takes each joint's worst lever arm, so random
  // motions reach a fraction of it.)
  for (std::size_t g = 0; g < L.num_groups; ++g) {
    double sum = 0;
    for (std::size_t j = 0; j < dof; ++j) sum += L.group_motion[g * dof + j];
    if (sum > 0) {
      EXPECT_GT(group_ratio[g], 0.15) << "group " << g;
    }
  }
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    EXPECT_GT(pair_ratio[p], 0.1) << "pair " << p;
  }
}

TEST(MotionBoundTest, ArmsSpheresMoveNoFartherThanTheBound) {
  for (const RobotModel& m : test_models::Arms()) CheckModel(m);
}

TEST(MotionBoundTest, PointRobotsMoveByTheirCoordinates) {
  for (const RobotModel& m : test_models::PointRobots()) CheckModel(m);
}

// A group on the base link (or fixed to it) never moves: its bound is 0.
TEST(MotionBoundTest, PandaBaseGroupHasZeroBound) {
  const RobotModel m = PandaModel();
  const RobotLayout& L = m.layout();
  const RobotDescription& d = m.description();
  bool found = false;
  for (std::size_t g = 0; g < L.num_groups; ++g) {
    if (d.groups[g].frame != 0) continue;
    found = true;
    for (std::size_t j = 0; j < m.dof(); ++j) EXPECT_EQ(L.group_motion[g * m.dof() + j], 0.0f);
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace vamrmp
