// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "primitives/motion_validation.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include "primitives/motion_validation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hwy/highway.h"
#include "primitives/internal/mv_context.h"
#include "robots/collision-inl.h"
#include "robots/kinematics-inl.h"
#include "robots/kinematics.h"
#include "simd/batch-inl.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

using primitives_internal::MvContext;
using primitives_internal::RobotRuntime;
using MB = MaskBatch<kBatchWidth>;
using FB = FloatBatch<kBatchWidth>;

// One robot's states at the batch's timesteps along the straight motion
// a -> b over `timesteps`, in SoA form (q[j * W + lane]): lane by lane what
// MotionStateAt (and so DiscretiseCompositeMotion) gives, bit for bit: the
// same IEEE division, multiplication and addition (no FMA: -ffp-contract=off
// and no MulAdd), and the endpoints copied exactly.
void StraightMotionBatch(const BatchTimesteps& bt, int dof, const float* a, const float* b,
                         int timesteps, float* q) {
  alignas(64) float t_lanes[kBatchWidth];
  // The same int-to-float conversion as the scalar path.
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) t_lanes[lane] = static_cast<float>(bt.t[lane]);
  const FB t = FB::Load(t_lanes);
  const FB steps = FB::Broadcast(static_cast<float>(timesteps));
  const FB s = t / steps;
  const MB at_start = t == FB::Zero();
  const MB at_goal = t >= steps;
  for (int j = 0; j < dof; ++j) {
    const FB aj = FB::Broadcast(a[j]);
    const FB bj = FB::Broadcast(b[j]);
    const FB between = aj + s * (bj - aj);
    Select(at_goal, bj, Select(at_start, aj, between)).Store(q + j * kBatchWidth);
  }
}

// One call's view of the robots for the current batch: FK in the base frame
// and the world-frame spheres are computed at most once per robot and batch.
// Where the FK of two batches costs less than two (ComputeSpheresPair in one
// pass: AVX-512 at 8 lanes), a robot's FK also computes the next batch's
// when the loop names it, and that batch then starts with it.
class BatchWork {
 public:
  // A new number first, so a next batch an earlier call computed (and then
  // stopped before) never passes for this call's first.
  explicit BatchWork(MvContext& ctx) : ctx_(ctx), pair_fk_(primitives_internal::UsePairedFk()) {
    ++ctx_.batch_serial;
  }

  // Starts a batch: robot i takes its states at `t_offset[i] + bt.t[lane]`
  // from `paths[i]` (padded). Nothing is computed until asked for. `next`:
  // the batch the loop checks after this one, if its FK may be paired with
  // this one's (the same bits either way).
  void Begin(const BatchTimesteps& bt, const BatchTimesteps* next = nullptr) {
    bt_ = &bt;
    next_ = pair_fk_ ? next : nullptr;
    const uint64_t serial = ++ctx_.batch_serial;
    for (std::size_t i = 0; i < ctx_.robots.size(); ++i) {
      const bool ready = ctx_.next_batch[i] == serial;
      if (ready) std::swap(ctx_.robots[i].local, ctx_.robots[i].next);
      ctx_.local_ready[i] = ready;
    }
    std::fill(ctx_.world_ready.begin(), ctx_.world_ready.end(), 0);
  }
  void SetPath(std::size_t i, const RobotPath* path, std::size_t t_offset) {
    ctx_.path[i] = path;
    ctx_.t_offset[i] = t_offset;
    ctx_.motion_a[i] = nullptr;
  }
  // Robot i follows the straight motion a -> b over `timesteps` (t = 0..T).
  void SetMotion(std::size_t i, const float* a, const float* b, int timesteps) {
    ctx_.motion_a[i] = a;
    ctx_.motion_b[i] = b;
    ctx_.motion_timesteps = timesteps;
  }

  const SphereBatch& Local(std::size_t i) {
    if (!ctx_.local_ready[i]) {
      const RobotRuntime& r = ctx_.robots[i];
      float* q = ctx_.q_soa.data();
      PackStates(i, *bt_, q);
      if (next_ != nullptr) {
        float* q_next = ctx_.q_soa_next.data();
        PackStates(i, *next_, q_next);
        ComputeSpheresPair(*r.layout, q, q_next, r.local, r.next);
        ctx_.next_batch[i] = ctx_.batch_serial + 1;
      } else {
        RobotSpheresKernel(*r.layout, q, r.local->view());
      }
      ctx_.local_ready[i] = 1;
    }
    return *ctx_.robots[i].local;
  }

