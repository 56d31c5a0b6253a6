// ARC, adaptive robot coordination (paper Sec. III-C; Solis et al. 2024):
// every robot planned alone with single-robot RRT-Connect, then a loop of
// FindFirstConflict (Alg. 2) on all paths and local repairs: a conflict
// (t, i, j) becomes a subproblem of the conflicting robots over a time window
// around t, solved with Composite RRT-C whose edges MotionValidation (Alg. 1,
// check_environment = true) validates on the sub-team of those robots, and
// the local solution is spliced into the paths.
//
//   std::unique_ptr<Planner> arc = *MakePlanner("arc", *DefaultPlannerParams("arc", "cage"));
//   PlanResult r = arc->Plan({team, start, goal}, options, *backend);
//   r.stats.counters.at("subproblems");                  // see "Statistics" below
//
// The single-robot paths and every local solution are shortcut
// (shortcut_attempts random shortcuts, validated like the path itself).
//
// A subproblem (robots R, half-width w, window [lo, hi]):
//  - the window is [t - w, t + w] clipped to [0, last timestep of the padded
//    paths]; the local starts are the robots' states at lo (collision-free:
//    lo < t, the first conflict), the local goals their states at hi; hi is
//    pushed later (by initial_window steps, at most to the end, where the
//    goals are) until the local goals are mutually collision-free;
//  - Composite RRT-C on the sub-team R, through a backend of the same kind
//    for R (ValidationBackend::ForTeam, made once per robot set and Plan
//    call), sampling in the box of R's states over the window padded by
//    local_margin * w / initial_window; the other robots are not seen, a new
//    conflict with them is left to the next FindFirstConflict (see Choices);
//  - splice: each robot of R keeps its path up to lo, follows the local
//    solution (waiting at its local goal while slower robots of R finish),
//    then its old suffix from hi, shifted in time; the other robots keep
//    their timing; a robot whose path ends earlier waits at its goal. The
//    seams are exact (the local path starts and ends on the old states), so
//    the 1/128 speed rule holds across them;
//  - an attempt has subproblem_iterations * |R| iterations; a failed one
//    grows w to w * window_factor + window_growth; a window spanning the
//    whole paths grows the robot set instead (the lowest-numbered robot
//    whose path collides with R's inside the window, else the lowest outside
//    R), up to the whole team, whose composite problem then has the rest of
//    the budget;
//  - a conflict of two robots of an earlier repair inside its window takes
//    over that repair's robots and grown w; a conflict of one of them with
//    an outsider there counts against it, and after couple_after such
//    conflicts the outsider joins its robots.
//
// Determinism: attempts are bounded by iterations, never by the clock, so
// "vamrmp" and "ss" make the same decisions and return the same paths for a
// seed; only the overall time limit is wall-clock (a subproblem shares the
// deadline, so it is honoured inside one).
//
// Statistics (PlannerStats::counters): "subproblems" (solved repairs),
// "subproblem_attempts", "subproblem_robots_max", "subproblem_robots_mean",
// "window_timesteps_max", "window_timesteps_mean" (hi - lo of the solved
// repairs), "wait_repairs"; MV and FFC time are in stats.primitives as for
// every planner (the subproblems' MV included).
//
// Choices, measured with //experiments:planner_benchmark on this project's
// 2-core machine under heavy shared load (10 trials each, so differences
// under ~30% are noise), cage-8, 10 s limit:
//  - others ignored (open-ppl's way) vs a prioritized check of the local
//    solution against the other robots inside the window (check_others;
//    a hit retries with new seeds, then the hit robot joins R): cage-8
//    ignored 10/10 solved, median 263 ms, prioritized 9/10, 517 ms; cross-16
//    (30 seeds) ignored 29/30, 176 ms, prioritized 25/30, 70 ms; cage-4
//    (20 trials) 15.1 ms vs 10.4 ms; on the 16-Panda cage it grows R to the
//    whole team at the first conflict. Default: ignored (it solves more).
//    Kept as a parameter: with it the first conflict never moves earlier,
//    and it is faster on small teams.
//  - escalation list: one robot waits at lo (wait_repair) before Composite
//    RRT-C: cage-8 251 ms vs 263 ms, cage-4 22.9 ms vs 15.1 ms, cross-16
//    29/30 at 102 ms vs 29/30 at 176 ms. Default: on for the cross family
//    only (planner_registry.cc), off otherwise.
//  - window: w0 = 32 timesteps, doubling (window_factor 2): adding 32 took
//    40 failed attempts to reach the whole paths on a 16-Panda conflict.
//  - coupling: off by default (couple_after 0). Joining an earlier repair's
//    robots after 2 conflicts with outsiders was faster on cage-8 (50
//    trials, 30 s limit, load ~10: 50/50, median 262 ms, 47 under 1 s, vs
//    50/50, 398 ms, 41 under 1 s without), but on the 16-Panda cage it
//    escalates: repairs of 3, then 7+ Pandas whose composite problems do
//    not solve, so 0/10 trials within 150 s with it against 10/10 without
//    (also 1/8 with coupling capped at 3 robots). local_margin 0.5 vs 0
//    (whole bounds) vs 1: noise-level on cage-8; on cage-16 0.25 and 1 were
//    2-4x slower than 0.5 (4 tasks), and the box halves the local
//    solutions' length there.
//  - shortcutting (64 attempts) is what made the 8-Panda cage solvable:
//    3 of the first 9 trials solved within 30 s without it, 20/20 with it;
//    on cage-16, 16 or 32 attempts per local solution were within noise of
//    64, 256 about 3x slower.
//  - the 16-Panda cage (no coupling): pair repairs of 2 robots solve at the
//    first attempt in milliseconds but keep creating conflicts with
//    neighbours, so a trial takes 300-1,300 repairs; each FindFirstConflict
//    therefore starts at the last repair's window start (nothing before it
//    changed), which with bulk path copies and shortcuts validated from
//    their endpoints made trials 2-3x faster with the same decisions. Also
//    measured there (4 tasks, 30 s): initial_window 16 about the same as
//    32, 64 solved 1 of 4; composite_range 1.5 2-10x slower than 3;
//    check_others accepting the local solution after others_retries hits
//    instead of growing R 2-5x slower; padding each local solution to its
//    window's length (so the suffix keeps its timing) solved 1 of 3.
//    Result (5 tasks x 2 seeds, 150 s, load ~17): 10/10 solved, median
//    2.50 s (1.43-12.2 s); cage-8 (5 x 10) 50/50, 48 under 1 s, median
//    226 ms; cage-4 10/10, median 2.3-16 ms (load-bound); cross-16 (30
//    seeds, 10 s) 30/30, median 19.7 ms.
//  - sub-team MV through ForTeam rather than MV of the whole team with the
//    other robots on their own paths (which would also report the others'
//    conflicts with each other, so a valid repair could be rejected): a
//    sub-team backend costs 9 us (vamrmp), 7 us (ss), 29 us (fcl, meshes
//    shared) to make, and an exhaustive MV of 2 of 4 cage Pandas over 766
//    timesteps takes about half the time of the 4-Panda MV.
#ifndef VAMRMP_PLANNERS_ARC_H_
#define VAMRMP_PLANNERS_ARC_H_

