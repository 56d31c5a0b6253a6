#include "planners/ompl/ompl_adapter.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_format.h"
#include "ompl/base/StateSampler.h"
#include "ompl/base/spaces/RealVectorStateSpace.h"
#include "planners/random.h"

namespace vamrmp {
namespace {

namespace ob = ompl::base;

// Timesteps checked per block when looking for the first invalid state: one
// SIMD batch of the vamrmp backend.
constexpr std::size_t kBlock = 8;

const double* RobotValues(const Team& team, const ob::State* state, std::size_t robot) {
  if (team.size() == 1) return state->as<ob::RealVectorStateSpace::StateType>()->values;
  return state->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(robot)->values;
}

double* RobotValues(const Team& team, ob::State* state, std::size_t robot) {
  if (team.size() == 1) return state->as<ob::RealVectorStateSpace::StateType>()->values;
  return state->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(robot)->values;
}

// Uniform samples from our explicitly seeded generator. Values are floats
// (what every check sees), stored in OMPL's doubles.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, const Team& team, uint64_t seed)
      : ob::StateSampler(space), team_(team), rng_(seed) {}

  void sampleUniform(ob::State* state) override {
    for (std::size_t i = 0; i < team_.size(); ++i) {
      const RobotDescription& d = team_.model(i).description();
      double* v = RobotValues(team_, state, i);
      for (std::size_t j = 0; j < d.dof(); ++j) v[j] = rng_.Uniform(d.lower[j], d.upper[j]);
    }
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    for (std::size_t i = 0; i < team_.size(); ++i) {
      const RobotDescription& d = team_.model(i).description();
      const double* c = RobotValues(team_, near, i);
      double* v = RobotValues(team_, state, i);
      for (std::size_t j = 0; j < d.dof(); ++j) {
        const float lo = static_cast<float>(std::max<double>(d.lower[j], c[j] - distance));
        const float hi = static_cast<float>(std::min<double>(d.upper[j], c[j] + distance));
        v[j] = rng_.Uniform(lo, hi);
      }
    }
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    for (std::size_t i = 0; i < team_.size(); ++i) {
      const RobotDescription& d = team_.model(i).description();
      const double* m = RobotValues(team_, mean, i);
      double* v = RobotValues(team_, state, i);
      for (std::size_t j = 0; j < d.dof(); ++j) {
        // Box-Muller on two of our uniforms; 1 - u keeps the log finite.
        const double u1 = 1.0 - rng_.Uniform01(), u2 = rng_.Uniform01();
        const double g = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
        const double x = std::clamp(m[j] + stdDev * g, double(d.lower[j]), double(d.upper[j]));
        v[j] = static_cast<float>(x);
      }
    }
  }

 private:
  const Team& team_;
  Rng rng_;
};

}  // namespace

ob::StateSpacePtr MakeOmplStateSpace(const Team& team) {
  auto robot_space = [&](std::size_t i) {
    const RobotDescription& d = team.model(i).description();
    auto space = std::make_shared<ob::RealVectorStateSpace>(d.dof());
    ob::RealVectorBounds bounds(d.dof());
    for (std::size_t j = 0; j < d.dof(); ++j) {
      bounds.setLow(j, d.lower[j]);
      bounds.setHigh(j, d.upper[j]);
    }
    space->setBounds(bounds);
    space->setName(absl::StrFormat("robot%d_%s", i, d.name));
    return space;
  };
  if (team.size() == 1) return robot_space(0);
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  for (std::size_t i = 0; i < team.size(); ++i) compound->addSubspace(robot_space(i), 1.0);
  compound->lock();
  return compound;
}

CompositeConfig FromOmplState(const Team& team, const ob::State* state) {
  CompositeConfig q(team.size());
  for (std::size_t i = 0; i < team.size(); ++i) {
    const double* v = RobotValues(team, state, i);
    q[i].resize(team.model(i).dof());
    for (std::size_t j = 0; j < q[i].size(); ++j) q[i][j] = static_cast<float>(v[j]);
  }
  return q;
}

void ToOmplState(const Team& team, const CompositeConfig& q, ob::State* state) {
  for (std::size_t i = 0; i < team.size(); ++i) {
    double* v = RobotValues(team, state, i);
    for (std::size_t j = 0; j < q[i].size(); ++j) v[j] = q[i][j];
  }
}

BackendStateValidityChecker::BackendStateValidityChecker(const ob::SpaceInformationPtr& si,
                                                         MeteredBackend* backend)
    : ob::StateValidityChecker(si), backend_(backend) {}

bool BackendStateValidityChecker::isValid(const ob::State* state) const {
  const Team& team = backend_->backend().team();
  if (!si_->satisfiesBounds(state)) return false;
  const CompositeConfig q = FromOmplState(team, state);
  if (team.size() == 1) return backend_->StateValid(0, q[0]);
  PathSet paths;
  paths.reserve(team.size());
  for (std::size_t i = 0; i < team.size(); ++i) {
    paths.emplace_back(static_cast<int>(q[i].size()));
    paths.back().Append(q[i].data());
  }
  return backend_->MotionValidation(paths);
}

