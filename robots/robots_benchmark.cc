// Arm FK and collision checks, SIMD against the one-lane scalar twin.
//
//   bazel run //robots:robots_benchmark -- --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Items are configurations (FK, FK + self + environment) or timesteps
// (robot pairs), so items_per_second converts to ns per configuration.
// Every SIMD benchmark is registered once per target this CPU supports
// (suffix AVX3 = AVX-512, AVX2, SSE4, SCALAR/EMU128), next to the scalar
// twin, and checks that both agree before it is timed. Models (the
// template argument): 0 = the default Panda (VAMP's 59 spheres), 1 = our
// 50-sphere Panda, 2 = the UR5.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "geometry/environment.h"
#include "hwy/targets.h"
#include "robots/collision.h"
#include "robots/internal/chain_codegen.h"
#include "robots/internal/chain_program.h"
#include "robots/internal/test_models.h"
#include "robots/internal/test_scenes.h"
#include "robots/kinematics.h"
#include "robots/reference.h"
#include "robots/scalar_kinematics.h"
#include "simd/benchmark_main.h"
#include "simd/peak.h"
#include "simd/width.h"

namespace vamrmp {
namespace {

constexpr std::size_t kW = kBatchWidth;
constexpr std::size_t kPoolBatches = 256;  // 2048 configurations: fits in L2
// The benchmarks of checks on spheres computed beforehand (self alone,
// cage alone, two Pandas) cycle through fewer batches: 32 batches' spheres
// (7 KB each for the default Panda) stay in L2, as the spheres FK + self +
// cage has just computed are in L1. Over all 256 (1.8 MB, above a Zen 5
// core's 1 MB of L2) they measured cache misses: self alone 146-156 ns a
// batch against 102-105, cage alone 162-164 against 144-149.
constexpr std::size_t kSpherePoolBatches = 32;

// 0: the default Panda, 1: our 50-sphere Panda, 2: the UR5.
const RobotModel& Model(int i) {
  static const std::vector<RobotModel>* const m = new std::vector<RobotModel>(
      {PandaModel(), test_models::OrDie(LoadPanda(PandaSpheres::kOwn50)), Ur5Model()});
  return (*m)[i];
}
const RobotModel& Panda() { return Model(0); }
const Mount& MountA() {
  static const Mount m = test_scenes::CageMount(0, false);
  return m;
}
const Mount& MountB() {  // facing A across the cage
  static const Mount m = test_scenes::CageMount(2, false);
  return m;
}
// The cage's obstacles within the arm's reach, in its base frame: what a
// Team checks (primitives/team.h).
const Environment& CageInBaseFrame() {
  static const Environment* const env = new Environment(
      test_scenes::CageCylinders().InFrame(MountA().X_WB().Inverse()).Near(Panda().reach()));
  return *env;
}

// Batches of collision-free configurations (self and cage, robot at the
// cage's +x side), q[b][j * kW + lane]: the common case of a validity check,
// where nothing stops early.
const std::vector<std::vector<float>>& FreePool(int model) {
  static std::vector<std::vector<float>>* pools = new std::vector<std::vector<float>>[3];
  std::vector<std::vector<float>>& p = pools[model];
  if (!p.empty()) return p;
  const RobotModel& m = Model(model);
  const std::size_t dof = m.dof();
  std::mt19937 rng(31);
  SphereBatch s(m);
  std::vector<float> batch(dof * kW), free_q;
  const EnvironmentView env = CageInBaseFrame().view();
  while (p.size() < kPoolBatches) {
    for (std::size_t j = 0; j < dof; ++j) {
      std::uniform_real_distribution<float> d(m.description().lower[j], m.description().upper[j]);
      for (std::size_t lane = 0; lane < kW; ++lane) batch[j * kW + lane] = d(rng);
    }
    RobotSpheresBatchScalar(m, batch.data(), &s);
    const uint32_t hit = reference::SelfCollisionBruteForce(m, s) |
                         reference::EnvironmentCollisionBruteForce(m, s, env);
    for (std::size_t lane = 0; lane < kW; ++lane) {
      if ((hit >> lane) & 1u) continue;
      for (std::size_t j = 0; j < dof; ++j) free_q.push_back(batch[j * kW + lane]);
      if (free_q.size() == dof * kW) {
        std::vector<float> soa(dof * kW);  // back to structure of arrays
        for (std::size_t l = 0; l < kW; ++l) {
          for (std::size_t j = 0; j < dof; ++j) soa[j * kW + l] = free_q[l * dof + j];
        }
        p.push_back(soa);
        free_q.clear();
      }
    }
  }
  return p;
}
const std::vector<std::vector<float>>& FreePool() { return FreePool(0); }

template <int kModel>
void BM_Fk_Scalar(benchmark::State& state) {
  const RobotModel& m = Model(kModel);
  SphereBatch out(m);
  std::size_t b = 0;
  for (auto _ : state) {
    RobotSpheresBatchScalar(m, FreePool(kModel)[b].data(), &out);
    benchmark::DoNotOptimize(out.x());
    b = (b + 1) % kPoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * kW);
}
BENCHMARK_TEMPLATE(BM_Fk_Scalar, 0);
BENCHMARK_TEMPLATE(BM_Fk_Scalar, 1);
BENCHMARK_TEMPLATE(BM_Fk_Scalar, 2);

// FK of model i's pool batches through `layout` (its own, or a copy that
// runs another kernel), checked against the scalar twin first.
void RunFk(benchmark::State& state, int64_t target, int i, const RobotLayout& layout) {
  hwy::SetSupportedTargetsForTest(target);
  const RobotModel& m = Model(i);
  SphereBatch out(m), ref(m);
  // Agreement check: the same bits as the scalar twin.
  ComputeSpheres(layout, FreePool(i)[0].data(), &out);
  RobotSpheresBatchScalar(m, FreePool(i)[0].data(), &ref);
  for (std::size_t k = 0; k < m.num_spheres() * kW; ++k) {
    if (out.x()[k] != ref.x()[k]) state.SkipWithError("SIMD FK disagrees with the scalar twin");
  }
  std::size_t b = 0;
  for (auto _ : state) {
    ComputeSpheres(layout, FreePool(i)[b].data(), &out);
    benchmark::DoNotOptimize(out.x());
    b = (b + 1) % kPoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}

template <int kModel>
void BM_Fk_Simd(benchmark::State& state, int64_t target) {
  RunFk(state, target, kModel, Model(kModel).layout());
}

// The default Panda's FK by the walk over its program (ChainRun), which it
// would run without its generated kernel (robots/internal/chain_codegen.h):
// BM_Fk_Simd<0> against this is what the generated kernel gains.
void BM_FkWalk_Simd(benchmark::State& state, int64_t target) {
  robots_internal::ChainProgram walk = *Model(0).layout().chain;
  walk.kernel = robots_internal::ChainKernel::kWalk;
  RobotLayout layout = Model(0).layout();
  layout.chain = &walk;
  RunFk(state, target, 0, layout);
}

// The default Panda's FK multiplies alone (its program's, counted by
// CountChainOperations, and kSinCosMultiplies per sine and cosine) as
// independent FMA chains (simd/peak.h), on the same
// target: a floor under BM_Fk_Simd<0> on a CPU that issues a full-width
// multiply or FMA at most once per cycle (Zen 1: its two 128-bit units
// take one 256-bit operation together). The FK's adds run beside them on
// other units.
void BM_FkMultiplyFloor_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  const robots_internal::ChainOperationCount n =
      robots_internal::CountChainOperations(*Panda().layout().chain);
  const std::size_t multiplies =
      static_cast<std::size_t>(n.multiplies + robots_internal::kSinCosMultiplies * n.sincos);
  const std::size_t rounds = (multiplies + kFmaChains - 1) / kFmaChains;
  for (auto _ : state) benchmark::DoNotOptimize(FmaChains(rounds));
  // The FMAs timed: the multiplies rounded up to whole rounds of chains.
  state.counters["fmas"] = static_cast<double>(rounds * kFmaChains);
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}

// The default Panda's FK stores alone: one full-width store per coordinate
// of each of its points (spheres and group centres) into a SphereBatch
// (simd/peak.h), on the same target. Another floor under BM_Fk_Simd<0>:
// a Zen 1 core stores 128 bits per cycle, so a 256-bit store takes two.
void BM_FkStoreFloor_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  const RobotModel& m = Panda();
  SphereBatch out(m);
  const std::size_t stores = 3 * (m.num_spheres() + m.num_groups());
  for (auto _ : state) {
    StoreBatches(out.view().x, stores, 1.0f);
    benchmark::DoNotOptimize(out.x());
  }
  state.counters["stores"] = static_cast<double>(stores);
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}

// ComputeSpheresPair: two pool batches per call, both checked against the
// scalar twin first. Registered for AVX3 too, where one register holds
// both batches (one_pass = 1), if pairing was timed to pay on this CPU
// (ComputeSpheresPairPays): where it does not, the vamrmp backend does not
// pair, and the perf guard's row for it is skipped.
template <int kModel>
void BM_FkPair_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  const RobotModel& m = Model(kModel);
  SphereBatch out0(m), out1(m), ref(m);
  ComputeSpheresPair(m.layout(), FreePool(kModel)[0].data(), FreePool(kModel)[1].data(), &out0,
                     &out1);
  for (int half = 0; half < 2; ++half) {
    RobotSpheresBatchScalar(m, FreePool(kModel)[half].data(), &ref);
    const SphereBatch& out = half == 0 ? out0 : out1;
    for (std::size_t i = 0; i < m.num_spheres() * kW; ++i) {
      if (out.x()[i] != ref.x()[i] || out.y()[i] != ref.y()[i] || out.z()[i] != ref.z()[i]) {
        state.SkipWithError("paired SIMD FK disagrees with the scalar twin");
      }
    }
  }
  std::size_t b = 0;
  for (auto _ : state) {
    ComputeSpheresPair(m.layout(), FreePool(kModel)[b].data(), FreePool(kModel)[b + 1].data(),
                       &out0, &out1);
    benchmark::DoNotOptimize(out0.x());
    benchmark::DoNotOptimize(out1.x());
    b = (b + 2) % kPoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * 2 * kW);
  state.counters["one_pass"] = ComputeSpheresPairInOnePass() ? 1 : 0;
  hwy::SetSupportedTargetsForTest(0);
}

