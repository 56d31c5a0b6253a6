#include "primitives/path.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "hwy/targets.h"
#include "simd/every_target.h"

namespace vamrmp {
namespace {

using ::testing::HasSubstr;

TEST(MotionTimestepsTest, FollowsTheOneOver128Rule) {
  const std::vector<float> a = {0, 0}, b = {3.0f / 128, 4.0f / 128};  // distance 5/128
  EXPECT_EQ(MotionTimesteps(a, b), 5);
  EXPECT_EQ(MotionTimesteps(a, a), 1) << "a zero-length motion still has one step";
  const std::vector<float> c = {0.5f / 128, 0};
  EXPECT_EQ(MotionTimesteps(a, c), 1);
  const std::vector<float> d = {1.0f, 0};
  EXPECT_EQ(MotionTimesteps(a, d), 128);
}

TEST(DiscretiseTest, TimeScalesEveryRobotToTheLongest) {
  // Robot 0 needs 10 steps, robot 1 needs 40: both get T = 40.
  auto paths = DiscretiseCompositeMotion({{0.0f}, {0.0f, 0.0f}},
                                         {{10.0f / 128}, {40.0f / 128, 0.0f}});
  ASSERT_TRUE(paths.ok()) << paths.status();
  ASSERT_EQ(paths->size(), 2u);
  for (const RobotPath& p : *paths) EXPECT_EQ(p.size(), 41u);
  // Independent reference: q_a + (t/T)(q_b - q_a) in double.
  for (std::size_t t = 0; t <= 40; ++t) {
    EXPECT_NEAR((*paths)[0].StateAt(t)[0], (10.0 / 128) * t / 40.0, 1e-7);
    EXPECT_NEAR((*paths)[1].StateAt(t)[0], (40.0 / 128) * t / 40.0, 1e-7);
  }
  EXPECT_EQ((*paths)[0].StateAt(40)[0], 10.0f / 128) << "ends exactly at the goal";
  // No robot moves more than 1/128 per step.
  for (const RobotPath& p : *paths) {
    for (std::size_t t = 1; t < p.size(); ++t) {
      double d2 = 0;
      for (int j = 0; j < p.dimension(); ++j) {
        const double d = p.StateAt(t)[j] - p.StateAt(t - 1)[j];
        d2 += d * d;
      }
      EXPECT_LE(std::sqrt(d2), 1.0 / 128 + 1e-6);
    }
  }
}

TEST(DiscretiseTest, RandomMotionsRespectTheSpeedBound) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-3, 3);
  for (int c = 0; c < 200; ++c) {
    std::vector<std::vector<float>> a(3, std::vector<float>(7)), b = a;
    for (auto& q : a) for (auto& x : q) x = u(rng);
    for (auto& q : b) for (auto& x : q) x = u(rng);
    auto paths = DiscretiseCompositeMotion(a, b);
    ASSERT_TRUE(paths.ok());
    for (const RobotPath& p : *paths) {
      ASSERT_EQ(p.size(), (*paths)[0].size());
      for (std::size_t t = 1; t < p.size(); ++t) {
        double d2 = 0;
        for (int j = 0; j < 7; ++j) {
          const double d = p.StateAt(t)[j] - p.StateAt(t - 1)[j];
          d2 += d * d;
        }
        ASSERT_LE(std::sqrt(d2), 1.0 / 128 + 1e-5);
      }
    }
  }
}

TEST(RobotPathTest, PadsWithTheLastState) {
  auto p = RobotPath::FromStates(2, {1, 2, 3, 4});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->size(), 2u);
  EXPECT_EQ(p->StateAt(1)[0], 3);
  EXPECT_EQ(p->StateAt(100)[1], 4) << "a robot that arrived stays";
}

TEST(RobotPathTest, AViewReadsTheStatesInPlace) {
  std::vector<float> states = {1, 2, 3, 4, 5, 6};
  const RobotPath view = RobotPath::View(2, states);
  EXPECT_TRUE(view.is_view());
  EXPECT_EQ(view.size(), 3u);
  EXPECT_EQ(view.states().data(), states.data()) << "not copied";
  EXPECT_EQ(view.StateAt(1), states.data() + 2);
  EXPECT_EQ(view.StateAt(9)[1], 6) << "padded like an owning path";
  states[5] = 60;  // the caller's storage is what the view reads
  EXPECT_EQ(view.StateAt(2)[1], 60);

  RobotPath copy = view;
  EXPECT_TRUE(copy.is_view());
  EXPECT_EQ(copy.states().data(), states.data());
  RobotPath moved = std::move(copy);
  EXPECT_EQ(moved.states().data(), states.data());
  EXPECT_TRUE(copy.empty()) << "a moved-from path is empty";  // NOLINT(bugprone-use-after-move)
}

