// The sphere pairs each self pair lists (robots/internal/self_pair_spheres.h)
// against brute force: no sphere pair that comes within the margin in a
// sampled configuration is left out, on every shipped arm and the test
// arms, with samples dense in the pair's own joints where the list was
// proved (so the near misses of the wrist are visited, not only random
// states); the self-collision kernel's masks equal the brute force's there;
// and the lists do prune where they should (the Panda's wrist).
#include "robots/internal/self_pair_spheres.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "gtest/gtest.h"
#include "robots/collision.h"
#include "robots/internal/test_models.h"
#include "robots/kinematics.h"
#include "robots/reference.h"
#include "robots/scalar_kinematics.h"
#include "robots/sphere_batch.h"
#include "simd/width.h"

namespace vamrmp {
namespace {

using robots_internal::kMaxSelfPairJoints;
using robots_internal::kSelfPairMargin;

// One of a layout's two lists of sphere pairs: the exact self check's, or
// the padded check's (pairs within `clearance` of touching).
struct PairList {
  const char* name;
  double clearance;
  const uint32_t* row_begin;
  const uint32_t* rows;
  const uint64_t* cols;
};
std::vector<PairList> Lists(const RobotLayout& L) {
  return {{"touching", 0.0, L.pair_row_begin, L.pair_rows, L.pair_row_cols},
          {"padded", L.padded_pair_clearance, L.padded_pair_row_begin, L.padded_pair_rows,
           L.padded_pair_row_cols}};
}

bool Listed(const RobotLayout& L, const PairList& list, std::size_t p, uint32_t i, uint32_t k) {
  const uint32_t b0 = L.group_begin[L.self_pairs[2 * p + 1]];
  for (uint32_t r = list.row_begin[p]; r < list.row_begin[p + 1]; ++r) {
    if (list.rows[r] == i) return (list.cols[r] >> (k - b0)) & 1u;
  }
  return false;
}

// The joints that move self pair p's spheres relative to each other.
std::vector<std::size_t> PairJoints(const RobotModel& m, std::size_t p) {
  std::vector<std::size_t> j;
  for (std::size_t d = 0; d < m.dof(); ++d) {
    if (m.layout().pair_motion[p * m.dof() + d] > 0) j.push_back(d);
  }
  return j;
}

// Uniform configurations, then for each set of at most kMaxSelfPairJoints
// joints that moves some pair, a grid over those joints (the others uniform).
std::vector<std::vector<float>> Samples(const RobotModel& m) {
  const RobotDescription& d = m.description();
  std::mt19937 rng(5);
  auto uniform = [&] {
    std::vector<float> q(m.dof());
    for (std::size_t j = 0; j < m.dof(); ++j) {
      q[j] = std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng);
    }
    return q;
  };
  std::vector<std::vector<float>> out;
  for (int i = 0; i < 3000; ++i) out.push_back(uniform());
  std::set<std::vector<std::size_t>> grids;
  for (std::size_t p = 0; p < m.layout().num_self_pairs; ++p) {
    const std::vector<std::size_t> j = PairJoints(m, p);
    if (!j.empty() && j.size() <= static_cast<std::size_t>(kMaxSelfPairJoints)) grids.insert(j);
  }
  for (const std::vector<std::size_t>& j : grids) {
    const int n = j.size() == 1 ? 2000 : 150;  // points per joint
    const int total = j.size() == 1 ? n : n * n;
    for (int c = 0; c < total; ++c) {
      std::vector<float> q = uniform();
      int rest = c;
      for (std::size_t k : j) {
        const float t = static_cast<float>(rest % n) / (n - 1);
        rest /= n;
        q[k] = d.lower[k] + t * (d.upper[k] - d.lower[k]);
      }
      out.push_back(q);
    }
  }
  return out;
}

// Both lists: the touching one with no clearance, the padded one with its own.
TEST(SelfPairSpheresTest, NoPairThatComesCloseIsLeftOut) {
  for (const RobotModel& m : test_models::Arms()) {
    SCOPED_TRACE(m.name());
    const RobotLayout& L = m.layout();
    ASSERT_GT(L.padded_pair_clearance, 0.0f);
    std::vector<Vector3> c(m.num_spheres()), g(m.num_groups());
    const std::vector<PairList> lists = Lists(L);
    std::vector<long> close(lists.size(), 0), missing(lists.size(), 0);
    for (const std::vector<float>& q : Samples(m)) {
      RobotSpheresScalar(m, q.data(), c.data(), g.data());
      for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
        const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
        for (uint32_t i = L.group_begin[a]; i < L.group_begin[a + 1]; ++i) {
          for (uint32_t k = L.group_begin[b]; k < L.group_begin[b + 1]; ++k) {
            const double dx = c[i].x - c[k].x, dy = c[i].y - c[k].y, dz = c[i].z - c[k].z;
            const double gap =
                std::sqrt(dx * dx + dy * dy + dz * dz) - L.sphere_radius[i] - L.sphere_radius[k];
            for (std::size_t n = 0; n < lists.size(); ++n) {
              // Dropped pairs stay above clearance + margin in double
              // precision; the float FK is within 1e-5 m of that.
              if (gap > lists[n].clearance + 0.9 * kSelfPairMargin) continue;
              ++close[n];
              if (!Listed(L, lists[n], p, i, k) && ++missing[n] <= 5) {
                ADD_FAILURE() << lists[n].name << " list, pair " << p << ": spheres " << i
                              << " and " << k << " are " << gap << " m apart, not listed";
              }
            }
          }
        }
      }
    }
    for (std::size_t n = 0; n < lists.size(); ++n) {
      EXPECT_EQ(missing[n], 0) << lists[n].name;
      EXPECT_GT(close[n], 0) << lists[n].name
                             << ": the samples never came close: the test tests nothing";
    }
  }
}