// FK + self-collision + cage, as a state-validity check asks it.
void BM_PandaFkSelfCage_Scalar(benchmark::State& state) {
  SphereBatch s(Panda());
  const EnvironmentView env = CageInBaseFrame().view();
  std::size_t b = 0;
  for (auto _ : state) {
    RobotSpheresBatchScalar(Panda(), FreePool()[b].data(), &s);
    uint32_t hit = reference::SelfCollision(Panda(), s);
    hit |= reference::EnvironmentCollision(Panda(), s, env);
    benchmark::DoNotOptimize(hit);
    b = (b + 1) % kPoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * kW);
}
BENCHMARK(BM_PandaFkSelfCage_Scalar);

void BM_PandaFkSelfCage_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  SphereBatch s(Panda());
  const EnvironmentView env = CageInBaseFrame().view();
  for (std::size_t b = 0; b < kPoolBatches; ++b) {
    if (StateCollisionMask(Panda(), FreePool()[b].data(), env, false, &s) != 0) {
      state.SkipWithError("a collision-free state was reported colliding");
    }
  }
  std::size_t b = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(StateCollisionMask(Panda(), FreePool()[b].data(), env,
                                                /*early_exit=*/true, &s));
    b = (b + 1) % kPoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}

// FK + self + cage of the default Panda with its spheres in groups of at
// most kMax per link (0: one group per link): how the default
// max_group_spheres (robots/robot_loader.h) was chosen. Same pool as above.
template <int kMax>
void BM_PandaGroups_Simd(benchmark::State& state, int64_t target) {
  static const RobotModel* const m =
      new RobotModel(test_models::OrDie(LoadPanda(PandaSpheres::kVamp59, kMax)));
  hwy::SetSupportedTargetsForTest(target);
  SphereBatch s(*m);
  const EnvironmentView env = CageInBaseFrame().view();
  for (std::size_t b = 0; b < kPoolBatches; ++b) {
    if (StateCollisionMask(*m, FreePool()[b].data(), env, false, &s) != 0) {
      state.SkipWithError("a collision-free state was reported colliding");
    }
  }
  std::size_t b = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(StateCollisionMask(*m, FreePool()[b].data(), env, true, &s));
    b = (b + 1) % kPoolBatches;
  }
  state.counters["groups"] = static_cast<double>(m->num_groups());
  state.counters["self_pairs"] = static_cast<double>(m->layout().num_self_pairs);
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}

