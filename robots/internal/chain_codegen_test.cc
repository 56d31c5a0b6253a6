// The generated FK kernels (robots/internal/chain_codegen.h): the
// checked-in files are what the generator writes today, only the programs
// they were generated from run them, and they give the walk's bits.
#include "robots/internal/chain_codegen.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "robots/internal/generated_kernels.h"
#include "robots/internal/scalar_chain.h"
#include "robots/internal/test_models.h"

namespace vamrmp {

namespace {

using robots_internal::ChainKernel;
using robots_internal::ChainPoint;
using robots_internal::ChainProgram;

// Point dest's x, y, z at 3 * dest.
struct VectorSink {
  std::vector<float>* out;
  void Store(const ChainPoint& p, float x, float y, float z) {
    (*out)[3 * p.dest] = x;
    (*out)[3 * p.dest + 1] = y;
    (*out)[3 * p.dest + 2] = z;
  }
  void StoreConstant(const ChainPoint& p) { Store(p, p.x, p.y, p.z); }
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The models of kGeneratedKernels, in its order, loaded once for all tests
// (the layouts and programs live in the models).
const std::vector<RobotModel>& GeneratedModels() {
  static const std::vector<RobotModel>* const models = [] {
    auto* m = new std::vector<RobotModel>();
    for (const robots_internal::GeneratedKernel& g : robots_internal::kGeneratedKernels) {
      m->push_back(test_models::OrDie(g.load()));
    }
    return m;
  }();
  return *models;
}
// The default Panda (kGeneratedKernels[0], PandaModel()).
const RobotModel& Panda() { return GeneratedModels()[0]; }
const ChainProgram& PandaProgram() { return *Panda().layout().chain; }

TEST(ChainCodegenTest, CheckedInFilesAreWhatTheGeneratorWrites) {
  for (int i = 0; i < robots_internal::kNumGeneratedKernels; ++i) {
    const robots_internal::GeneratedKernel& g = robots_internal::kGeneratedKernels[i];
    SCOPED_TRACE(g.name);
    const RobotModel* m = &GeneratedModels()[i];
    const robots_internal::ChainKernelSource src =
        robots_internal::GenerateChainKernel(m->layout(), g.name, g.what);
    const char* const kHow =
        "; the model's program changed: regenerate with\n"
        "  bazel run //robots:chain_codegen -- --out_dir=$PWD/robots/internal/generated";
    const std::string base = std::string("robots/internal/generated/") + g.name;
    EXPECT_EQ(ReadFile(base + "_program.h"), src.program_header) << kHow;
    EXPECT_EQ(ReadFile(base + "_fk.inc"), src.kernel) << kHow;
    EXPECT_EQ(ReadFile(base + "_self.h"), src.self_header) << kHow;
  }
}

// Each generated model runs its kernel; the other test arms (the Panda
// with other groups, the small test arm) the walk.
TEST(ChainCodegenTest, OnlyTheModelsGeneratedFromRunTheirKernels) {
  for (int i = 0; i < robots_internal::kNumGeneratedKernels; ++i) {
    EXPECT_EQ(GeneratedModels()[i].layout().chain->kernel,
              robots_internal::kGeneratedKernels[i].kernel)
        << robots_internal::kGeneratedKernels[i].name;
  }
  for (const RobotModel& m : test_models::Arms()) {
    SCOPED_TRACE(m.name());
    bool generated = false;
    for (const RobotModel& g : GeneratedModels()) {
      generated = generated || robots_internal::SameProgram(*m.layout().chain, *g.layout().chain);
    }
    if (!generated) {
      EXPECT_EQ(m.layout().chain->kernel, ChainKernel::kWalk);
    }
  }
}

// Likewise for the self-collision layouts: each generated model runs the
// self-collision kernel on its constants, the other test arms the generic
// one, and one ulp of one radius, or one pair less, falls back to it.
TEST(ChainCodegenTest, OnlyTheLayoutsGeneratedFromRunTheirSelfKernels) {
  for (int i = 0; i < robots_internal::kNumGeneratedKernels; ++i) {
    EXPECT_EQ(GeneratedModels()[i].layout().self_kernel,
              robots_internal::kGeneratedKernels[i].kernel)
        << robots_internal::kGeneratedKernels[i].name;
  }
  // (The test arms' programs are generated exactly where their models are:
  // the other groupings of the Panda change both.)
  int walks = 0;
  for (const RobotModel& m : test_models::Arms()) {
    EXPECT_EQ(m.layout().self_kernel, m.layout().chain->kernel) << m.name();
    walks += m.layout().self_kernel == ChainKernel::kWalk ? 1 : 0;
  }
  EXPECT_GE(walks, 3);
  const RobotLayout& panda = Panda().layout();
  ASSERT_EQ(robots_internal::GeneratedSelfKernelFor(panda), ChainKernel::kPanda59);
  for (std::size_t i = 0; i < panda.num_groups; ++i) {
    std::vector<float> radius(panda.group_radius, panda.group_radius + panda.num_groups);
    radius[i] = std::nextafter(radius[i], 1.0f);
    RobotLayout changed = panda;
    changed.group_radius = radius.data();
    EXPECT_EQ(robots_internal::GeneratedSelfKernelFor(changed), ChainKernel::kWalk)
        << "group " << i;
  }
  RobotLayout fewer = panda;
  fewer.num_self_pairs -= 1;
  EXPECT_EQ(robots_internal::GeneratedSelfKernelFor(fewer), ChainKernel::kWalk);
  std::vector<uint64_t> cols(panda.pair_row_cols,
                             panda.pair_row_cols + panda.pair_row_begin[panda.num_self_pairs]);
  cols.back() |= uint64_t{1} << 40;
  RobotLayout more_spheres = panda;
  more_spheres.pair_row_cols = cols.data();
  EXPECT_EQ(robots_internal::GeneratedSelfKernelFor(more_spheres), ChainKernel::kWalk);
}

// One ulp of one constant, or one store offset, and the program is not the
// generated one any more.
TEST(ChainCodegenTest, AnyChangeOfTheProgramFallsBackToTheWalk) {
  ASSERT_EQ(robots_internal::GeneratedKernelFor(PandaProgram()), ChainKernel::kPanda59);
  for (std::size_t i = 0; i < PandaProgram().points.size(); i += 7) {
    ChainProgram p = PandaProgram();
    uint32_t bits;
    std::memcpy(&bits, &p.points[i].x, sizeof bits);
    ++bits;
    std::memcpy(&p.points[i].x, &bits, sizeof bits);
    EXPECT_EQ(robots_internal::GeneratedKernelFor(p), ChainKernel::kWalk) << "point " << i;
  }
  ChainProgram moved = PandaProgram();
  moved.points.back().offset += 1;
  EXPECT_EQ(robots_internal::GeneratedKernelFor(moved), ChainKernel::kWalk);
  ChainProgram turned = PandaProgram();
  turned.steps[3].A[0][1] = 0.5f;
  EXPECT_EQ(robots_internal::GeneratedKernelFor(turned), ChainKernel::kWalk);
  ChainProgram shorter = PandaProgram();
  shorter.rows.pop_back();
  EXPECT_EQ(robots_internal::GeneratedKernelFor(shorter), ChainKernel::kWalk);
}

// The operation counts written into the kernels' comments: every sphere and
// group centre stored once, a sine and cosine per revolute step, and a
// point with three non-zero coordinates costing 3 x 3 multiplies and adds
// (chain_fk.inc's ChainEmit) more.
TEST(ChainCodegenTest, CountsTheProgramsOperations) {
  for (const RobotModel& m : GeneratedModels()) {
    const ChainProgram& prog = *m.layout().chain;
    const robots_internal::ChainOperationCount n = robots_internal::CountChainOperations(prog);
    EXPECT_EQ(n.points, static_cast<int>(m.num_spheres() + m.num_groups())) << m.name();
    int revolute = 0;
    for (const robots_internal::ChainStep& st : prog.steps) {
      revolute += st.kind == robots_internal::StepKind::kRevolute ? 1 : 0;
    }
    EXPECT_EQ(n.sincos, revolute) << m.name();
    EXPECT_GT(n.multiplies, 3 * n.points) << m.name();
  }
  // One more point of class 7 (x, y and z non-zero) in the first step that
  // has one: inserted at the start of its class, every later index shifted.
  ChainProgram p = PandaProgram();
  std::size_t s = 0;
  while (s < p.steps.size() && p.steps[s].point_begin[7] == p.steps[s].point_begin[8]) ++s;
  ASSERT_LT(s, p.steps.size()) << "no point with three non-zero coordinates";
  const uint32_t at = p.steps[s].point_begin[7];
  p.points.insert(p.points.begin() + at, p.points[at]);
  p.steps[s].point_begin[8] += 1;
  for (std::size_t t = s + 1; t < p.steps.size(); ++t) {
    for (uint32_t& b : p.steps[t].point_begin) b += 1;
  }
  for (robots_internal::ChainRow& r : p.rows) {
    if (r.begin >= at) r.begin += 1, r.end += 1;
  }
  const robots_internal::ChainOperationCount before =
      robots_internal::CountChainOperations(PandaProgram());
  const robots_internal::ChainOperationCount after = robots_internal::CountChainOperations(p);
  EXPECT_EQ(after.multiplies, before.multiplies + 9);
  EXPECT_EQ(after.adds, before.adds + 9);
  EXPECT_EQ(after.points, before.points + 1);
  EXPECT_EQ(after.sincos, before.sincos);
}

// Bit for bit on random configurations inside the joint limits and well
// outside them (the kernels take any finite angle). ChainRunFastest runs
// the model's generated kernel (the test above checks it has one).
TEST(ChainCodegenTest, GeneratedKernelsGiveTheWalksBits) {
  for (int i = 0; i < robots_internal::kNumGeneratedKernels; ++i) {
    const robots_internal::GeneratedKernel& g = robots_internal::kGeneratedKernels[i];
    const RobotModel* m = &GeneratedModels()[i];
    const ChainProgram& prog = *m->layout().chain;
    ASSERT_EQ(prog.kernel, g.kernel) << g.name;
    const std::size_t n = 3 * (prog.num_spheres + prog.num_groups);
    std::vector<float> walk(n), generated(n);
    VectorSink walk_sink{&walk}, generated_sink{&generated};
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> wide(-20.0f, 20.0f);
    std::vector<float> q(m->dof());
    for (int trial = 0; trial < 20000; ++trial) {
      for (std::size_t j = 0; j < m->dof(); ++j) {
        q[j] = trial % 2 == 0 ? std::uniform_real_distribution<float>(
                                    m->description().lower[j], m->description().upper[j])(rng)
                              : wide(rng);
      }
      scalar_chain::ChainRun(prog, q.data(), walk_sink);
      scalar_chain::ChainRunFastest(prog, q.data(), generated_sink);
      ASSERT_EQ(std::memcmp(walk.data(), generated.data(), n * sizeof(float)), 0)
          << g.name << " trial " << trial;
    }
  }
}

}  // namespace
}  // namespace vamrmp