  // Robot i's configurations at the timesteps of bt, SoA, into q.
  void PackStates(std::size_t i, const BatchTimesteps& bt, float* q) const {
    const int dof = ctx_.robots[i].dof;
    if (ctx_.motion_a[i] != nullptr) {
      StraightMotionBatch(bt, dof, ctx_.motion_a[i], ctx_.motion_b[i], ctx_.motion_timesteps, q);
      return;
    }
    const RobotPath& p = *ctx_.path[i];
    const std::size_t off = ctx_.t_offset[i];
    PackCfgBatch(bt, dof, [&](std::size_t t) { return p.StateAt(off + t); }, q);
  }

  // Robot i's spheres in the world frame, mapped group by group as the
  // pair tests reach them (most groups of a robot are culled against the
  // other robot at the group-bound level, so mapping them all would be
  // wasted; the mapped ones have ToWorldKernel's bits).
  LazyWorldSpheres World(std::size_t i) {
    const RobotRuntime& r = ctx_.robots[i];
    LazyWorldSpheres w(r.X_WB, *r.layout, Local(i), r.world, ctx_.world_group_ready[i].data());
    if (!ctx_.world_ready[i]) {
      w.Compute();
      ctx_.world_ready[i] = 1;
    }
    return w;
  }

  // Robot i against the environment (in its base frame) and itself, the
  // environment first: a colliding state of a planner's edge far more
  // often hits an obstacle than the robot itself (README, Kernels).
  MB EnvironmentAndSelf(std::size_t i, bool early_exit) {
    const RobotRuntime& r = ctx_.robots[i];
    const SphereBatch& s = Local(i);
    MB hit = EnvironmentCollisionKernel(*r.layout, s, r.env_B, early_exit);
    if (early_exit && hit.AnyTrue()) return hit;
    hit |= SelfCollisionKernel(*r.layout, s, early_exit);
    return hit;
  }

  // Lanes where robot i's spheres, grown for a certified window (ctx.grown,
  // ctx.pair_pad: GrowForWindows), touch an obstacle or each other: a
  // lane not set is free at every timestep of its window.
  MB Uncertified(std::size_t i) {
    const RobotRuntime& r = ctx_.robots[i];
    const SphereBatch& s = Local(i);
    MB near = EnvironmentCollisionKernel(ctx_.grown, s, r.env_B, /*early_exit=*/false);
    if (near.AllTrue()) return near;
    near |= PaddedSelfCollisionKernel(*r.layout, s, ctx_.pair_pad.data(), /*early_exit=*/false);
    return near;
  }

  MB Pair(std::size_t i, std::size_t j, bool early_exit) {
    LazyWorldSpheres a = World(i);
    LazyWorldSpheres b = World(j);
    return RobotRobotCollisionKernel(*ctx_.robots[i].layout, a, *ctx_.robots[j].layout, b,
                                     early_exit);
  }

 private:
  MvContext& ctx_;
  const bool pair_fk_;
  const BatchTimesteps* bt_ = nullptr;
  const BatchTimesteps* next_ = nullptr;
};

// Batches are checked one by one, with the FK of batches 1 and 2, 3 and 4,
// ... paired (BatchWork): batch 0 alone, since an early-terminating check
// most often ends there, and a failing pair wastes at most its second half.
// The batch to pair with batch b, or nullptr.
const BatchTimesteps* PairedNext(Packing packing, std::size_t b, std::size_t num_batches,
                                 std::size_t t_max, BatchTimesteps* storage) {
  if (b % 2 == 0 || b + 1 >= num_batches) return nullptr;
  *storage = PackTimesteps(packing, b + 1, t_max);
  return storage;
}

uint64_t NumPairs(std::size_t n) { return n * (n - 1) / 2; }