// Two Pandas facing each other across the cage, both sides FK'd beforehand;
// per timestep: both world transforms and the pair check. Robot A's lanes
// use pool batch b, robot B's batch b + 1.
struct PairData {
  std::vector<SphereBatch> base;
  PairData() {
    for (std::size_t b = 0; b < kSpherePoolBatches; ++b) {
      base.emplace_back(Panda());
      ComputeSpheres(Panda(), FreePool()[b].data(), &base.back());
    }
  }
};
const PairData& Pairs() {
  static const PairData* const d = new PairData();
  return *d;
}

void BM_PandaPair_Scalar(benchmark::State& state) {
  SphereBatch a(Panda()), bw(Panda());
  std::size_t b = 0;
  for (auto _ : state) {
    reference::SpheresToWorld(Panda(), MountA(), Pairs().base[b], true, &a);
    reference::SpheresToWorld(Panda(), MountB(), Pairs().base[(b + 1) % kSpherePoolBatches], true,
                              &bw);
    benchmark::DoNotOptimize(reference::RobotRobotCollision(Panda(), a, Panda(), bw));
    b = (b + 1) % kSpherePoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * kW);
}
BENCHMARK(BM_PandaPair_Scalar);

void BM_PandaPair_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  SphereBatch a(Panda()), bw(Panda());
  long colliding = 0;
  for (std::size_t b = 0; b < kSpherePoolBatches; ++b) {
    SpheresToWorld(Panda(), MountA(), Pairs().base[b], &a);
    SpheresToWorld(Panda(), MountB(), Pairs().base[(b + 1) % kSpherePoolBatches], &bw);
    const uint32_t m = RobotRobotCollisionMask(Panda(), a, Panda(), bw, false);
    if (m != reference::RobotRobotCollisionBruteForce(Panda(), a, Panda(), bw)) {
      state.SkipWithError("SIMD and scalar robot-pair masks differ");
    }
    colliding += __builtin_popcount(m);
  }
  std::size_t b = 0;
  for (auto _ : state) {
    SpheresToWorld(Panda(), MountA(), Pairs().base[b], &a);
    SpheresToWorld(Panda(), MountB(), Pairs().base[(b + 1) % kSpherePoolBatches], &bw);
    benchmark::DoNotOptimize(RobotRobotCollisionMask(Panda(), a, Panda(), bw, true));
    b = (b + 1) % kSpherePoolBatches;
  }
  state.counters["colliding"] = static_cast<double>(colliding) / (kSpherePoolBatches * kW);
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}