TEST(RobotPathTest, MutatingAViewCopiesItFirst) {
  const std::vector<float> states = {1, 2, 3, 4};
  const std::vector<float> q = {7, 8};
  RobotPath p = RobotPath::View(2, states);
  p.Append(q.data());
  EXPECT_FALSE(p.is_view());
  EXPECT_EQ(std::vector<float>(p.states().begin(), p.states().end()),
            (std::vector<float>{1, 2, 3, 4, 7, 8}));
  EXPECT_EQ(states, (std::vector<float>{1, 2, 3, 4})) << "the viewed states are untouched";

  RobotPath w = RobotPath::View(2, states);
  w.MutableStateAt(0)[0] = -1;
  EXPECT_EQ(w.StateAt(0)[0], -1);
  EXPECT_EQ(w.StateAt(1)[1], 4);
  EXPECT_EQ(states[0], 1);

  RobotPath r = RobotPath::View(2, states);
  r.Resize(1);
  EXPECT_EQ(r.size(), 1u);
  EXPECT_EQ(r.StateAt(0)[1], 2);
  RobotPath c = RobotPath::View(2, states);
  c.Clear();
  EXPECT_TRUE(c.empty());
  EXPECT_FALSE(c.is_view());
}

TEST(RobotPathTest, OwningCopiesAreIndependent) {
  absl::StatusOr<RobotPath> p = RobotPath::FromStates(1, {1, 2});
  ASSERT_TRUE(p.ok());
  RobotPath copy = *p;
  copy.MutableStateAt(0)[0] = 5;
  EXPECT_EQ(p->StateAt(0)[0], 1);
  EXPECT_NE(copy.states().data(), p->states().data());
  RobotPath assigned(1);
  assigned = copy;
  EXPECT_EQ(assigned.StateAt(0)[0], 5);
  EXPECT_FALSE(assigned.is_view());
}

TEST(RobotPathTest, CheckStatesIsFromStatesWithoutTheCopy) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> bad = {1, 2, 3, nan};
  EXPECT_EQ(RobotPath::CheckStates(2, bad).message(),
            RobotPath::FromStates(2, bad).status().message());
  EXPECT_THAT(RobotPath::CheckStates(2, bad).message(), HasSubstr("state 1, coordinate 1"));
  EXPECT_TRUE(RobotPath::CheckStates(2, std::vector<float>{1, 2}).ok());
}

TEST(RobotPathTest, RejectsBadInput) {
  EXPECT_THAT(RobotPath::FromStates(0, {1}).status().message(), HasSubstr("dimension"));
  EXPECT_THAT(RobotPath::FromStates(2, {}).status().message(), HasSubstr("no states"));
  EXPECT_THAT(RobotPath::FromStates(2, {1, 2, 3}).status().message(), HasSubstr("multiple"));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(RobotPath::FromStates(2, {1, 2, 3, nan}).status().message(),
              HasSubstr("state 1, coordinate 1"));
}

TEST(DiscretiseTest, RejectsBadInput) {
  EXPECT_FALSE(DiscretiseCompositeMotion({}, {}).ok());
  EXPECT_THAT(DiscretiseCompositeMotion({{0}}, {{0}, {1}}).status().message(),
              HasSubstr("1 start configurations but 2 goal"));
  EXPECT_THAT(DiscretiseCompositeMotion({{0, 0}}, {{0}}).status().message(),
              HasSubstr("robot 0"));
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_THAT(DiscretiseCompositeMotion({{0}}, {{inf}}).status().message(),
              HasSubstr("finite"));
}