// Alg. 1 over t_max timesteps of n robots whose state sources are set.
bool ValidateBatches(BatchWork& work, std::size_t n, std::size_t t_max, const MvOptions& o,
                     Effort* effort) {
  const std::size_t num_batches = NumBatches(t_max);
  const bool early = o.early_termination;
  uint64_t executed = 0;
  bool valid = true;

  auto finish = [&](bool result) {
    if (effort != nullptr) {
      effort->executed += executed;
      effort->available += t_max * ((o.check_environment ? n : 0) + NumPairs(n));
    }
    return result;
  };

  // Alg. 1 lines 3-9: hierarchical, all robot-obstacle checks first.
  BatchTimesteps next;
  if (o.order == MvOrder::kHierarchical && o.check_environment) {
    for (std::size_t b = 0; b < num_batches; ++b) {
      const BatchTimesteps bt = PackTimesteps(o.packing, b, t_max);
      work.Begin(bt, PairedNext(o.packing, b, num_batches, t_max, &next));
      for (std::size_t i = 0; i < n; ++i) {
        executed += bt.real_lanes;
        if (work.EnvironmentAndSelf(i, early).AnyTrue()) {
          if (early) return finish(false);
          valid = false;
        }
      }
    }
  }
  // Alg. 1 lines 10-23.
  for (std::size_t b = 0; b < num_batches; ++b) {
    const BatchTimesteps bt = PackTimesteps(o.packing, b, t_max);
    work.Begin(bt, PairedNext(o.packing, b, num_batches, t_max, &next));
    if (o.order == MvOrder::kCombined && o.check_environment) {
      for (std::size_t i = 0; i < n; ++i) {
        executed += bt.real_lanes;
        if (work.EnvironmentAndSelf(i, early).AnyTrue()) {
          if (early) return finish(false);
          valid = false;
        }
      }
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        executed += bt.real_lanes;
        if (work.Pair(i, j, early).AnyTrue()) {
          if (early) return finish(false);
          valid = false;
        }
      }
    }
  }
  return finish(valid);
}

bool MotionValidationImpl(MvContext& ctx, const PathSet& paths, const MvOptions& o,
                          Effort* effort) {
  BatchWork work(ctx);
  for (std::size_t i = 0; i < paths.size(); ++i) work.SetPath(i, &paths[i], 0);
  return ValidateBatches(work, paths.size(), MaxTimesteps(paths), o, effort);
}

// q_a, q_b: composite configurations (robot i at the sum of the dofs before it).
bool MotionValidationFromEndpointsImpl(MvContext& ctx, const float* q_a, const float* q_b,
                                       int timesteps, const MvOptions& o, Effort* effort) {
  BatchWork work(ctx);
  const std::size_t n = ctx.robots.size();
  std::size_t offset = 0;
  for (std::size_t i = 0; i < n; ++i) {
    work.SetMotion(i, q_a + offset, q_b + offset, timesteps);
    offset += static_cast<std::size_t>(ctx.robots[i].dof);
  }
  return ValidateBatches(work, n, static_cast<std::size_t>(timesteps) + 1, o, effort);
}

// Alg. 2. Linear packing: batch b holds timesteps bW .. bW + W - 1, and a
// padding lane repeats the last real timestep, so the lowest set lane of a
// pair's exact mask is that pair's earliest conflict within the batch.
bool FindFirstConflictImpl(MvContext& ctx, const PathSet& paths, Effort* effort,
                           Conflict* out) {
  const std::size_t n = paths.size();
  const std::size_t t_max = MaxTimesteps(paths);
  const std::size_t num_batches = NumBatches(t_max);
  uint64_t executed = 0;
  BatchWork work(ctx);
  for (std::size_t i = 0; i < n; ++i) work.SetPath(i, &paths[i], 0);
  auto finish = [&](bool found) {
    if (effort != nullptr) {
      effort->executed += executed;
      effort->available += t_max * NumPairs(n);
    }
    return found;
  };
  BatchTimesteps next;
  for (std::size_t b = 0; b < num_batches; ++b) {
    const BatchTimesteps bt = PackTimesteps(Packing::kLinear, b, t_max);
    const std::size_t t_batch_start = b * kBatchWidth;
    work.Begin(bt, PairedNext(Packing::kLinear, b, num_batches, t_max, &next));
    bool found = false;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        executed += bt.real_lanes;
        const int lane = work.Pair(i, j, /*early_exit=*/false).FirstSetLane();
        if (lane < 0) continue;
        const std::size_t t = bt.t[lane];
        // Pairs are visited in (i, j) order, so a strict < keeps the lowest
        // pair among those with the same earliest timestep.
        if (!found || t < out->t) {
          *out = {t, static_cast<int>(i), static_cast<int>(j)};
          found = true;
        }
        if (t == t_batch_start) return finish(true);  // nothing can be earlier
      }
    }
    if (found) return finish(true);
  }
  return finish(false);
}

