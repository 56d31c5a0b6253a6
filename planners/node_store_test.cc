#include "planners/node_store.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <limits>
#include <vector>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "hwy/targets.h"
#include "planners/random.h"
#include "planners/sampler.h"
#include "simd/every_target.h"

namespace vamrmp {
namespace {

// Coordinates on a coarse grid, so exact ties between nodes are common.
std::vector<float> GridPoint(Rng& rng, int dim) {
  std::vector<float> q(dim);
  for (float& x : q) x = 0.25f * static_cast<float>(rng.UniformInt(-4, 4));
  return q;
}

TEST(NodeStoreTest, NearestMatchesABruteForceScanWithTiesToTheLowestIndex) {
  Rng rng(11);
  int ties = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int dim = 1 + trial % 7;
    std::vector<std::vector<float>> nodes;
    NodeStore store(dim, 4);  // small reserve: growth beyond it is exercised
    const int n = 1 + trial * 3;
    for (int k = 0; k < n; ++k) {
      nodes.push_back(GridPoint(rng, dim));
      EXPECT_EQ(store.Add(nodes.back().data(), k - 1), k);
    }
    for (int query = 0; query < 20; ++query) {
      const std::vector<float> q = GridPoint(rng, dim);
      int best = -1, count_best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int k = 0; k < n; ++k) {
        double d = 0;  // exact on the grid, in double
        for (int j = 0; j < dim; ++j) d += double(nodes[k][j] - q[j]) * (nodes[k][j] - q[j]);
        if (d < best_d) {
          best_d = d;
          best = k;
          count_best = 1;
        } else if (d == best_d) {
          ++count_best;
        }
      }
      ties += count_best > 1;
      ASSERT_EQ(store.Nearest(q.data()), best) << "trial " << trial;
    }
  }
  EXPECT_GT(ties, 50);  // the tie rule was exercised
}

// The float scan the SIMD one must reproduce bit for bit: coordinate by
// coordinate, subtract, square, add; strictly smaller replaces.
int ScalarNearest(const std::vector<std::vector<float>>& nodes, const std::vector<float>& q) {
  int best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    float d = 0;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const float e = nodes[k][j] - q[j];
      d = j == 0 ? e * e : d + e * e;
    }
    if (k == 0 || d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

TEST(NodeStoreTest, NearestMatchesTheScalarFloatScanAtPlannerDimensionsAndLaneBoundaries) {
  ForEachSupportedTarget([](int64_t target) {
    Rng rng(5);
    int duplicates_won = 0;
    for (const int dim : {1, 3, 8, 17, 28, 32}) {
      for (const int n : {1, 2, 7, 15, 16, 17, 31, 33, 64, 100, 1000}) {
        std::vector<std::vector<float>> nodes;
        NodeStore store(dim, 8);
        for (int k = 0; k < n; ++k) {
          std::vector<float> q(dim);
          // Every fifth node repeats an earlier one: an exact tie the lower index must win.
          if (k % 5 == 4) {
            q = nodes[static_cast<std::size_t>(rng.UniformInt(0, k - 1))];
          } else {
            for (float& x : q) x = rng.Uniform(-3.0f, 3.0f);
          }
          nodes.push_back(q);
          store.Add(q.data(), -1);
        }
        for (int query = 0; query < 10; ++query) {
          std::vector<float> q(dim);
          // Half the queries sit on a repeated node, so the tie is the answer.
          if (query % 2 == 1 && n >= 5) {
            q = nodes[4 + 5 * static_cast<std::size_t>(rng.UniformInt(0, (n - 5) / 5))];
          } else {
            for (float& x : q) x = rng.Uniform(-3.0f, 3.0f);
          }
          const int expected = ScalarNearest(nodes, q);
          duplicates_won += query % 2 == 1 && n >= 5 && nodes[expected] == q;
          ASSERT_EQ(store.Nearest(q.data()), expected)
              << hwy::TargetName(target) << " dim " << dim << " n " << n;
        }
      }
    }
    EXPECT_GT(duplicates_won, 100);
  });
}

TEST(NodeStoreTest, NearestKMatchesASortedBruteForceScan) {
  Rng rng(21);
  std::vector<int> got;
  for (int trial = 0; trial < 40; ++trial) {
    const int dim = 1 + trial % 4;
    std::vector<std::vector<float>> nodes;
    NodeStore store(dim, 2);
    for (int k = 0; k < 1 + trial; ++k) {
      nodes.push_back(GridPoint(rng, dim));
      store.Add(nodes.back().data(), -1);
    }
    const std::vector<float> q = GridPoint(rng, dim);
    std::vector<std::pair<double, int>> ranked;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      double d = 0;
      for (int j = 0; j < dim; ++j) d += double(nodes[k][j] - q[j]) * (nodes[k][j] - q[j]);
      ranked.push_back({d, static_cast<int>(k)});
    }
    std::sort(ranked.begin(), ranked.end());  // by distance, then index
    for (const std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{100}}) {
      store.NearestK(q.data(), k, &got);
      ASSERT_EQ(got.size(), std::min(k, nodes.size()));
      for (std::size_t r = 0; r < got.size(); ++r) ASSERT_EQ(got[r], ranked[r].second) << trial;
    }
    EXPECT_EQ(got.empty() ? -1 : got[0], store.Nearest(q.data()));
  }
}

