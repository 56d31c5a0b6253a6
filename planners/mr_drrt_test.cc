#include "planners/mr_drrt.h"

#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "planners/internal/planner_test_util.h"
#include "planners/planner_registry.h"
#include "planners/solution_checker.h"
#include "primitives/backends.h"

namespace vamrmp {
namespace {

using planners_testing::DiscSwap;
using planners_testing::PandaRing;
using planners_testing::RandomProblem;
using planners_testing::SphereBackends;

// What BuildRoadmap needs outside a Plan() call: a context on `backend`.
struct RoadmapContext {
  RoadmapContext(ValidationBackend& backend, uint64_t seed)
      : metered(backend, &stats.primitives),
        rng(seed),
        ctx(options, deadline, metered, rng, stats) {}
  PlannerOptions options;
  Deadline deadline{60};
  PlannerStats stats;
  MeteredBackend metered;
  Rng rng;
  SearchContext ctx;
};

PlannerOptions Options(uint64_t seed) { return planners_testing::CappedOptions(seed, 200000); }

MrDrrtParams Params(int roadmap_size, int k, bool lazy = true) {
  MrDrrtParams p;
  p.roadmap_size = roadmap_size;
  p.k = k;
  p.lazy = lazy;
  return p;
}

// Brute force: every state of the edge's 1/128 grid, one at a time, with the
// scalar backend's state check.
bool EdgeStatesFree(ValidationBackend& ss, int robot, const float* a, const float* b, int dim) {
  const PathSet motion = *DiscretiseCompositeMotion({std::vector<float>(a, a + dim)},
                                                    {std::vector<float>(b, b + dim)});
  const RobotPath& edge = motion[0];
  for (std::size_t t = 0; t < edge.size(); ++t) {
    if (!*ss.StateValid(robot, {edge.StateAt(t), std::size_t(dim)})) return false;
  }
  return true;
}

// Every accepted roadmap edge passes the brute force; some edges were
// rejected (so the check had something to reject).
void ExpectRoadmapSound(const PlanningProblem& p, int robot, const MrDrrtParams& params,
                        const RobotRoadmap& rm) {
  std::unique_ptr<ValidationBackend> ss = *MakeValidationBackend("ss", p.team);
  int edges = 0;
  for (int v = 0; v < rm.size(); ++v) {
    EXPECT_TRUE(*ss->StateValid(robot, {rm.vertex(v), std::size_t(rm.dimension)})) << v;
    for (const int u : rm.neighbours[v]) {
      if (u < v) continue;
      ++edges;
      EXPECT_TRUE(EdgeStatesFree(*ss, robot, rm.vertex(v), rm.vertex(u), rm.dimension))
          << "edge " << v << " - " << u;
    }
  }
  EXPECT_GT(edges, params.roadmap_size / 2);
  EXPECT_GT(rm.edges_rejected, 0u);
  EXPECT_EQ(rm.edges_checked - rm.edges_rejected, uint64_t(edges));
  EXPECT_EQ(rm.checked.size(), std::size_t(edges));
}

// A lazy roadmap, then every candidate edge checked as the search would.
void CheckEveryEdge(MeteredBackend& metered, int robot, RobotRoadmap* rm) {
  EXPECT_EQ(rm->edges_checked, 0u);
  for (int v = 0; v < rm->size(); ++v) {
    const std::vector<int> candidates = rm->neighbours[v];
    for (const int u : candidates) {
      const bool before = rm->Checked(u, v);
      const bool valid = CheckRoadmapEdge(metered, robot, v, u, rm);
      EXPECT_TRUE(!before || valid);
      EXPECT_EQ(valid, rm->Checked(u, v));
    }
  }
}

TEST(MrDrrtRoadmapTest, NeverAcceptsAnEdgeThroughTheWall) {
  // Start and goal on either side of a wall across the workspace: every
  // edge from one side to the other crosses it.
  const PlanningProblem p = planners_testing::WalledDiscSwap(2);
  SphereBackends backends(p.team);
  for (const bool lazy : {false, true}) {
    const MrDrrtParams params = Params(150, 10, lazy);
    RoadmapContext c(*backends.vamrmp, 3);
    RobotRoadmap rm;
    ASSERT_TRUE(BuildRoadmap(c.ctx, 0, p.start[0], p.goal[0], params, &rm).ok());
    if (lazy) {
      // Unchecked edges join the two sides, so the roadmap did not grow;
      // check every edge as the search would.
      EXPECT_TRUE(rm.Connected());
      EXPECT_EQ(rm.size(), params.roadmap_size);
      CheckEveryEdge(c.metered, 0, &rm);
    } else {
      // Not connected, so it grew to its cap.
      EXPECT_EQ(rm.size(), static_cast<int>(params.max_growth * params.roadmap_size));
    }
    EXPECT_FALSE(rm.Connected());
    for (int v = 0; v < rm.size(); ++v) {
      for (const int u : rm.neighbours[v]) {
        EXPECT_EQ(rm.vertex(v)[1] > 0, rm.vertex(u)[1] > 0) << "edge " << v << " - " << u;
      }
    }
    ExpectRoadmapSound(p, 0, params, rm);
  }
}

TEST(MrDrrtRoadmapTest, PandaEdgesPassTheBruteForce) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  SphereBackends backends(team);
  const PlanningProblem p = RandomProblem(team, 5, *backends.vamrmp);
  const MrDrrtParams params = Params(120, 8, /*lazy=*/false);
  RoadmapContext c(*backends.vamrmp, 1);
  const PrimitiveStats& stats = c.stats.primitives;
  RobotRoadmap rm;
  ASSERT_TRUE(BuildRoadmap(c.ctx, 1, p.start[1], p.goal[1], params, &rm).ok());
  EXPECT_GE(rm.size(), params.roadmap_size);
  EXPECT_EQ(std::vector<float>(rm.vertex(0), rm.vertex(0) + 7), p.start[1]);
  EXPECT_EQ(std::vector<float>(rm.vertex(1), rm.vertex(1) + 7), p.goal[1]);
  EXPECT_EQ(stats.mv_calls, 0u);  // single-robot primitives only
  EXPECT_EQ(stats.robot_motion_calls, rm.edges_checked);
  ExpectRoadmapSound(p, 1, params, rm);
}

TEST(MrDrrtRoadmapTest, LazyEdgesAreCheckedWhenUsed) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  SphereBackends backends(team);
  const PlanningProblem p = RandomProblem(team, 5, *backends.vamrmp);
  const MrDrrtParams params = Params(120, 8);
  RoadmapContext c(*backends.vamrmp, 1);
  RobotRoadmap rm;
  ASSERT_TRUE(BuildRoadmap(c.ctx, 0, p.start[0], p.goal[0], params, &rm).ok());
  EXPECT_EQ(c.stats.primitives.robot_motion_calls, 0u);
  CheckEveryEdge(c.metered, 0, &rm);
  ExpectRoadmapSound(p, 0, params, rm);
}