// The grid's defining formula, written out independently of RobotPath:
// state t of a -> b over T steps is a + (float(t) / float(T)) (b - a) in
// float, the last state b itself.
std::vector<float> ReferenceMotion(const std::vector<float>& a, const std::vector<float>& b,
                                   int timesteps) {
  std::vector<float> out(a);
  for (int t = 1; t <= timesteps; ++t) {
    const float s = static_cast<float>(t) / static_cast<float>(timesteps);
    for (std::size_t j = 0; j < a.size(); ++j) {
      out.push_back(t == timesteps ? b[j] : a[j] + s * (b[j] - a[j]));
    }
  }
  return out;
}

TEST(RobotPathTest, AssignAndAppendMotionMatchDiscretiseCompositeMotionExactly) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  RobotPath reused(1);
  int inexact = 0;  // states that differ from the double-precision line
  for (int trial = 0; trial < 300; ++trial) {
    const int dim = 1 + trial % 7;
    std::vector<float> a(dim), b(dim), c(dim), other(2);
    for (int j = 0; j < dim; ++j) {
      a[j] = u(rng);
      b[j] = u(rng);
      c[j] = u(rng);
    }
    for (float& x : other) x = u(rng);
    // A composite motion with a second robot that may be the slower one.
    const PathSet composite = *DiscretiseCompositeMotion({a, other}, {b, {0.0f, 0.0f}});
    const int timesteps = static_cast<int>(composite[0].size()) - 1;
    if (reused.dimension() != dim) reused = RobotPath(dim);
    reused.AssignMotion(a.data(), b.data(), timesteps);
    const std::vector<float> reference = ReferenceMotion(a, b, timesteps);
    ASSERT_EQ(reused.size(), composite[0].size());
    for (std::size_t k = 0; k < reference.size(); ++k) {
      ASSERT_EQ(reused.states()[k], composite[0].states()[k]) << trial << " " << k;
      ASSERT_EQ(reused.states()[k], reference[k]) << trial << " " << k;
      const std::size_t t = k / dim, j = k % dim;
      const double exact = double(a[j]) + double(t) / timesteps * (double(b[j]) - double(a[j]));
      inexact += reused.states()[k] != static_cast<float>(exact);
    }
    // Appending a second motion continues from the last state, b.
    const int more = MotionTimesteps(b, c);
    reused.AppendMotion(c.data(), more);
    std::vector<float> tail = ReferenceMotion(b, c, more);
    std::vector<float> expected = reference;
    expected.insert(expected.end(), tail.begin() + dim, tail.end());
    ASSERT_EQ(reused.states().size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      ASSERT_EQ(reused.states()[k], expected[k]) << trial << " " << k;
    }
  }
  EXPECT_GT(inexact, 0);  // the float formula, not a more exact one
}

// AppendMotion stores whole vectors that run into the next state (and
// writes its last states by coordinate): every dimension around the lane
// counts and past the largest it vectorises (32), every short motion, on
// every SIMD target this CPU runs. The storage is reserved exactly, so a
// store past the end would show under --config=asan.
TEST(RobotPathTest, AppendMotionMatchesTheFormulaOnEveryTarget) {
  const int targets = ForEachSupportedTarget([](int64_t target) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f);
    for (int dim = 1; dim <= 40; ++dim) {
      for (const int timesteps : {1, 2, 3, 5, 8, 9, 15, 16, 17, 31, 33, 64, 100, 257}) {
        std::vector<float> a(dim), b(dim);
        for (int j = 0; j < dim; ++j) {
          a[j] = u(rng);
          b[j] = u(rng);
        }
        RobotPath p(dim);
        p.Reserve(static_cast<std::size_t>(timesteps) + 1);
        p.Append(a.data());
        p.AppendMotion(b.data(), timesteps);
        const std::vector<float> reference = ReferenceMotion(a, b, timesteps);
        ASSERT_EQ(p.states().size(), reference.size());
        for (std::size_t k = 0; k < reference.size(); ++k) {
          ASSERT_EQ(p.states()[k], reference[k])
              << hwy::TargetName(target) << " dim " << dim << " timesteps " << timesteps
              << " state " << k / dim << " coordinate " << k % dim;
        }
      }
    }
  });
  EXPECT_GE(targets, 1);
}

