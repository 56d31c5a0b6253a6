#include "planners/ompl/ompl_adapter.h"

#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "ompl/base/ScopedState.h"
#include "ompl/base/spaces/RealVectorStateSpace.h"
#include "planners/internal/planner_test_util.h"
#include "primitives/baselines/sequential_sphere.h"
#include "primitives/testing/brute_force.h"

namespace vamrmp {
namespace {

namespace ob = ompl::base;
using planners_testing::DiscSwap;
using planners_testing::PandaRing;
using testing_internal::BruteForce;

// A uniform configuration per robot, drawn independently of the adapter.
CompositeConfig Uniform(const Team& team, std::mt19937_64& rng) {
  CompositeConfig q(team.size());
  for (std::size_t i = 0; i < team.size(); ++i) {
    const RobotDescription& d = team.model(i).description();
    for (std::size_t j = 0; j < d.dof(); ++j) {
      q[i].push_back(std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng));
    }
  }
  return q;
}

// The brute force on the one-timestep paths of q.
bool BruteValid(const Team& team, const CompositeConfig& q) {
  PathSet paths;
  for (const std::vector<float>& c : q) paths.push_back(*RobotPath::FromStates(int(c.size()), c));
  return BruteForce(team, paths).valid(true);
}

struct Fixture {
  explicit Fixture(std::shared_ptr<const Team> t)
      : team(std::move(t)),
        backend(MakeSequentialSphereBackend(team)),
        metered(*backend, &stats),
        setup(*MakeOmplSetup(&metered, 5)) {}
  std::shared_ptr<const Team> team;
  std::unique_ptr<ValidationBackend> backend;
  PrimitiveStats stats;
  MeteredBackend metered;
  OmplSetup setup;
};

TEST(OmplStateSpaceTest, OneRobotIsARealVectorSpaceWithItsBounds) {
  const std::shared_ptr<const Team> team = PandaRing(1);
  ob::StateSpacePtr space = MakeOmplStateSpace(*team);
  auto* rv = space->as<ob::RealVectorStateSpace>();
  ASSERT_NE(dynamic_cast<ob::RealVectorStateSpace*>(space.get()), nullptr);
  const RobotDescription& d = team->model(0).description();
  ASSERT_EQ(rv->getDimension(), d.dof());
  for (std::size_t j = 0; j < d.dof(); ++j) {
    EXPECT_EQ(rv->getBounds().low[j], double(d.lower[j]));
    EXPECT_EQ(rv->getBounds().high[j], double(d.upper[j]));
  }
}

TEST(OmplStateSpaceTest, TeamIsACompoundOfTheRobotsSpaces) {
  const std::shared_ptr<const Team> team = PandaRing(3);
  ob::StateSpacePtr space = MakeOmplStateSpace(*team);
  ASSERT_TRUE(space->isCompound());
  EXPECT_EQ(space->as<ob::CompoundStateSpace>()->getSubspaceCount(), 3u);
  EXPECT_EQ(space->getDimension(), unsigned(team->composite_dimension()));
  // A round trip through an OMPL state keeps every float.
  std::mt19937_64 rng(3);
  const CompositeConfig q = Uniform(*team, rng);
  ob::ScopedState<> s(space);
  ToOmplState(*team, q, s.get());
  EXPECT_EQ(FromOmplState(*team, s.get()), q);
}

TEST(OmplValidityCheckerTest, AgreesWithTheBruteForce) {
  for (const std::shared_ptr<const Team>& team : {PandaRing(1), PandaRing(2), DiscSwap(4).team}) {
    Fixture f(team);
    std::mt19937_64 rng(11);
    int valid = 0, invalid = 0;
    ob::ScopedState<> s(f.setup.si->getStateSpace());
    for (int k = 0; k < 400; ++k) {
      const CompositeConfig q = Uniform(*team, rng);
      ToOmplState(*team, q, s.get());
      const bool expected = BruteValid(*team, q);
      ASSERT_EQ(f.setup.si->isValid(s.get()), expected) << "state " << k;
      (expected ? valid : invalid)++;
    }
    EXPECT_GT(valid, 0);
    EXPECT_GT(invalid, 0);
    EXPECT_TRUE(f.metered.ok());
  }
}

// Independently: the composite motion's states, the brute force per
// timestep, the first invalid one.
std::optional<std::size_t> BruteFirstInvalid(const Team& team, const PathSet& paths) {
  for (std::size_t t = 0; t < MaxTimesteps(paths); ++t) {
    CompositeConfig q;
    for (const RobotPath& p : paths) q.emplace_back(p.StateAt(t), p.StateAt(t) + p.dimension());
    if (!BruteValid(team, q)) return t;
  }
  return std::nullopt;
}

TEST(OmplMotionValidatorTest, AgreesWithTheBruteForceAndFindsTheFirstInvalidState) {
  for (const std::shared_ptr<const Team>& team : {PandaRing(1), PandaRing(2), DiscSwap(4).team}) {
    Fixture f(team);
    const ob::MotionValidatorPtr& mv = f.setup.si->getMotionValidator();
    std::mt19937_64 rng(21);
    int valid = 0, invalid = 0, partial = 0;
    ob::ScopedState<> a(f.setup.si->getStateSpace()), b(f.setup.si->getStateSpace()),
        last(f.setup.si->getStateSpace());
    for (int k = 0; k < 150; ++k) {
      // Short motions from valid starts, so both answers occur.
      CompositeConfig qa;
      do {
        qa = Uniform(*team, rng);
      } while (!BruteValid(*team, qa));
      CompositeConfig qb = Uniform(*team, rng);
      for (std::size_t i = 0; i < qa.size(); ++i) {
        for (std::size_t j = 0; j < qa[i].size(); ++j) qb[i][j] = qa[i][j] + 0.3f * (qb[i][j] - qa[i][j]);
      }
      ToOmplState(*team, qa, a.get());
      ToOmplState(*team, qb, b.get());
      const PathSet paths = *DiscretiseCompositeMotion(qa, qb);
      const std::optional<std::size_t> bad = BruteFirstInvalid(*team, paths);
      ASSERT_EQ(mv->checkMotion(a.get(), b.get()), !bad.has_value()) << "motion " << k;
      std::pair<ob::State*, double> lv(last.get(), -1.0);
      ASSERT_EQ(mv->checkMotion(a.get(), b.get(), lv), !bad.has_value()) << "motion " << k;
      if (!bad.has_value()) {
        ++valid;
        EXPECT_EQ(lv.second, -1.0) << "untouched on success";
        continue;
      }
      ++invalid;
      ASSERT_GT(*bad, 0u) << "the start is valid";
      const std::size_t good = *bad - 1;
      partial += good > 0;
      const std::size_t steps = MaxTimesteps(paths) - 1;
      EXPECT_DOUBLE_EQ(lv.second, double(good) / double(steps));
      const CompositeConfig got = FromOmplState(*team, last.get());
      for (std::size_t i = 0; i < paths.size(); ++i) {
        EXPECT_EQ(got[i], std::vector<float>(paths[i].StateAt(good),
                                             paths[i].StateAt(good) + paths[i].dimension()));
      }
    }
    EXPECT_GT(valid, 0);
    EXPECT_GT(invalid, 0);
    EXPECT_GT(partial, 0);
    EXPECT_EQ(mv->getCheckedMotionCount(), 300u);
  }
}

TEST(OmplSamplerTest, SamplesAreWithinBoundsFloatsAndReproducible) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  Fixture f1(team), f2(team);
  ob::StateSamplerPtr s1 = f1.setup.si->allocStateSampler();
  ob::StateSamplerPtr s2 = f2.setup.si->allocStateSampler();
  ob::ScopedState<> x(f1.setup.si->getStateSpace()), y(f2.setup.si->getStateSpace());
  for (int k = 0; k < 1000; ++k) {
    s1->sampleUniform(x.get());
    s2->sampleUniform(y.get());
    ASSERT_TRUE(f1.setup.si->satisfiesBounds(x.get()));
    const CompositeConfig q = FromOmplState(*team, x.get());
    ASSERT_EQ(q, FromOmplState(*team, y.get())) << "same seed, same samples";
    ob::ScopedState<> back(f1.setup.si->getStateSpace());
    ToOmplState(*team, q, back.get());
    ASSERT_TRUE(f1.setup.si->getStateSpace()->equalStates(back.get(), x.get()))
        << "samples are floats";
  }
}

TEST(OmplSetupTest, RejectsANullBackend) {
  EXPECT_EQ(MakeOmplSetup(nullptr, 1).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace vamrmp