// Two discs on hand-made roadmaps of two vertices each (start 0, goal 1).
std::vector<RobotRoadmap> TwoEdgeRoadmaps(std::vector<float> a0, std::vector<float> a1,
                                          std::vector<float> b0, std::vector<float> b1) {
  std::vector<RobotRoadmap> rms(2);
  const std::vector<float> vertices[2] = {{a0[0], a0[1], a1[0], a1[1]},
                                          {b0[0], b0[1], b1[0], b1[1]}};
  for (int i = 0; i < 2; ++i) {
    rms[i].dimension = 2;
    rms[i].vertices = vertices[i];
    rms[i].neighbours = {{1}, {0}};
  }
  return rms;
}

TEST(MrDrrtCompositeEdgeTest, RejectsTwoRobotsCrossing) {
  const PlanningProblem p = DiscSwap(2);
  SphereBackends backends(p.team);
  ValidationBackend& mv = *backends.vamrmp;
  ValidationBackend& ss = *backends.ss;
  const std::vector<int> from = {0, 0}, to = {1, 1};
  PathSet paths;
  // Head-on along y = 0: they meet at the origin.
  CompositeEdgePaths(TwoEdgeRoadmaps({-1, 0}, {1, 0}, {1, 0}, {-1, 0}), from, to, &paths);
  EXPECT_FALSE(*mv.MotionValidation(paths, CompositeEdgeMvOptions()));
  EXPECT_FALSE(*ss.MotionValidation(paths, CompositeEdgeMvOptions()));
  // Crossing paths at right angles, at the same time.
  CompositeEdgePaths(TwoEdgeRoadmaps({-1, 0}, {1, 0}, {0, -1}, {0, 1}), from, to, &paths);
  EXPECT_FALSE(*mv.MotionValidation(paths, CompositeEdgeMvOptions()));
  // The same lines, one robot staying put far enough away: valid.
  CompositeEdgePaths(TwoEdgeRoadmaps({-1, 0}, {1, 0}, {0, -1}, {0, 1}), from, {1, 0}, &paths);
  EXPECT_EQ(paths[1].size(), 1u);
  EXPECT_TRUE(*mv.MotionValidation(paths, CompositeEdgeMvOptions()));
  // Parallel lanes 1 apart (discs of radius 0.25): valid.
  CompositeEdgePaths(TwoEdgeRoadmaps({-1, 0}, {1, 0}, {1, 1}, {-1, 1}), from, to, &paths);
  EXPECT_TRUE(*mv.MotionValidation(paths, CompositeEdgeMvOptions()));
  EXPECT_TRUE(*ss.MotionValidation(paths, CompositeEdgeMvOptions()));
}