// The two checks alone, on spheres computed beforehand (where the time of
// FK + self + cage goes).
void BM_PandaSelfOnly_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  std::size_t b = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SelfCollisionMask(Panda(), Pairs().base[b], true));
    b = (b + 1) % kSpherePoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}
// The same for two batches in one call (StateCollisionMaskPair: their FK in
// one pass where the CPU allows), as the motion validation checks a
// motion's batches after its first.
void BM_PandaFkPairSelfCage_Simd(benchmark::State& state, int64_t target) {
  // A CPU with `target` and every lesser one (Highway: lower bits are
  // better targets): the checks, built without AVX3, then run on AVX2 when
  // the pair's FK runs on AVX3, as in the default build.
  hwy::SetSupportedTargetsForTest(target | ~(target - 1));
  StatePairScratch scratch(Panda());
  const EnvironmentView env = CageInBaseFrame().view();
  for (std::size_t b = 0; b < kPoolBatches; b += 2) {
    if (StateCollisionMaskPair(Panda(), FreePool()[b].data(), FreePool()[b + 1].data(), env, false,
                               &scratch) != 0) {
      state.SkipWithError("a collision-free state was reported colliding");
    }
  }
  std::size_t b = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(StateCollisionMaskPair(Panda(), FreePool()[b].data(),
                                                    FreePool()[b + 1].data(), env,
                                                    /*early_exit=*/true, &scratch));
    b = (b + 2) % kPoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * 2 * kW);
  hwy::SetSupportedTargetsForTest(0);
}