TEST(NodeStoreTest, KeepsCoordinatesParentsTimesAndRootPaths) {
  NodeStore store(2, 1);
  const float a[] = {1, 2}, b[] = {3, 4}, c[] = {5, 6};
  store.Add(a, -1, 0);
  store.Add(b, 0, 7);
  store.Add(c, 1, 9);
  float q[2];
  store.Get(2, q);
  EXPECT_EQ(q[0], 5);
  EXPECT_EQ(q[1], 6);
  EXPECT_EQ(store.coordinate(1, 1), 4);
  EXPECT_EQ(store.parent(2), 1);
  EXPECT_EQ(store.time(1), 7);
  EXPECT_EQ(store.RootPath(2), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(store.RootPath(0), (std::vector<int>{0}));
}

// The brute-force reference of NearestReachable, in double.
int ReachableReference(const std::vector<std::vector<float>>& q, const std::vector<int64_t>& t,
                       const std::vector<float>& x, int64_t tx, bool forward) {
  int best = -1;
  double best_s = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double dt = double(forward ? tx - t[i] : t[i] - tx);
    double d = 0;
    for (std::size_t j = 0; j < x.size(); ++j) d += double(q[i][j] - x[j]) * (q[i][j] - x[j]);
    if (dt <= 0 || 128.0 * 128.0 * d > dt * dt) continue;
    const double s = d + dt * dt / (128.0 * 128.0);
    if (s < best_s) {
      best_s = s;
      best = static_cast<int>(i);
    }
  }
  return best;
}

TEST(NodeStoreTest, NearestReachableOnlyConsidersEarlierOrLaterReachableNodes) {
  Rng rng(5);
  int none = 0, found = 0, closer_but_later = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int dim = 1 + trial % 3;
    std::vector<std::vector<float>> q;
    std::vector<int64_t> t;
    NodeStore store(dim, 8);
    for (int k = 0; k < 30; ++k) {
      // Coordinates on a 1/32 grid and times up to 400: distances and
      // scores are exact in float and double, so only the rule can differ.
      std::vector<float> x(dim);
      for (float& v : x) v = static_cast<float>(rng.UniformInt(-32, 32)) / 32.0f;
      q.push_back(x);
      t.push_back(rng.UniformInt(0, 400));
      store.Add(x.data(), -1, t.back());
    }
    for (int query = 0; query < 30; ++query) {
      std::vector<float> x(dim);
      for (float& v : x) v = static_cast<float>(rng.UniformInt(-32, 32)) / 32.0f;
      const int64_t tx = rng.UniformInt(0, 400);
      for (const bool forward : {true, false}) {
        const int expected = ReachableReference(q, t, x, tx, forward);
        const int got = store.NearestReachable(
            x.data(), tx, forward ? TimeDirection::kForward : TimeDirection::kBackward);
        ASSERT_EQ(got, expected) << trial << " " << query << " " << forward;
        if (got < 0) {
          ++none;
          continue;
        }
        ++found;
        EXPECT_TRUE(forward ? t[got] < tx : t[got] > tx);
        // The plain nearest may be a node on the wrong side of tx.
        closer_but_later += store.Nearest(x.data()) != got;
      }
    }
  }
  EXPECT_GT(none, 0);
  EXPECT_GT(found, 100);
  EXPECT_GT(closer_but_later, 0);
}

