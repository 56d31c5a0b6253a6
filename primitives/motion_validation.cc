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
#include "robots/internal/collision_pair.h"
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
// Where the FK of two batches costs less than two (RobotRuntime::pair_fk:
// in one pass, AVX-512 at 8 lanes, on a CPU where that was measured to be
// faster), a robot's FK also computes the next batch's when the loop names
// it, and that batch then starts with it.
class BatchWork {
 public:
  // A call's own number, so a next batch an earlier call computed (and
  // then stopped before) never passes for one of this call's.
  explicit BatchWork(MvContext& ctx) : ctx_(ctx), call_(++ctx.call_serial) {}

  // Starts a batch: robot i takes its states at `t_offset[i] + bt.t[lane]`
  // from `paths[i]` (padded). Nothing is computed until asked for. `next`:
  // a batch the loop checks later, if its FK may be paired with this one's
  // (the same bits either way); batches begun in between (the certified
  // windows' exact checks) compute their own.
  void Begin(const BatchTimesteps& bt, const BatchTimesteps* next = nullptr) {
    bt_ = &bt;
    next_ = next;
    for (std::size_t i = 0; i < ctx_.robots.size(); ++i) {
      const bool ready = ctx_.next_call[i] == call_ && SameTimesteps(ctx_.next_timesteps[i], bt);
      if (ready) {
        std::swap(ctx_.robots[i].local, ctx_.robots[i].next);
        ctx_.next_call[i] = 0;  // used up: `next` holds old spheres now
      }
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
      if (next_ != nullptr && r.pair_fk) {
        float* q_next = ctx_.q_soa_next.data();
        PackStates(i, *next_, q_next);
        ComputeSpheresPair(*r.layout, q, q_next, r.local, r.next);
        ctx_.next_call[i] = call_;
        ctx_.next_timesteps[i] = *next_;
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
    LaneStates states;
    for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
      states[lane] = p.StateAt(off + bt.t[lane]);
    }
    PackCfgBatch(states, dof, q);
  }

  // Robot i's spheres in the world frame, mapped group by group as the
  // pair tests reach them (most groups of a robot are culled against the
  // other robot at the group-bound level, so mapping them all would be
  // wasted; the mapped ones have ToWorldKernel's bits).
  LazyWorldSpheres World(std::size_t i) {
    const RobotRuntime& r = ctx_.robots[i];
    // With grown bounds the lane bounds hold the grown spheres (bounds are
    // only culling, so larger ones serve the exact tests as well).
    const RobotLayout& L = grown_bounds_ ? ctx_.growth[level_].grown[i] : *r.layout;
    LazyWorldSpheres w(r.X_WB, L, Local(i), r.world, ctx_.world_group_ready[i].data());
    if (!ctx_.world_ready[i]) {
      w.Compute();
      ctx_.world_ready[i] = 1;
    }
    return w;
  }

  // Robot i against the environment (in its base frame) and itself, the
  // environment first (EnvironmentAndSelfKernel): a colliding state of a
  // planner's edge far more often hits an obstacle than the robot itself
  // (README, Kernels).
  MB EnvironmentAndSelf(std::size_t i, bool early_exit) {
    const RobotRuntime& r = ctx_.robots[i];
    return EnvironmentAndSelfKernel(*r.layout, Local(i), r.env_B, early_exit);
  }

  // The hierarchical order's first loop (ValidateBatches), where nothing
  // else of a batch needs a robot's spheres: robot i against the
  // environment and itself at the current batch, as EnvironmentAndSelf,
  // and, where the robot has a one-pass check (MvContext::OnePassBatch) and
  // `ahead` is the batch paired with this one, at that batch too, in one
  // pass of 2 x kBatchWidth lanes (on Zen 5 0.78x the time of the paired
  // FK and two 8-lane checks: README, Kernels); robot i is then skipped
  // when that batch's turn comes. Whether a lane hit (with early_exit: one
  // of either batch, or none iff both are free), and the lanes checked
  // into *lanes. Call StartAhead() before the loop.
  void StartAhead() { std::fill(ctx_.checked_ahead.begin(), ctx_.checked_ahead.end(), 0); }
  bool EnvironmentAndSelfAhead(std::size_t i, const BatchTimesteps* ahead, bool early_exit,
                               std::size_t* lanes) {
    if (ctx_.checked_ahead[i]) {
      ctx_.checked_ahead[i] = 0;
      *lanes = 0;
      return false;
    }
    const RobotRuntime& r = ctx_.robots[i];
    BasicSphereBatch<2 * kBatchWidth>* both = ahead != nullptr ? ctx_.OnePassBatch(i) : nullptr;
    if (both != nullptr) {
      float* q = ctx_.q_soa.data();
      float* q_ahead = ctx_.q_soa_next.data();
      PackStates(i, *bt_, q);
      PackStates(i, *ahead, q_ahead);
      uint32_t mask;
      if (robots_internal::StateCollisionMaskOnePass(*r.layout, q, q_ahead, r.env_B, early_exit,
                                                     both, &mask)) {
        ctx_.checked_ahead[i] = 1;
        *lanes = bt_->real_lanes + ahead->real_lanes;
        return mask != 0;
      }
    }
    *lanes = bt_->real_lanes;
    return EnvironmentAndSelf(i, early_exit).AnyTrue();
  }

  // Certified windows: from now on World() computes lane bounds for the
  // spheres grown for windows of `level` (ctx.growth[level], set for every
  // robot the call involves), and Uncertified checks those windows,
  // starting with the current batch.
  void UseGrownBounds(MvContext::WindowLevel level) {
    grown_bounds_ = true;
    level_ = level;
    std::fill(ctx_.world_ready.begin(), ctx_.world_ready.end(), 0);
  }

  // Lanes where robot i's spheres, grown for the level's windows (its
  // grown layout and pair pads), touch an obstacle or each other; a lane
  // not set is free throughout its window.
  MB Uncertified(std::size_t i) {
    const RobotRuntime& r = ctx_.robots[i];
    const MvContext::WindowGrowth& g = ctx_.growth[level_];
    const SphereBatch& s = Local(i);
    MB near = EnvironmentCollisionKernel(g.grown[i], s, r.env_B, /*early_exit=*/false);
    if (near.AllTrue()) return near;
    near |= PaddedSelfCollisionKernel(*r.layout, s, g.pair_pad[i].data(), /*early_exit=*/false);
    return near;
  }
  // The same for robots i < j, both grown.
  MB UncertifiedPair(std::size_t i, std::size_t j) {
    const MvContext::WindowGrowth& g = ctx_.growth[level_];
    LazyWorldSpheres a = World(i);
    LazyWorldSpheres b = World(j);
    return RobotRobotCollisionKernel(g.grown[i], a, g.grown[j], b, /*early_exit=*/false);
  }

  MB Pair(std::size_t i, std::size_t j, bool early_exit) {
    LazyWorldSpheres a = World(i);
    LazyWorldSpheres b = World(j);
    return RobotRobotCollisionKernel(*ctx_.robots[i].layout, a, *ctx_.robots[j].layout, b,
                                     early_exit);
  }

 private:
  static bool SameTimesteps(const BatchTimesteps& a, const BatchTimesteps& b) {
    return a.real_lanes == b.real_lanes && a.t == b.t;
  }

  MvContext& ctx_;
  const uint64_t call_;
  const BatchTimesteps* bt_ = nullptr;
  const BatchTimesteps* next_ = nullptr;
  bool grown_bounds_ = false;
  MvContext::WindowLevel level_ = MvContext::kFine;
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

// Certified windows. The timesteps are cut into windows of a few
// consecutive ones; each window's middle timestep is checked with every
// sphere grown by how far it can move within the window (the motion bounds
// of robots/internal/motion_bound.h times the joints' reach there), each
// self pair kept apart by its spheres' relative reach, and robot pairs by
// both robots' growth. A window whose grown checks are all clear is free at
// all its timesteps, so they are not checked; the others are checked
// exactly for the relations their grown checks left open (the middles at
// once, on the same spheres; the rest in batches of their own). The
// windows are raked like timesteps, and the first batch's middles are
// checked exactly before anything is grown: most failing
// motions fail there, and the exact check stops at the first hit where the
// grown one computes every lane. The growth carries margins far above
// float rounding, so the answer is the one of checking every timestep; a
// motion with room to spare costs about one state per window (README,
// "Certified windows").
//
// One robot's straight motions of at least a batch of coarse windows have
// two levels: the raked windows are coarse ones of three fine windows each
// (21 timesteps), grown three times as much; a coarse window left open
// checks its three fine windows grown (a batch of fine middles at a time),
// and only a fine window left open checks its other timesteps exactly. The
// first batch is still the fine windows' first batch of middles, exactly.
// In the single-robot cage queries this checks 196 states per query
// instead of 266 and a random motion in two thirds of the instructions;
// MotionBenchMaker's families are level. Teams keep one level: with their
// windows of 9, Composite RRT-C on the 4-Panda cage took 16% more
// instructions, and with fine windows of 5 it was 6% fewer but no faster.
//
// Half-widths (a window holds 2 h + 1 timesteps), chosen by measurement
// (README, "Certified windows"): 7 for one robot alone, where obstacles are
// close and a wider window is certified less often (9 checked more states
// on the MotionBenchMaker shelves and boxes), 9 for a team, whose robot
// pairs have room to spare more often and cost more per batch.
constexpr std::size_t kRobotWindowHalf = 3;
constexpr std::size_t kTeamWindowHalf = 4;
// Fine windows per coarse window, where a motion has two levels.
constexpr std::size_t kFinePerCoarse = 3;
// Shorter motions are raked state by state: a batch or two either way.
constexpr std::size_t kMinCertifiedStates = 3 * kBatchWidth;
// Added to every growth (metres; C-space units of a point robot): covers
// the rounding of the states (~1e-6) and of the FK and the tests (~1e-6).
constexpr float kGrowthPad = 1e-4f;

bool UseWindows(std::size_t t_max) { return t_max >= kMinCertifiedStates && CertifiedWindows(); }

void ClearRelations(MvContext& ctx) {
  ctx.window_relations.clear();
  ctx.window_relations_of = MvContext::kWindowOther;
}

// Per joint of a straight motion a -> b over `timesteps`, how far two
// timesteps of a window of half-width `half` are apart: half / T of the
// motion, plus the rounding of each state.
void ReachFromEndpoints(const float* a, const float* b, std::size_t dof, int timesteps,
                        std::size_t half, float* reach) {
  const float per_step = static_cast<float>(half) / static_cast<float>(timesteps);
  for (std::size_t j = 0; j < dof; ++j) {
    reach[j] = std::abs(b[j] - a[j]) * per_step * 1.0001f + 2e-6f;
  }
}

// The same from robot i's path (its state source in ctx): per joint, the
// largest difference between a window's middle and its other timesteps,
// over the batch's windows `w` (middles `middle`, `width` timesteps each,
// t_max in all), raised into reach[] (so the growth never shrinks within a
// call). Returns whether any entry rose. Vectorised over the joints,
// kBatchWidth at a time (|a - b| and max are exact, so the values are the
// scalar loop's): read state by state, it had cost about as much as the FK
// of the window's middle.
bool RaiseReachFromPath(const MvContext& ctx, std::size_t i, const BatchTimesteps& w,
                        const BatchTimesteps& middle, std::size_t width, std::size_t t_max,
                        float* reach) {
  const std::size_t dof = static_cast<std::size_t>(ctx.robots[i].dof);
  const RobotPath& path = *ctx.path[i];
  const std::size_t off = ctx.t_offset[i];
  const float* const end_of_states = path.states().data() + path.states().size();
  bool rose = false;
  for (std::size_t j0 = 0; j0 < dof; j0 += kBatchWidth) {
    const std::size_t n = std::min(kBatchWidth, dof - j0);  // real joints in this chunk
    // Joints j0.. of a state; the lanes past n hold the next state's (or,
    // past the path's storage, zeros) and are never stored.
    auto joints = [&](const float* state) {
      if (state + j0 + kBatchWidth <= end_of_states) return FB::Load(state + j0);
      HWY_ALIGN float tmp[kBatchWidth] = {};
      std::copy(state + j0, end_of_states, tmp);
      return FB::Load(tmp);
    };
    HWY_ALIGN float before[kBatchWidth] = {};
    std::copy(reach + j0, reach + j0 + n, before);
    const FB r0 = FB::Load(before);
    FB r = r0;
    for (std::size_t lane = 0; lane < middle.real_lanes; ++lane) {
      const FB m = joints(path.StateAt(off + middle.t[lane]));
      const std::size_t first = w.t[lane] * width;
      const std::size_t last = std::min(first + width, t_max);
      for (std::size_t t = first; t < last; ++t) r = Max(r, Abs(joints(path.StateAt(off + t)) - m));
    }
    HWY_ALIGN float after[kBatchWidth];
    r.Store(after);
    for (std::size_t k = 0; k < n; ++k) {
      rose |= after[k] > before[k];
      reach[j0 + k] = after[k];
    }
  }
  return rose;
}

// Sets robot i's grown layout and pair pads of `level` for windows whose
// timesteps are at most reach[j] apart in joint j. Each group's growth and
// each pair's pad is sum_j coef[j] reach[j] in joint order, times 1.001,
// plus kGrowthPad: a batch of items at a time over the transposed
// coefficients (MvContext::motion_t), the scalar sum's operations in its
// order (no FMA), so the bits of a loop item by item.
void Grow(MvContext& ctx, MvContext::WindowLevel level, std::size_t i, const float* reach) {
  MvContext::WindowGrowth& out = ctx.growth[level];
  const RobotLayout& L = *ctx.robots[i].layout;
  const std::vector<float>& motion_t = ctx.motion_t[i];
  const std::size_t width = motion_t.size() / L.dof;
  const float* coef = motion_t.data();
  float* grow = ctx.item_growth.data();
  for (std::size_t k = 0; k < width; k += kBatchWidth) {
    FB g = FB::Zero();
    for (std::size_t j = 0; j < L.dof; ++j) {
      g = g + FB::Load(coef + j * width + k) * FB::Broadcast(reach[j]);
    }
    (g * FB::Broadcast(1.001f) + FB::Broadcast(kGrowthPad)).Store(grow + k);
  }
  float* sphere_radius = out.sphere_radius[i].data();
  float* group_radius = out.group_radius[i].data();
  for (std::size_t g = 0; g < L.num_groups; ++g) {
    group_radius[g] = L.group_radius[g] + grow[g];
    for (uint32_t k = L.group_begin[g]; k < L.group_begin[g + 1]; ++k) {
      sphere_radius[k] = L.sphere_radius[k] + grow[g];
    }
  }
  std::copy(grow + L.num_groups, grow + L.num_groups + L.num_self_pairs, out.pair_pad[i].data());
}

// Early-terminating validation of t_max timesteps by certified windows:
// the relations in ctx.window_relations, in their order; the robots' state
// sources set in work. Effort: each (timestep, relation) counts once,
// whether checked grown or exactly.
bool ValidateWindows(BatchWork& work, MvContext& ctx, std::size_t t_max, Effort* effort) {
  const std::vector<std::pair<std::size_t, std::size_t>>& rel = ctx.window_relations;
  const std::size_t relations = rel.size();
  bool team = false;
  for (const auto& [i, j] : rel) team |= i != j;
  // Straight motions grow once, from their endpoints; paths as their
  // batches need, from their states (ctx.window_reach holds each path
  // robot's reach so far).
  bool straight = true;
  for (const auto& [i, j] : rel) {
    straight &= ctx.motion_a[i] != nullptr && ctx.motion_a[j] != nullptr;
  }
  const std::size_t half = team ? kTeamWindowHalf : kRobotWindowHalf;
  const std::size_t width = 2 * half + 1;
  // Two levels (straight motions long enough to fill a batch of coarse
  // windows): the raked windows are coarse ones of three fine windows; a
  // coarse window left open checks its fine windows grown, and only those
  // left open check their other timesteps exactly.
  const bool two_level = !team && straight && t_max >= kBatchWidth * kFinePerCoarse * width;
  const std::size_t top_width = two_level ? kFinePerCoarse * width : width;
  const std::size_t top_half = (top_width - 1) / 2;
  const MvContext::WindowLevel top = two_level ? MvContext::kCoarse : MvContext::kFine;
  uint64_t executed = 0;
  auto finish = [&](bool valid) {
    if (effort != nullptr) {
      effort->executed += executed;
      effort->available += t_max * relations;
    }
    return valid;
  };
  // Per relation: the lanes of the current middles its grown check left
  // open, and whether the pending batch must check it.
  std::vector<uint32_t>& rel_open = ctx.window_open;
  std::vector<uint8_t>& need = ctx.window_need;
  rel_open.assign(relations, 0);
  need.assign(relations, 0);
  // Exact checks of the batch begun, relation by relation in order, of the
  // relations `wanted` says (those from `counted` on are counted as
  // effort): true at the first hit.
  auto hit = [&](std::size_t lanes, std::size_t counted, auto wanted) {
    for (std::size_t r = 0; r < relations; ++r) {
      if (!wanted(r)) continue;
      if (r >= counted) executed += lanes;
      const auto [i, j] = rel[r];
      if ((i == j ? work.EnvironmentAndSelf(i, true) : work.Pair(i, j, true)).AnyTrue()) {
        return true;
      }
    }
    return false;
  };
  auto every = [](std::size_t) { return true; };
  // Grown checks of the batch begun, relation by relation, into open[r]
  // (the lanes left open among lanes(r), all within `wanted`); relations
  // reached once every wanted lane is open are not grown but left open.
  // Returns the union; *reached: the relations reached before that.
  auto grown_checks = [&](auto lanes, uint32_t wanted, uint32_t* open, std::size_t* reached) {
    uint32_t any = 0;
    std::size_t r = 0;
    for (; r < relations && any != wanted; ++r) {
      open[r] = 0;
      if (lanes(r) == 0) continue;
      const auto [i, j] = rel[r];
      open[r] = (i == j ? work.Uncertified(i) : work.UncertifiedPair(i, j)).Bits() & lanes(r);
      any |= open[r];
    }
    *reached = r;
    for (; r < relations; ++r) open[r] = lanes(r);  // every lane open already: not grown
    return any;
  };
  BatchTimesteps pending;  // timesteps of uncertified windows
  std::size_t num_pending = 0;
  // The pending batch also checks the relations `open` leaves open in `lane`.
  auto add_need = [&](const uint32_t* open, std::size_t lane) {
    for (std::size_t r = 0; r < relations; ++r) need[r] |= (open[r] >> lane) & 1u;
  };
  auto pending_hit = [&]() {
    for (std::size_t lane = num_pending; lane < kBatchWidth; ++lane) {
      pending.t[lane] = pending.t[num_pending - 1];
    }
    pending.real_lanes = num_pending;
    num_pending = 0;
    work.Begin(pending);
    const bool h = hit(pending.real_lanes, 0, [&](std::size_t r) { return need[r] != 0; });
    std::fill(need.begin(), need.end(), 0);
    return h;
  };
  // Window [first, min(first + w, t_max)) left open by `open` in `lane`:
  // its timesteps other than `middle` into the pending batch; true at the
  // first hit there.
  auto pend_window = [&](std::size_t first, std::size_t w, std::size_t middle, const uint32_t* open,
                         std::size_t lane) {
    const std::size_t end = std::min(first + w, t_max);
    add_need(open, lane);
    for (std::size_t t = first; t < end; ++t) {
      if (t == middle) continue;
      pending.t[num_pending++] = t;
      if (num_pending == kBatchWidth) {
        if (pending_hit()) return true;
        add_need(open, lane);  // the window's remaining timesteps
      }
    }
    return false;
  };
  // Each level grows when it is first checked (most motions that pass
  // their first batch never need the fine level).
  bool grown[2] = {false, false};
  auto grow = [&](MvContext::WindowLevel level) {
    if (!grown[MvContext::kFine] && !grown[MvContext::kCoarse]) {  // the call's robots, once
      ctx.window_robots.clear();
      for (const auto& [i, j] : rel) {
        ctx.window_robots.push_back(i);
        ctx.window_robots.push_back(j);
      }
      std::sort(ctx.window_robots.begin(), ctx.window_robots.end());
      ctx.window_robots.erase(std::unique(ctx.window_robots.begin(), ctx.window_robots.end()),
                              ctx.window_robots.end());
    }
    for (const std::size_t i : ctx.window_robots) {
      float* reach = ctx.window_reach[i].data();
      if (straight) {
        ReachFromEndpoints(ctx.motion_a[i], ctx.motion_b[i], ctx.robots[i].dof,
                           ctx.motion_timesteps, level == top ? top_half : half, reach);
      } else {
        std::fill(ctx.window_reach[i].begin(), ctx.window_reach[i].end(), 0.0f);
      }
      Grow(ctx, level, i, reach);
    }
    grown[level] = true;
  };
  // Two levels: the first batch's middles (below), counted there.
  std::size_t first_middles[kBatchWidth];
  std::size_t num_first = 0;
  auto first_counted = [&](std::size_t t) {
    return std::find(first_middles, first_middles + num_first, t) != first_middles + num_first;
  };
  // Two levels: the fine windows of open coarse ones, a batch of middles at
  // a time; per relation, the lanes that check it (their coarse window's
  // open relations) and those left open. A fine middle already counted (its
  // coarse window's, or one of the first batch's below) is not counted
  // again.
  std::vector<uint32_t>& fine_lanes = ctx.fine_lanes;
  std::vector<uint32_t>& fine_open = ctx.fine_open;
  fine_lanes.assign(two_level ? relations : 0, 0);
  fine_open.assign(two_level ? relations : 0, 0);
  BatchTimesteps fine;  // middles of fine windows
  std::size_t fine_first[kBatchWidth];
  uint32_t fine_seen = 0;  // lanes whose middle is counted already
  std::size_t num_fine = 0;
  auto fine_hit = [&]() {
    const std::size_t lanes = num_fine;
    for (std::size_t lane = lanes; lane < kBatchWidth; ++lane) fine.t[lane] = fine.t[lanes - 1];
    fine.real_lanes = lanes;
    num_fine = 0;
    if (!grown[MvContext::kFine]) grow(MvContext::kFine);
    work.UseGrownBounds(MvContext::kFine);
    work.Begin(fine);
    // Each (fine middle, relation) counted once, grown or left open for
    // the exact check below.
    const uint32_t fresh = ((uint32_t{1} << lanes) - 1) & ~fine_seen;
    uint32_t wanted = 0;
    for (const uint32_t l : fine_lanes) wanted |= l;
    std::size_t reached;
    uint32_t open = grown_checks([&](std::size_t r) { return fine_lanes[r]; }, wanted,
                                 fine_open.data(), &reached);
    for (std::size_t r = 0; r < relations; ++r) {
      executed += static_cast<uint64_t>(__builtin_popcount(fine_lanes[r] & fresh));
    }
    std::fill(fine_lanes.begin(), fine_lanes.end(), 0);
    fine_seen = 0;
    bool h = false;
    if (open != 0) {
      // The open middles exactly, all lanes, for each relation some lane
      // left open (the coarse middles among them are checked only here).
      h = hit(lanes, relations, [&](std::size_t r) { return fine_open[r] != 0; });
      for (; !h && open != 0; open &= open - 1) {
        const std::size_t lane = static_cast<std::size_t>(__builtin_ctz(open));
        h = pend_window(fine_first[lane], width, fine.t[lane], fine_open.data(), lane);
      }
    }
    work.UseGrownBounds(top);
    return h;
  };
  // Coarse window `lane` (first timestep `first`, middle `middle`) left
  // open by rel_open: its fine windows into the fine batch; true at the
  // first hit.
  auto add_fine = [&](std::size_t first, std::size_t middle, std::size_t lane) {
    for (std::size_t k = 0; k < kFinePerCoarse; ++k) {
      const std::size_t f = first + k * width;
      if (f >= t_max) break;
      const std::size_t m = std::min(f + half, t_max - 1);
      fine.t[num_fine] = m;
      fine_first[num_fine] = f;
      if (m == middle || first_counted(m)) fine_seen |= uint32_t{1} << num_fine;
      for (std::size_t r = 0; r < relations; ++r) {
        fine_lanes[r] |= ((rel_open[r] >> lane) & 1u) << num_fine;
      }
      if (++num_fine == kBatchWidth && fine_hit()) return true;
    }
    return false;
  };
  const std::size_t windows = (t_max + top_width - 1) / top_width;
  const std::size_t num_batches = NumBatches(windows);
  // The middles of windows w (of `w_width` timesteps, middle offset `h`).
  auto middles_of = [&](const BatchTimesteps& w, std::size_t w_width, std::size_t h) {
    BatchTimesteps middle = w;
    for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
      middle.t[lane] = std::min(w.t[lane] * w_width + h, t_max - 1);
    }
    return middle;
  };
  // Two levels: the first batch is the fine windows' first (raked) batch
  // of middles, checked exactly, as with fine windows alone: a motion that
  // fails most often fails there (the coarse windows' first batch let 40%
  // more of MotionBenchMaker's bookshelf motions past it).
  if (two_level) {
    const BatchTimesteps middle =
        middles_of(PackTimesteps(Packing::kRake, 0, (t_max + width - 1) / width), width, half);
    num_first = middle.real_lanes;
    std::copy(middle.t.begin(), middle.t.begin() + num_first, first_middles);
    work.Begin(middle);
    if (hit(middle.real_lanes, 0, every)) return finish(false);
  }
  // Two levels: the coarse windows' grown checks so far, and whether they
  // pay (else every coarse window goes to its fine ones unchecked).
  std::size_t coarse_checked = 0, coarse_open = 0;
  bool coarse_pays = true;
  // The middles' FK is paired as ValidateBatches pairs batches.
  BatchTimesteps next_windows, next_middles;
  for (std::size_t b = 0; b < num_batches; ++b) {
    const BatchTimesteps w = PackTimesteps(Packing::kRake, b, windows);
    const BatchTimesteps middle = middles_of(w, top_width, top_half);
    const BatchTimesteps* next = PairedNext(Packing::kRake, b, num_batches, windows, &next_windows);
    if (next != nullptr) next_middles = middles_of(*next, top_width, top_half);
    work.Begin(middle, next != nullptr ? &next_middles : nullptr);
    const std::size_t lanes = middle.real_lanes;
    // Middles to count (two levels: those not in the first batch).
    std::size_t fresh = lanes;
    if (two_level) {
      for (std::size_t lane = 0; lane < lanes; ++lane) fresh -= first_counted(middle.t[lane]);
    }
    std::size_t counted = 0;  // relations of the middles counted as effort
    if (b == 0 && !two_level) {
      if (hit(lanes, 0, every)) return finish(false);
      counted = relations;
    }
    if (!grown[top]) {
      grow(top);
      work.UseGrownBounds(top);
    }
    if (!straight) {
      for (const std::size_t i : ctx.window_robots) {
        float* reach = ctx.window_reach[i].data();
        if (RaiseReachFromPath(ctx, i, w, middle, width, t_max, reach)) {
          Grow(ctx, MvContext::kFine, i, reach);
        }
      }
    }
    const uint32_t real = (uint32_t{1} << lanes) - 1;
    uint32_t open = real;
    if (coarse_pays) {
      std::size_t reached;
      open = grown_checks([&](std::size_t) { return real; }, real, rel_open.data(), &reached);
      if (reached > counted) executed += (reached - counted) * fresh, counted = reached;
    } else {
      std::fill(rel_open.begin(), rel_open.end(), real);  // not grown: every lane open
    }
    if (two_level && coarse_pays) {
      // A coarse window saves two fine ones where it is certified and adds
      // one where not: past two in three left open, the fine ones alone
      // cost less (obstacle-dense scenes; MotionBenchMaker's bookshelves).
      coarse_checked += lanes;
      coarse_open += static_cast<std::size_t>(__builtin_popcount(open));
      coarse_pays = 3 * coarse_open <= 2 * coarse_checked;
    }
    if (open == 0) continue;
    // (With two levels the middles of relations not grown here are checked
    // as their centre fine windows' middles, which count as these.)
    if (two_level) executed += (relations - counted) * fresh;
    // Only what a grown check left open needs an exact one: the middles
    // (b = 0: done above) and the other timesteps of the open windows. With
    // two levels, the open windows' fine windows are checked grown first,
    // and their middles (this middle among them) exactly where left open.
    if (b != 0 && !two_level &&
        hit(lanes, counted, [&](std::size_t q) { return rel_open[q] != 0; })) {
      return finish(false);
    }
    for (; open != 0; open &= open - 1) {
      const std::size_t lane = static_cast<std::size_t>(__builtin_ctz(open));
      const std::size_t first = w.t[lane] * top_width;
      if (two_level ? add_fine(first, middle.t[lane], lane)
                    : pend_window(first, width, middle.t[lane], rel_open.data(), lane)) {
        return finish(false);
      }
    }
  }
  if (num_fine > 0 && fine_hit()) return finish(false);
  if (num_pending > 0 && pending_hit()) return finish(false);
  return finish(true);
}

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