// The kernel (this CPU's target) against the brute force on the samples,
// eight at a time: most of the dense ones are near misses of the wrist.
TEST(SelfPairSpheresTest, SelfCollisionMaskIsTheBruteForcesOnTheSamples) {
  for (const RobotModel& m : test_models::Arms()) {
    SCOPED_TRACE(m.name());
    const std::vector<std::vector<float>> samples = Samples(m);
    SphereBatch s(m);
    std::vector<float> q(m.dof() * kBatchWidth);
    long hits = 0;
    for (std::size_t first = 0; first + kBatchWidth <= samples.size(); first += kBatchWidth) {
      for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
        for (std::size_t j = 0; j < m.dof(); ++j) {
          q[j * kBatchWidth + lane] = samples[first + lane][j];
        }
      }
      ComputeSpheres(m, q.data(), &s);
      const uint32_t want = reference::SelfCollisionBruteForce(m, s);
      ASSERT_EQ(SelfCollisionMask(m, s, false), want) << "samples from " << first;
      hits += __builtin_popcount(want);
    }
    EXPECT_GT(hits, 0);
  }
}

int ListedPairs(const RobotModel& m, const PairList& list, const std::string& a,
                const std::string& b) {
  const RobotLayout& L = m.layout();
  const RobotDescription& d = m.description();
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    if (d.groups[L.self_pairs[2 * p]].name != a || d.groups[L.self_pairs[2 * p + 1]].name != b) {
      continue;
    }
    int n = 0;
    for (uint32_t r = list.row_begin[p]; r < list.row_begin[p + 1]; ++r) {
      n += __builtin_popcountll(list.cols[r]);
    }
    return n;
  }
  return -1;
}

TEST(SelfPairSpheresTest, ThePandasWristPairsArePruned) {
  const RobotModel m = PandaModel();
  const std::vector<PairList> lists = Lists(m.layout());
  const PairList& touching = lists[0];
  const PairList& padded = lists[1];
  const int link7 = ListedPairs(m, touching, "panda_link5", "panda_link7");
  const int hand = ListedPairs(m, touching, "panda_link5", "panda_hand");
  const int padded_link7 = ListedPairs(m, padded, "panda_link5", "panda_link7");
  const int padded_hand = ListedPairs(m, padded, "panda_link5", "panda_hand");
  std::printf(
      "Panda: forearm-link7 %d of 60 sphere pairs listed (%d within %.1f cm), forearm-hand %d of "
      "216 (%d)\n",
      link7, padded_link7, 100 * padded.clearance, hand, padded_hand);
  EXPECT_GT(link7, 0);
  EXPECT_LE(link7, 12);
  EXPECT_GT(hand, 0);
  EXPECT_LE(hand, 108);
  // The clearance keeps more, and still prunes.
  EXPECT_GT(padded_link7, link7);
  EXPECT_LT(padded_link7, 60);
  EXPECT_GT(padded_hand, hand);
  EXPECT_LT(padded_hand, 216);
  // Pairs moved by more joints than are split keep every sphere pair.
  EXPECT_EQ(ListedPairs(m, touching, "panda_link1", "panda_hand"), 4 * 18);
  EXPECT_EQ(ListedPairs(m, padded, "panda_link1", "panda_hand"), 4 * 18);
}

}  // namespace
}  // namespace vamrmp