TEST(SteerTest, MatchesAnEigenReferenceAndStaysInBounds) {
  Rng rng(3);
  const ConfigurationSampler space({-1, -2, -3, -0.5f, -4}, {1, 2, 3, 0.5f, 4});
  int reached = 0, stepped = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<float> from(5), to(5), out(5);
    space.Sample(rng, from.data());
    space.Sample(rng, to.data());
    const double range = 0.1 + 5.0 * rng.Uniform01();
    double fraction = -1;
    const bool r = Steer(from.data(), to.data(), range, space, out.data(), &fraction);
    const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXf>(from.data(), 5).cast<double>();
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXf>(to.data(), 5).cast<double>();
    const double d = (b - a).norm();
    EXPECT_EQ(r, d <= range) << trial;
    if (r) {
      ++reached;
      EXPECT_EQ(fraction, 1.0);
      for (int j = 0; j < 5; ++j) EXPECT_EQ(out[j], to[j]);
      continue;
    }
    ++stepped;
    EXPECT_NEAR(fraction, range / d, 1e-12);
    const Eigen::VectorXd expected = a + (range / d) * (b - a);
    for (int j = 0; j < 5; ++j) {
      EXPECT_NEAR(out[j], expected[j], 1e-5) << trial;
      EXPECT_GE(out[j], space.lower()[j]);
      EXPECT_LE(out[j], space.upper()[j]);
    }
    EXPECT_NEAR((Eigen::Map<const Eigen::VectorXf>(out.data(), 5).cast<double>() - a).norm(),
                range, 1e-5);
  }
  EXPECT_GT(reached, 100);
  EXPECT_GT(stepped, 100);
}

TEST(SteerTest, ClampsRoundingAtTheBounds) {
  // Steering almost all the way to a target on the upper bound: the float
  // interpolation from + s (to - from) can round past the bound; the result
  // never does.
  const ConfigurationSampler space({-3, -3}, {3, 3});
  Rng rng(9);
  int raw_outside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const float from[] = {rng.Uniform(-3, 3), rng.Uniform(-3, 3)};
    const float to[] = {3.0f, rng.Uniform(-3, 3)};
    const double d = std::hypot(double(to[0]) - from[0], double(to[1]) - from[1]);
    const double range = d * (1 - 1e-7 * rng.Uniform01());
    float out[2];
    if (Steer(from, to, range, space, out)) continue;
    const float s = static_cast<float>(range / d);
    raw_outside += from[0] + s * (to[0] - from[0]) > 3.0f;
    ASSERT_LE(out[0], 3.0f);
    ASSERT_GE(out[1], -3.0f);
    ASSERT_LE(out[1], 3.0f);
  }
  EXPECT_GT(raw_outside, 0);  // the clamp was needed
}

TEST(SteerSpaceTimeTest, ObeysTheSpeedRuleAndScalesTimeWithTheDistance) {
  Rng rng(17);
  const ConfigurationSampler space({-2, -2, -2}, {2, 2, 2});
  int reached = 0, stepped = 0, refused = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    float q_near[3], q_s[3], q_new[3];
    space.Sample(rng, q_near);
    space.Sample(rng, q_s);
    const int64_t t_near = rng.UniformInt(0, 1000);
    const int64_t t_s = rng.UniformInt(0, 1000);
    const bool forward = trial % 2 == 0;
    const double range = 0.2 + 3.0 * rng.Uniform01();
    int64_t t_new = -1;
    bool r = false;
    const bool ok = SteerSpaceTime(q_near, t_near, q_s, t_s,
                                   forward ? TimeDirection::kForward : TimeDirection::kBackward,
                                   range, space, q_new, &t_new, &r);
    // The reference, in double.
    const int64_t span = forward ? t_s - t_near : t_near - t_s;
    double d = 0, step = 0;
    for (int j = 0; j < 3; ++j) d += (double(q_s[j]) - q_near[j]) * (double(q_s[j]) - q_near[j]);
    d = std::sqrt(d);
    if (span < 1) {
      EXPECT_FALSE(ok);
      ++refused;
      continue;
    }
    if (!ok) {
      ++refused;
      // Refused only when even the spatial step needs more time than the span.
      const double lambda = std::min(1.0, range / d);
      EXPECT_GT(std::max(std::ceil(lambda * span - 1e-9), std::ceil(128 * lambda * d - 1e-6)),
                double(span) - 1e-9);
      continue;
    }
    for (int j = 0; j < 3; ++j) step += (double(q_new[j]) - q_near[j]) * (double(q_new[j]) - q_near[j]);
    step = std::sqrt(step);
    const int64_t dt = forward ? t_new - t_near : t_near - t_new;
    EXPECT_GE(dt, 1);
    EXPECT_LE(dt, span);
    EXPECT_LE(std::ceil(128 * step - 1e-6), double(dt));  // the 1/128 rule
    EXPECT_LE(step, range + 1e-5);
    EXPECT_EQ(r, d <= range);
    if (r) {
      ++reached;
      EXPECT_EQ(t_new, t_s);
      for (int j = 0; j < 3; ++j) EXPECT_EQ(q_new[j], q_s[j]);
    } else {
      ++stepped;
      // Time in proportion to the distance covered, rounded up.
      EXPECT_GE(double(dt), std::ceil(range / d * span) - 1);
    }
  }
  EXPECT_GT(reached, 100);
  EXPECT_GT(stepped, 100);
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace vamrmp
