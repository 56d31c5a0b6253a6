// OMPL on VA-MRMP's primitives: an OMPL state space for a team, and a
// StateValidityChecker and MotionValidator that answer with a
// ValidationBackend ("vamrmp", "ss" or "fcl"), so any OMPL planner plans with
// our SIMD checks (or, with "fcl", with the baseline a user would otherwise
// write).
//
//   OmplSetup setup = *MakeOmplSetup(metered_backend, /*seed=*/7);
//   ompl::geometric::RRTConnect rrt(setup.si);   // or PRM, KPIECE1, ...
//   // ... ProblemDefinition with start/goal from ToOmplState(), rrt.solve(1.0)
//
// One robot gets the RealVectorStateSpace of its joint bounds (what OMPL
// users expect for an arm); a team gets a CompoundStateSpace whose subspace i
// is robot i's RealVectorStateSpace. A motion between two states is the
// composite straight line on the paper's 1/128 time grid
// (DiscretiseCompositeMotion): exactly the states our own planners validate,
// checked by RobotMotionValid (one robot) or MotionValidation (a team).
// States are converted to float before any check, so two backends that share
// a sphere model answer identically.
//
// OMPL's planners draw their samples from the space's state sampler; the
// space made here samples with our explicitly seeded generator, so
// RRTConnect is reproducible per seed. OMPL's internal choices that use its
// own process-wide generator (PRM's random walks, KPIECE1's cell selection)
// are not covered by our seed.
//
// Built without ISA flags: Debian's OMPL is compiled for baseline x86-64 and
// Eigen types crossing into it from -mavx2 code can crash.
#ifndef VAMRMP_PLANNERS_OMPL_OMPL_ADAPTER_H_
#define VAMRMP_PLANNERS_OMPL_OMPL_ADAPTER_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "ompl/base/MotionValidator.h"
#include "ompl/base/SpaceInformation.h"
#include "ompl/base/StateValidityChecker.h"
#include "planners/planner.h"
#include "primitives/path.h"
#include "primitives/team.h"

namespace vamrmp {

// The state space of `team` (see the header comment). Bounds are the joint
// bounds of every robot's model.
ompl::base::StateSpacePtr MakeOmplStateSpace(const Team& team);

// Copies between a state of MakeOmplStateSpace(team) and one configuration
// per robot (rounded to float, as every check sees it).
CompositeConfig FromOmplState(const Team& team, const ompl::base::State* state);
void ToOmplState(const Team& team, const CompositeConfig& q, ompl::base::State* state);

// Valid iff every robot is free of the environment and itself and no two
// robots touch (StateValid for one robot, MotionValidation of the
// one-timestep paths for a team).
class BackendStateValidityChecker : public ompl::base::StateValidityChecker {
 public:
  BackendStateValidityChecker(const ompl::base::SpaceInformationPtr& si, MeteredBackend* backend);
  bool isValid(const ompl::base::State* state) const override;

 private:
  MeteredBackend* backend_;
};

// The composite straight-line motion between two states on the 1/128 grid.
class BackendMotionValidator : public ompl::base::MotionValidator {
 public:
  BackendMotionValidator(const ompl::base::SpaceInformationPtr& si, MeteredBackend* backend);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  // On false, lastValid.first (if not null) is the last valid timestep's state
  // of the discretised motion and lastValid.second its time in [0, 1]: the
  // first invalid timestep is found by the primitives on consecutive blocks
  // of timesteps (linear order), then within the first block that fails.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  // The discretised motion between two states (what checkMotion checks).
  PathSet Discretise(const ompl::base::State* s1, const ompl::base::State* s2) const;

 private:
  // Timestep of the first invalid state of `paths` (linear order), or
  // nullopt if every state is valid.
  std::optional<std::size_t> FirstInvalidTimestep(const PathSet& paths) const;
  bool Valid(const PathSet& paths) const;

  MeteredBackend* backend_;
  const Team& team_;
};

struct OmplSetup {
  ompl::base::SpaceInformationPtr si;
};

// A SpaceInformation over MakeOmplStateSpace(backend->backend().team()) with
// the checker and validator above and a state sampler seeded by `seed`.
// `backend` must outlive everything OMPL keeps of the setup.
absl::StatusOr<OmplSetup> MakeOmplSetup(MeteredBackend* backend, uint64_t seed);

// A solution path of OMPL (waypoints) on our time grid: every segment
// discretised as BackendMotionValidator::Discretise does, joined without
// repeating the shared waypoint.
PathSet ToTimeGrid(const Team& team, const std::vector<CompositeConfig>& waypoints);

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_OMPL_OMPL_ADAPTER_H_