// Rake over t_max timesteps of one robot whose state source is set:
// environment and self only.
bool ValidateRobotBatches(BatchWork& work, std::size_t robot, std::size_t t_max, Effort* effort) {
  uint64_t executed = 0;
  bool valid = true;
  const std::size_t num_batches = NumBatches(t_max);
  BatchTimesteps next;
  for (std::size_t b = 0; b < num_batches && valid; ++b) {
    const BatchTimesteps bt = PackTimesteps(Packing::kRake, b, t_max);
    work.Begin(bt, PairedNext(Packing::kRake, b, num_batches, t_max, &next));
    executed += bt.real_lanes;
    valid = work.EnvironmentAndSelf(robot, /*early_exit=*/true).NoneTrue();
  }
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += t_max;
  }
  return valid;
}

bool RobotMotionImpl(MvContext& ctx, std::size_t robot, const RobotPath& path,
                     Effort* effort) {
  BatchWork work(ctx);
  work.SetPath(robot, &path, 0);
  return ValidateRobotBatches(work, robot, path.size(), effort);
}

// Certified windows. The timesteps of a straight motion are cut into
// windows of kWindow consecutive ones; each window's middle timestep is
// checked with every sphere grown by how far it can move within the window
// (robots/internal/motion_bound.h) and each self pair's spheres kept apart
// by their relative reach. A window whose grown check is clear is free at
// all its timesteps, so they are not checked; the others are checked
// exactly (the middle one at once, on the same spheres; the rest in
// batches of their own). The windows are raked like timesteps. So the
// answer is the exact answer on every timestep (the growth has margins far
// above float rounding), while a motion with room to spare costs about one
// state in kWindow (README, "Certified windows").
constexpr std::size_t kWindowHalf = 1;
constexpr std::size_t kWindow = 2 * kWindowHalf + 1;
// Shorter motions are raked state by state: a batch or two either way.
constexpr std::size_t kMinCertifiedStates = 3 * kBatchWidth;
// Added to every growth (metres of C-space units of a point robot): covers
// the rounding of the states (~1e-6) and of the FK and the tests (~1e-6).
constexpr float kGrowthPad = 1e-4f;

// Sets ctx.grown and ctx.pair_pad for windows of robot i's straight motion
// a -> b over `timesteps`.
void GrowForWindows(MvContext& ctx, std::size_t i, const float* a, const float* b,
                    int timesteps) {
  const RobotLayout& L = *ctx.robots[i].layout;
  const std::size_t dof = L.dof;
  // Per joint, how far two timesteps of one window are apart: the ideal
  // kWindowHalf / T of the motion, plus the rounding of each state.
  float reach[kMaxRobotDof];
  const float per_step = static_cast<float>(kWindowHalf) / static_cast<float>(timesteps);
  for (std::size_t j = 0; j < dof; ++j) {
    reach[j] = std::abs(b[j] - a[j]) * per_step * 1.0001f + 2e-6f;
  }
  auto growth = [&](const float* coef) {
    float g = 0;
    for (std::size_t j = 0; j < dof; ++j) g += coef[j] * reach[j];
    return g * 1.001f + kGrowthPad;
  };
  ctx.grown = L;
  ctx.grown.sphere_radius = ctx.grown_sphere_radius.data();
  ctx.grown.group_radius = ctx.grown_group_radius.data();
  for (std::size_t g = 0; g < L.num_groups; ++g) {
    const float grow = growth(L.group_motion + g * dof);
    ctx.grown_group_radius[g] = L.group_radius[g] + grow;
    for (uint32_t k = L.group_begin[g]; k < L.group_begin[g + 1]; ++k) {
      ctx.grown_sphere_radius[k] = L.sphere_radius[k] + grow;
    }
  }
  for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
    ctx.pair_pad[p] = growth(L.pair_motion + p * dof);
  }
}