  // Alg. 1 lines 3-9: hierarchical, all robot-obstacle checks first (a
  // robot's batches 1 and 2, 3 and 4, ... in one pass where it has one).
  BatchTimesteps next;
  if (o.order == MvOrder::kHierarchical && o.check_environment) {
    work.StartAhead();
    for (std::size_t b = 0; b < num_batches; ++b) {
      const BatchTimesteps bt = PackTimesteps(o.packing, b, t_max);
      const BatchTimesteps* ahead = PairedNext(o.packing, b, num_batches, t_max, &next);
      work.Begin(bt, ahead);
      for (std::size_t i = 0; i < n; ++i) {
        std::size_t lanes;
        const bool hit = work.EnvironmentAndSelfAhead(i, ahead, early, &lanes);
        executed += lanes;
        if (hit) {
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

// Alg. 1 by certified windows where the options allow it (combined, rake,
// early-terminating: what the planners ask), else ValidateBatches.
bool Validate(BatchWork& work, MvContext& ctx, std::size_t t_max, const MvOptions& o,
              Effort* effort) {
  const std::size_t n = ctx.robots.size();
  if (o.order == MvOrder::kCombined && o.packing == Packing::kRake && o.early_termination &&
      UseWindows(t_max)) {
    // The whole team's relations, listed once for the calls that follow,
    // robot by robot: robot j against the environment, then against each
    // robot before it. So a failing first batch stops after the FK of the
    // robots it reached (Alg. 1 would compute every robot's FK and
    // environment check first; in a crowded team a pair of the first robots
    // usually collides).
    const auto wanted = o.check_environment ? MvContext::kWindowTeam : MvContext::kWindowTeamPairs;
    if (ctx.window_relations_of != wanted) {
      ClearRelations(ctx);
      for (std::size_t j = 0; j < n; ++j) {
        if (o.check_environment) ctx.window_relations.emplace_back(j, j);
        for (std::size_t i = 0; i < j; ++i) ctx.window_relations.emplace_back(i, j);
      }
      ctx.window_relations_of = wanted;
    }
    return ValidateWindows(work, ctx, t_max, effort);
  }
  return ValidateBatches(work, n, t_max, o, effort);
}

bool MotionValidationImpl(MvContext& ctx, const PathSet& paths, const MvOptions& o,
                          Effort* effort) {
  BatchWork work(ctx);
  for (std::size_t i = 0; i < paths.size(); ++i) work.SetPath(i, &paths[i], 0);
  return Validate(work, ctx, MaxTimesteps(paths), o, effort);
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
  return Validate(work, ctx, static_cast<std::size_t>(timesteps) + 1, o, effort);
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

// One robot's t_max timesteps (its state source set in work): by certified
// windows where they apply, else raked state by state.
bool ValidateRobot(BatchWork& work, MvContext& ctx, std::size_t robot, std::size_t t_max,
                   Effort* effort) {
  if (UseWindows(t_max)) {
    ClearRelations(ctx);
    ctx.window_relations.emplace_back(robot, robot);
    return ValidateWindows(work, ctx, t_max, effort);
  }
  return ValidateRobotBatches(work, robot, t_max, effort);
}

bool RobotMotionImpl(MvContext& ctx, std::size_t robot, const RobotPath& path,
                     Effort* effort) {
  BatchWork work(ctx);
  work.SetPath(robot, &path, 0);
  return ValidateRobot(work, ctx, robot, path.size(), effort);
}

bool RobotMotionFromEndpointsImpl(MvContext& ctx, std::size_t robot, const float* q_a,
                                  const float* q_b, int timesteps, Effort* effort) {
  BatchWork work(ctx);
  work.SetMotion(robot, q_a, q_b, timesteps);
  return ValidateRobot(work, ctx, robot, static_cast<std::size_t>(timesteps) + 1, effort);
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
  if (UseWindows(t_max)) {
    ClearRelations(ctx);
    if (check_environment) ctx.window_relations.emplace_back(robot, robot);
    for (std::size_t k = 0; k < num_others; ++k) {
      const std::size_t j = others[k];
      ctx.window_relations.emplace_back(std::min(robot, j), std::max(robot, j));
    }
    return ValidateWindows(work, ctx, t_max, effort);
  }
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