#include <cstddef>
#include <string>
#include <vector>

#include "absl/types/span.h"
#include "planners/planner.h"
#include "planners/search_context.h"
#include "primitives/path.h"

namespace vamrmp {

struct ArcParams {
  // Longest edge of the single-robot RRT-Connect paths (robot C-space units).
  double range = 2.0;
  // Longest edge of the subproblems' Composite RRT-C (sub-team C-space).
  double composite_range = 3.0;
  // Random shortcuts tried on each single-robot path and on each local
  // solution (validated like the path itself).
  int shortcut_attempts = 64;
  // First half-width w of a subproblem's window, in timesteps.
  int initial_window = 32;
  // After a failed attempt w becomes w * window_factor + window_growth.
  double window_factor = 2.0;
  int window_growth = 0;
  // A subproblem samples in the box of its robots' states over the window,
  // padded by this margin (C-space units) times w / initial_window; 0: the
  // whole joint bounds.
  double local_margin = 0.5;
  // Iterations of one attempt, per robot of the subproblem.
  int subproblem_iterations = 256;
  // Before a Composite RRT-C attempt, try the cheapest repair of the
  // original ARC's escalation: one robot of a two-robot conflict waits at
  // its state at lo (for w, 2w, 4w timesteps) until the pair is free for
  // the rest of the paths.
  bool wait_repair = false;
  // Also check the local solution against the other robots' paths inside
  // the window (prioritized MV) and count a new conflict there as a failed
  // attempt, instead of leaving it to the next FindFirstConflict.
  bool check_others = false;
  // With check_others: local solutions that hit another robot before that
  // robot joins the subproblem.
  int others_retries = 4;
  // Conflicts of an earlier repair's robots with outsiders inside its
  // window before those outsiders join its robots (0: never; see Choices).
  int couple_after = 0;
};

// A subproblem's time window: timesteps lo..hi, both included.
struct TimeWindow {
  std::size_t lo = 0, hi = 0;
  std::size_t length() const { return hi - lo; }
};

// [t - half_width, t + half_width] clipped to [0, last].
TimeWindow ConflictWindow(std::size_t t, std::size_t half_width, std::size_t last);

// Replaces the states lo..hi of robots[k]'s path with local[k], whose first
// state must equal the path's state at lo and last state its state at hi
// (paths padded as usual: a path shorter than hi + 1 contributes its last
// state); the states after hi follow, shifted by local[k].size() - 1 -
// window.length(). Other robots are unchanged. Finally trailing repeats of
// every path's last state are dropped and all paths padded to a common
// length again.
void SpliceLocalSolution(absl::Span<const int> robots, TimeWindow window, const PathSet& local,
                         PathSet* paths);

class ArcPlanner : public Planner {
 public:
  explicit ArcPlanner(const ArcParams& params = {}) : params_(params) {}
  std::string name() const override { return "arc"; }

 private:
  absl::Status DoCheckParams() const override;
  absl::Status DoPlan(const PlanningProblem& problem, SearchContext& ctx, PathSet* paths) override;

  ArcParams params_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_ARC_H_