// Robot `robot` along its straight motion (set in work) of n_states
// timesteps, by certified windows (ctx.grown set).
bool ValidateRobotWindows(BatchWork& work, std::size_t robot, std::size_t n_states,
                          Effort* effort) {
  const std::size_t last = n_states - 1;
  const std::size_t windows = (n_states + kWindow - 1) / kWindow;
  const std::size_t num_batches = NumBatches(windows);
  uint64_t executed = 0;
  BatchTimesteps pending;  // timesteps of uncertified windows to check exactly
  std::size_t num_pending = 0;
  auto pending_free = [&]() {
    for (std::size_t lane = num_pending; lane < kBatchWidth; ++lane) {
      pending.t[lane] = pending.t[num_pending - 1];
    }
    pending.real_lanes = num_pending;
    executed += num_pending;
    num_pending = 0;
    work.Begin(pending);
    return work.EnvironmentAndSelf(robot, /*early_exit=*/true).NoneTrue();
  };
  bool valid = true;
  for (std::size_t b = 0; b < num_batches && valid; ++b) {
    const BatchTimesteps w = PackTimesteps(Packing::kRake, b, windows);
    BatchTimesteps middle = w;
    for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
      middle.t[lane] = std::min(w.t[lane] * kWindow + kWindowHalf, last);
    }
    work.Begin(middle);
    executed += middle.real_lanes;
    // The first batch's middles are checked exactly first: most failing
    // motions fail there, and the exact check stops at the first hit where
    // the grown one computes every lane.
    if (b == 0 && work.EnvironmentAndSelf(robot, /*early_exit=*/true).AnyTrue()) {
      valid = false;
      break;
    }
    uint64_t open = work.Uncertified(robot).Bits() & ((uint64_t{1} << middle.real_lanes) - 1);
    if (open == 0) continue;
    if (b != 0 && work.EnvironmentAndSelf(robot, /*early_exit=*/true).AnyTrue()) {
      valid = false;
      break;
    }
    for (; open != 0 && valid; open &= open - 1) {
      const std::size_t lane = static_cast<std::size_t>(__builtin_ctzll(open));
      const std::size_t first = w.t[lane] * kWindow;
      const std::size_t end = std::min(first + kWindow, n_states);
      for (std::size_t t = first; t < end && valid; ++t) {
        if (t == middle.t[lane]) continue;
        pending.t[num_pending++] = t;
        if (num_pending == kBatchWidth) valid = pending_free();
      }
    }
  }
  if (valid && num_pending > 0) valid = pending_free();
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += n_states;
  }
  return valid;
}

bool RobotMotionFromEndpointsImpl(MvContext& ctx, std::size_t robot, const float* q_a,
                                  const float* q_b, int timesteps, Effort* effort) {
  BatchWork work(ctx);
  work.SetMotion(robot, q_a, q_b, timesteps);
  const std::size_t n_states = static_cast<std::size_t>(timesteps) + 1;
  if (n_states >= kMinCertifiedStates && CertifiedWindows()) {
    GrowForWindows(ctx, robot, q_a, q_b, timesteps);
    return ValidateRobotWindows(work, robot, n_states, effort);
  }
  return ValidateRobotBatches(work, robot, n_states, effort);
}