TEST(MrDrrtCompositeEdgeTest, MovesEachRobotOnItsOwnGridAndWaits) {
  // Robot 0 moves 2 units (256 steps), robot 1 half a unit (64 steps).
  const std::vector<RobotRoadmap> rms = TwoEdgeRoadmaps({-1, 0}, {1, 0}, {0, 2}, {0, 2.5f});
  PathSet paths;
  CompositeEdgePaths(rms, {0, 0}, {1, 1}, &paths);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].size(), 257u);
  EXPECT_EQ(paths[1].size(), 65u);
  // Robot 1's states are exactly its roadmap edge's (what RobotMotionValid saw).
  const RobotPath own = (*DiscretiseCompositeMotion({{0, 2}}, {{0, 2.5f}}))[0];
  EXPECT_TRUE(IdenticalPaths({paths[1]}, {own}));
  // Padded past its arrival: it waits at its vertex.
  EXPECT_EQ(paths[1].StateAt(200)[1], 2.5f);
}

void ExpectSolvedIdentically(const PlanningProblem& p, const MrDrrtParams& params, uint64_t seed) {
  MrDrrtPlanner planner(params);
  SphereBackends backends(p.team);
  const PlanResult a = planners_testing::ExpectSolvedIdentically(planner, p, Options(seed),
                                                                 *backends.vamrmp, *backends.ss);
  EXPECT_GT(a.stats.primitives.mv_calls, 0u);
  EXPECT_GT(a.stats.primitives.robot_motion_calls, 0u);
  ASSERT_EQ(a.stats.phase_seconds.size(), 2u);
  EXPECT_EQ(a.stats.phase_seconds[0].first, "roadmap");
  EXPECT_EQ(a.stats.phase_seconds[1].first, "search");
  EXPECT_GE(a.stats.phase_seconds[0].second, 0);
  EXPECT_GE(a.stats.phase_seconds[1].second, 0);
  EXPECT_LE(a.stats.phase_seconds[0].second + a.stats.phase_seconds[1].second,
            a.stats.wall_seconds);
}

TEST(MrDrrtTest, SolvesADiscSwap) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 4u); ++seed) {
    ExpectSolvedIdentically(p, Params(100, 8), seed);
  }
}

TEST(MrDrrtTest, SolvesTwoPandas) {
  const std::shared_ptr<const Team> team = PandaRing(2);
  SphereBackends backends(team);
  for (uint64_t seed = 1; seed <= (planners_testing::kSanitizer ? 1u : 3u); ++seed) {
    ExpectSolvedIdentically(RandomProblem(team, seed, *backends.vamrmp), Params(150, 8), seed);
  }
}

TEST(MrDrrtTest, TheSeedMatters) {
  const PlanningProblem p = DiscSwap(4, /*obstacle=*/true);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  MrDrrtPlanner planner(Params(100, 8));
  const PlanResult a = planner.Plan(p, Options(1), *mv);
  const PlanResult b = planner.Plan(p, Options(2), *mv);
  ASSERT_TRUE(a.solved() && b.solved()) << a.status << b.status;
  EXPECT_FALSE(IdenticalPaths(a.paths, b.paths));
}