TEST(RobotPathTest, AppendCopiesIsAppendRepeated) {
  const float a[] = {1, -0.0f, 3}, b[] = {4, 5, -6};
  for (const std::size_t count : {0, 1, 2, 7, 100}) {
    RobotPath copies(3), repeated(3);
    copies.Append(a);
    repeated.Append(a);
    copies.AppendCopies(b, count);
    for (std::size_t k = 0; k < count; ++k) repeated.Append(b);
    copies.AppendCopies(a, 1);  // after the copies, not over them
    repeated.Append(a);
    ASSERT_EQ(copies.size(), count + 2);
    EXPECT_TRUE(IdenticalPaths(PathSet{copies}, PathSet{repeated})) << count;
  }
}

TEST(RobotPathTest, ClearReserveResizeAndAppendPath) {
  RobotPath p(2);
  p.Reserve(100);
  const float a[] = {1, 2}, b[] = {3, 4};
  p.AssignMotion(a, b, 4);
  ASSERT_EQ(p.size(), 5u);
  const float* data = p.states().data();
  p.Clear();
  EXPECT_TRUE(p.empty());
  EXPECT_EQ(p.dimension(), 2);
  p.AssignMotion(b, a, 10);  // within the reserve: no reallocation
  EXPECT_EQ(p.states().data(), data);
  EXPECT_EQ(p.StateAt(0)[0], 3);
  EXPECT_EQ(p.StateAt(10)[1], 2);

  RobotPath q(2);
  q.Resize(3);
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.StateAt(2)[1], 0.0f);
  q.MutableStateAt(1)[0] = 7;
  EXPECT_EQ(q.StateAt(1)[0], 7);
  q.AppendPath(p, 9);  // states 9 and 10 of p
  ASSERT_EQ(q.size(), 5u);
  EXPECT_EQ(q.StateAt(3)[0], p.StateAt(9)[0]);
  EXPECT_EQ(q.StateAt(4)[1], 2);
  q.AppendPath(p, 11);  // past the end: nothing
  EXPECT_EQ(q.size(), 5u);
  q.Resize(1);
  EXPECT_EQ(q.size(), 1u);
  // Grown again within the capacity, where states 1..4 held 7 and p's
  // states: the new states are zero all the same.
  q.Resize(5);
  for (std::size_t t = 1; t < 5; ++t) {
    EXPECT_EQ(q.StateAt(t)[0], 0.0f) << t;
    EXPECT_EQ(q.StateAt(t)[1], 0.0f) << t;
  }
}

TEST(ValidatePathSetTest, NamesTheOffendingRobot) {
  PathSet paths;
  paths.push_back(*RobotPath::FromStates(2, {0, 0}));
  paths.push_back(RobotPath(3));
  EXPECT_TRUE(ValidatePathSet(paths, std::vector<int>{2, 3}).message().find("robot 1") !=
              std::string::npos);
  EXPECT_FALSE(ValidatePathSet({}, std::vector<int>{}).ok());
  paths[1] = *RobotPath::FromStates(2, {0, 0});
  EXPECT_THAT(std::string(ValidatePathSet(paths, std::vector<int>{2, 3}).message()),
              HasSubstr("robot 1 has dimension 2, the robot has 3"));
  EXPECT_TRUE(ValidatePathSet(paths, std::vector<int>{2, 2}).ok());
}

}  // namespace
}  // namespace vamrmp

namespace vamrmp {
namespace {

TEST(IdenticalPathsTest, ComparesEveryStateBitForBit) {
  const PathSet a = *DiscretiseCompositeMotion({{0, 0}, {1, 1, 1}}, {{0.1f, 0}, {1, 1.2f, 1}});
  PathSet b = a;
  EXPECT_TRUE(IdenticalPaths(a, b));
  b[1].Append(b[1].StateAt(b[1].size() - 1));  // one state longer
  EXPECT_FALSE(IdenticalPaths(a, b));
  b = a;
  b.pop_back();
  EXPECT_FALSE(IdenticalPaths(a, b));
  // The smallest change of one coordinate.
  std::vector<float> states(a[0].states().begin(), a[0].states().end());
  states[3] = std::nextafter(states[3], 1.0f);
  absl::StatusOr<RobotPath> changed = RobotPath::FromStates(2, states);
  ASSERT_TRUE(changed.ok()) << changed.status();
  b = a;
  b[0] = *changed;
  EXPECT_FALSE(IdenticalPaths(a, b));
  // The same floats read with another dimension are another path.
  b[0] = *RobotPath::FromStates(1, states);
  EXPECT_FALSE(IdenticalPaths(a, b));
}

}  // namespace
}  // namespace vamrmp