// Prioritized MV: `robot`'s segment (its state k at timestep t0 + k) against
// higher-priority robots at the same timesteps, rake over the segment.
bool PrioritizedImpl(MvContext& ctx, std::size_t robot, const RobotPath& segment,
                     std::size_t t0, const int* others, const RobotPath* const* others_paths,
                     std::size_t num_others, bool check_environment, Effort* effort) {
  const std::size_t t_max = segment.size();
  BatchWork work(ctx);
  work.SetPath(robot, &segment, 0);
  for (std::size_t k = 0; k < num_others; ++k) work.SetPath(others[k], others_paths[k], t0);
  uint64_t executed = 0;
  bool valid = true;
  const std::size_t num_batches = NumBatches(t_max);
  BatchTimesteps next;
  for (std::size_t b = 0; b < num_batches && valid; ++b) {
    const BatchTimesteps bt = PackTimesteps(Packing::kRake, b, t_max);
    work.Begin(bt, PairedNext(Packing::kRake, b, num_batches, t_max, &next));
    if (check_environment) {
      executed += bt.real_lanes;
      if (work.EnvironmentAndSelf(robot, true).AnyTrue()) {
        valid = false;
        break;
      }
    }
    for (std::size_t k = 0; k < num_others && valid; ++k) {
      executed += bt.real_lanes;
      const std::size_t j = others[k];
      // Pair kernels take (lower, higher) index order so both orders of the
      // same robots cull and round identically.
      valid = (robot < j ? work.Pair(robot, j, true) : work.Pair(j, robot, true)).NoneTrue();
    }
  }
  if (effort != nullptr) {
    effort->executed += executed;
    effort->available += t_max * ((check_environment ? 1 : 0) + num_others);
  }
  return valid;
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {

namespace {
std::atomic<bool> certified_windows{true};
}  // namespace

void SetCertifiedWindows(bool on) { certified_windows.store(on, std::memory_order_relaxed); }
bool CertifiedWindows() { return certified_windows.load(std::memory_order_relaxed); }

HWY_EXPORT(MotionValidationImpl);
HWY_EXPORT(FindFirstConflictImpl);
HWY_EXPORT(RobotMotionImpl);
HWY_EXPORT(MotionValidationFromEndpointsImpl);
HWY_EXPORT(RobotMotionFromEndpointsImpl);
HWY_EXPORT(PrioritizedImpl);

namespace {

class VamrmpBackend final : public ValidationBackend {
 public:
  explicit VamrmpBackend(std::shared_ptr<const Team> team)
      : ValidationBackend(std::move(team)), ctx_(this->team()) {}

  std::string name() const override { return "vamrmp"; }

 protected:
  bool DoMotionValidation(const PathSet& paths, const MvOptions& options,
                          Effort* effort) override {
    return HWY_DYNAMIC_DISPATCH(MotionValidationImpl)(ctx_, paths, options, effort);
  }
  bool DoMotionValidationFromEndpoints(const float* q_a, const float* q_b, int timesteps,
                                       const MvOptions& options, Effort* effort) override {
    return HWY_DYNAMIC_DISPATCH(MotionValidationFromEndpointsImpl)(ctx_, q_a, q_b, timesteps,
                                                                   options, effort);
  }
  std::optional<Conflict> DoFindFirstConflict(const PathSet& paths, Effort* effort) override {
    Conflict c;
    if (!HWY_DYNAMIC_DISPATCH(FindFirstConflictImpl)(ctx_, paths, effort, &c)) {
      return std::nullopt;
    }
    return c;
  }
  bool DoRobotMotionValid(int robot, const RobotPath& path, Effort* effort) override {
    return HWY_DYNAMIC_DISPATCH(RobotMotionImpl)(ctx_, robot, path, effort);
  }
  bool DoRobotMotionValidFromEndpoints(int robot, const float* q_a, const float* q_b,
                                       int timesteps, Effort* effort) override {
    return HWY_DYNAMIC_DISPATCH(RobotMotionFromEndpointsImpl)(ctx_, robot, q_a, q_b, timesteps,
                                                              effort);
  }
  bool DoPrioritizedMotionValid(int robot, const RobotPath& segment, std::size_t t0,
                                absl::Span<const int> others,
                                absl::Span<const RobotPath* const> others_paths,
                                bool check_environment, Effort* effort) override {
    return HWY_DYNAMIC_DISPATCH(PrioritizedImpl)(ctx_, robot, segment, t0, others.data(),
                                                 others_paths.data(), others.size(),
                                                 check_environment, effort);
  }
  absl::StatusOr<std::unique_ptr<ValidationBackend>> DoForTeam(
      std::shared_ptr<const Team> team) const override {
    return std::unique_ptr<ValidationBackend>(std::make_unique<VamrmpBackend>(std::move(team)));
  }

 private:
  primitives_internal::MvContext ctx_;
};

}  // namespace

std::unique_ptr<ValidationBackend> MakeVamrmpBackend(std::shared_ptr<const Team> team) {
  return std::make_unique<VamrmpBackend>(std::move(team));
}

}  // namespace vamrmp
#endif  // HWY_ONCE