BackendMotionValidator::BackendMotionValidator(const ob::SpaceInformationPtr& si,
                                               MeteredBackend* backend)
    : ob::MotionValidator(si), backend_(backend), team_(backend->backend().team()) {}

PathSet BackendMotionValidator::Discretise(const ob::State* s1, const ob::State* s2) const {
  // Both states come from the space, so dimensions match and values are
  // finite: the discretisation cannot fail.
  absl::StatusOr<PathSet> paths =
      DiscretiseCompositeMotion(FromOmplState(team_, s1), FromOmplState(team_, s2));
  return *std::move(paths);
}

bool BackendMotionValidator::Valid(const PathSet& paths) const {
  if (team_.size() == 1) return backend_->RobotMotionValid(0, paths[0]);
  return backend_->MotionValidation(paths);
}

std::optional<std::size_t> BackendMotionValidator::FirstInvalidTimestep(
    const PathSet& paths) const {
  const std::size_t n = MaxTimesteps(paths);
  PathSet block;
  for (const RobotPath& p : paths) block.emplace_back(p.dimension());
  auto fill = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
      block[i] = RobotPath(paths[i].dimension());
      for (std::size_t t = from; t < to; ++t) block[i].Append(paths[i].StateAt(t));
    }
  };
  for (std::size_t t0 = 0; t0 < n; t0 += kBlock) {
    const std::size_t t1 = std::min(n, t0 + kBlock);
    fill(t0, t1);
    if (Valid(block)) continue;
    for (std::size_t t = t0; t < t1; ++t) {
      fill(t, t + 1);
      if (!Valid(block)) return t;
    }
    // The block failed but none of its states alone: only a backend error
    // (which makes every later call fail too) gets here.
    return t0;
  }
  return std::nullopt;
}

bool BackendMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool ok = si_->satisfiesBounds(s2) && Valid(Discretise(s1, s2));
  (ok ? valid_ : invalid_)++;
  return ok;
}

bool BackendMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                         std::pair<ob::State*, double>& lastValid) const {
  const PathSet paths = Discretise(s1, s2);
  const std::optional<std::size_t> bad = FirstInvalidTimestep(paths);
  if (!bad.has_value() && si_->satisfiesBounds(s2)) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // An out-of-bounds s2 with every state valid cannot happen for states the
  // space produced; treat the last state as the first invalid one.
  const std::size_t last_timestep = MaxTimesteps(paths) - 1;
  const std::size_t first_bad = bad.value_or(last_timestep);
  const std::size_t last_good = first_bad == 0 ? 0 : first_bad - 1;
  if (lastValid.first != nullptr) {
    CompositeConfig q(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const float* s = paths[i].StateAt(last_good);
      q[i].assign(s, s + paths[i].dimension());
    }
    ToOmplState(team_, q, lastValid.first);
  }
  lastValid.second =
      last_timestep == 0 ? 0.0 : static_cast<double>(last_good) / static_cast<double>(last_timestep);
  return false;
}

absl::StatusOr<OmplSetup> MakeOmplSetup(MeteredBackend* backend, uint64_t seed) {
  if (backend == nullptr) return absl::InvalidArgumentError("MakeOmplSetup: backend is null");
  const Team& team = backend->backend().team();
  ob::StateSpacePtr space = MakeOmplStateSpace(team);
  // Each sampler OMPL allocates gets its own stream of the seed, in order of
  // allocation (deterministic for a given planner).
  auto allocations = std::make_shared<uint64_t>(0);
  space->setStateSamplerAllocator([&team, seed, allocations](const ob::StateSpace* s) {
    const uint64_t k = (*allocations)++;
    return std::make_shared<SeededSampler>(s, team, seed + 0x9E3779B97F4A7C15ull * k);
  });
  OmplSetup setup;
  setup.si = std::make_shared<ob::SpaceInformation>(space);
  setup.si->setStateValidityChecker(
      std::make_shared<BackendStateValidityChecker>(setup.si, backend));
  setup.si->setMotionValidator(std::make_shared<BackendMotionValidator>(setup.si, backend));
  setup.si->setup();
  return setup;
}

PathSet ToTimeGrid(const Team& team, const std::vector<CompositeConfig>& waypoints) {
  PathSet out;
  for (std::size_t i = 0; i < team.size(); ++i) out.emplace_back(team.model(i).dof());
  if (waypoints.empty()) return out;
  for (std::size_t i = 0; i < team.size(); ++i) out[i].Append(waypoints[0][i].data());
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    absl::StatusOr<PathSet> seg = DiscretiseCompositeMotion(waypoints[k - 1], waypoints[k]);
    for (std::size_t i = 0; i < team.size(); ++i) {
      const RobotPath& p = (*seg)[i];
      for (std::size_t t = 1; t < p.size(); ++t) out[i].Append(p.StateAt(t));
    }
  }
  return out;
}

}  // namespace vamrmp