TEST(MrDrrtTest, HonoursTheTimeLimitInTheSearch) {
  const PlanningProblem p = planners_testing::WalledDiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerOptions o;
  o.time_limit_seconds = 0.3;
  PlanResult r;
  const double cpu =
      planners_testing::CpuSecondsOf([&] { r = MrDrrtPlanner(Params(50, 5)).Plan(p, o, *mv); });
  EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
  EXPECT_LT(cpu, 0.3 + 0.05);
  EXPECT_GT(r.stats.iterations, 10u);
}

TEST(MrDrrtTest, HonoursTheTimeLimitWhileBuildingRoadmaps) {
  const PlanningProblem p = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerOptions o;
  o.time_limit_seconds = 0.1;
  PlanResult r;
  const double cpu = planners_testing::CpuSecondsOf(
      [&] { r = MrDrrtPlanner(Params(1000000, 10)).Plan(p, o, *mv); });
  EXPECT_EQ(r.status.code(), absl::StatusCode::kDeadlineExceeded) << r.status;
  EXPECT_NE(r.status.message().find("roadmap"), absl::string_view::npos) << r.status;
  EXPECT_LT(cpu, 0.1 + 0.05);
  EXPECT_EQ(r.stats.iterations, 0u);
}

TEST(MrDrrtTest, RejectsInvalidInputBeforeAnySearch) {
  MrDrrtPlanner planner;
  planners_testing::ExpectRejectsBadStartAndGoal(planner, Options(1));
  const PlanningProblem p = DiscSwap(4);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  const PlanResult r = MrDrrtPlanner(Params(1, 10)).Plan(p, Options(1), *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status.message().find("roadmap_size"), absl::string_view::npos) << r.status;
  EXPECT_EQ(r.stats.primitives.total_calls(), 0u);
}

TEST(MrDrrtTest, TheRegistryMakesItWithEveryFamilysDefaults) {
  for (const std::string& family : ScenarioFamilies()) {
    absl::StatusOr<PlannerParams> defaults = DefaultPlannerParams("mr_drrt", family);
    ASSERT_TRUE(defaults.ok()) << defaults.status();
    absl::StatusOr<std::unique_ptr<Planner>> planner = MakePlanner("mr_drrt", *defaults);
    ASSERT_TRUE(planner.ok()) << planner.status();
    EXPECT_EQ((*planner)->name(), "mr_drrt");
  }
  const PlanningProblem p = DiscSwap(2);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerParams tiny = {{"roadmap_size", 30}, {"k", 5}, {"lazy", 0}};
  const PlanResult r = (*MakePlanner("mr_drrt", tiny))->Plan(p, Options(1), *mv);
  EXPECT_TRUE(r.solved()) << r.status;
  EXPECT_TRUE(planners_testing::CheckWithSs(p, r.paths).ok());
  // Every roadmap edge was checked while building (lazy = 0): k edges per
  // vertex at most, most of them made.
  EXPECT_GT(r.stats.primitives.robot_motion_calls, 30u * 5 / 2);
  for (const PlannerParams& bad :
       {PlannerParams{{"roadmap_size", 1}}, PlannerParams{{"k", 0}}, PlannerParams{{"n_it", 0}},
        PlannerParams{{"goal_bias", 1.5}}, PlannerParams{{"detour", -1}},
        PlannerParams{{"max_growth", 0.5}}, PlannerParams{{"lazy", 2}}, PlannerParams{{"k", 2.5}},
        PlannerParams{{"range", 1}}}) {
    absl::StatusOr<std::unique_ptr<Planner>> made = MakePlanner("mr_drrt", bad);
    EXPECT_EQ(made.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(made.status().message().find(bad.begin()->first), absl::string_view::npos)
        << made.status();
  }
}

TEST(MrDrrtTest, ReportsTheIterationCap) {
  const PlanningProblem p = planners_testing::WalledDiscSwap(2);
  std::unique_ptr<ValidationBackend> mv = *MakeValidationBackend("vamrmp", p.team);
  PlannerOptions o = Options(1);
  o.max_iterations = 50;
  const PlanResult r = MrDrrtPlanner(Params(50, 5)).Plan(p, o, *mv);
  EXPECT_EQ(r.status.code(), absl::StatusCode::kResourceExhausted) << r.status;
  EXPECT_EQ(r.stats.iterations, 50u);
}

}  // namespace
}  // namespace vamrmp