void BM_PandaCageOnly_Simd(benchmark::State& state, int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  const EnvironmentView env = CageInBaseFrame().view();
  std::size_t b = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(EnvironmentCollisionMask(Panda(), Pairs().base[b], env, true));
    b = (b + 1) % kSpherePoolBatches;
  }
  state.SetItemsProcessed(state.iterations() * kW);
  hwy::SetSupportedTargetsForTest(0);
}

void RegisterPerTarget() {
  RegisterPerSimdTarget("BM_Fk_Simd<0>", BM_Fk_Simd<0>);
  RegisterPerSimdTarget("BM_Fk_Simd<1>", BM_Fk_Simd<1>);
  RegisterPerSimdTarget("BM_Fk_Simd<2>", BM_Fk_Simd<2>);
  RegisterPerSimdTarget("BM_FkWalk_Simd", BM_FkWalk_Simd);
  RegisterPerSimdTarget("BM_FkMultiplyFloor_Simd", BM_FkMultiplyFloor_Simd);
  RegisterPerSimdTarget("BM_FkStoreFloor_Simd", BM_FkStoreFloor_Simd);
  RegisterPerSimdTarget("BM_PandaFkSelfCage_Simd", BM_PandaFkSelfCage_Simd);
  // ComputeSpheresPair also dispatches to AVX3 in the default build, where
  // it runs in one pass; registered there where that pays (timed now).
  const auto also_avx3 = [](int model) -> int64_t {
    return ComputeSpheresPairPays(Model(model).layout()) ? HWY_AVX3 : 0;
  };
  RegisterPerSimdTarget("BM_FkPair_Simd<0>", BM_FkPair_Simd<0>, also_avx3(0));
  RegisterPerSimdTarget("BM_FkPair_Simd<2>", BM_FkPair_Simd<2>, also_avx3(2));
  RegisterPerSimdTarget("BM_PandaFkPairSelfCage_Simd", BM_PandaFkPairSelfCage_Simd, also_avx3(0));
  RegisterPerSimdTarget("BM_PandaGroups_Simd<0>", BM_PandaGroups_Simd<0>);
  RegisterPerSimdTarget("BM_PandaGroups_Simd<2>", BM_PandaGroups_Simd<2>);
  RegisterPerSimdTarget("BM_PandaGroups_Simd<3>", BM_PandaGroups_Simd<3>);
  RegisterPerSimdTarget("BM_PandaGroups_Simd<4>", BM_PandaGroups_Simd<4>);
  RegisterPerSimdTarget("BM_PandaGroups_Simd<6>", BM_PandaGroups_Simd<6>);
  RegisterPerSimdTarget("BM_PandaGroups_Simd<8>", BM_PandaGroups_Simd<8>);
  RegisterPerSimdTarget("BM_PandaPair_Simd", BM_PandaPair_Simd);
  RegisterPerSimdTarget("BM_PandaSelfOnly_Simd", BM_PandaSelfOnly_Simd);
  RegisterPerSimdTarget("BM_PandaCageOnly_Simd", BM_PandaCageOnly_Simd);
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  return vamrmp::RunBenchmarks(argc, argv, vamrmp::RegisterPerTarget);
}
