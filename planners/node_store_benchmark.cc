// Nearest-neighbour search at the tree sizes and dimensions our planners
// reach: NodeStore's linear scan against nanoflann's kd-trees and OMPL's
// GNAT, on trees grown the way RRT-Connect grows them (sample, nearest,
// steer by `range`, add) in a box C-space:
//   dimension 28, range 3 in [-2.9, 2.9]^28   (4 Pandas, the cage)
//   dimension 32, range 4 in [-5, 5]^32       (16 discs, the cross)
//
//   bazel run //planners:node_store_benchmark -- --benchmark_filter=Nearest
//
// BM_Nearest*: one query (a fresh uniform sample) on a tree of N nodes.
// BM_Grow*: growing a tree from one node to N (a query and an insertion per
// node), the cost a planner pays; dynamic structures only.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "benchmark/benchmark.h"
#include "nanoflann.hpp"
// OMPL 1.5's GNAT header uses std::cout without including <iostream>.
#include <iostream>  // NOLINT
#include "ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h"
#include "planners/node_store.h"
#include "planners/random.h"
#include "planners/sampler.h"

namespace vamrmp {
namespace {

struct Space {
  int dimension;
  float half_width;
  double range;
};

Space SpaceFor(int dimension) {
  return dimension == 28 ? Space{28, 2.9f, 3.0} : Space{dimension, 5.0f, 4.0};
}

ConfigurationSampler Box(const Space& s) {
  return ConfigurationSampler(std::vector<float>(s.dimension, -s.half_width),
                              std::vector<float>(s.dimension, s.half_width));
}

// A tree of n nodes grown by RRT steps (linear scan), cached per (dim, n).
const NodeStore& GrownTree(int dimension, std::size_t n) {
  static std::map<std::pair<int, std::size_t>, std::unique_ptr<NodeStore>> cache;
  std::unique_ptr<NodeStore>& tree = cache[{dimension, n}];
  if (tree != nullptr) return *tree;
  const Space s = SpaceFor(dimension);
  const ConfigurationSampler box = Box(s);
  tree = std::make_unique<NodeStore>(dimension, n);
  Rng rng(7);
  std::vector<float> q(dimension), q_near(dimension), q_new(dimension);
  box.Sample(rng, q.data());
  tree->Add(q.data(), -1);
  while (tree->size() < n) {
    box.Sample(rng, q.data());
    const int near = tree->Nearest(q.data());
    tree->Get(near, q_near.data());
    Steer(q_near.data(), q.data(), s.range, box, q_new.data());
    tree->Add(q_new.data(), near);
  }
  return *tree;
}

std::vector<std::vector<float>> Queries(int dimension, std::size_t count) {
  const ConfigurationSampler box = Box(SpaceFor(dimension));
  Rng rng(11);
  std::vector<std::vector<float>> qs(count, std::vector<float>(dimension));
  for (std::vector<float>& q : qs) box.Sample(rng, q.data());
  return qs;
}

// Row-major copy of a NodeStore for the libraries.
struct PointCloud {
  int dimension = 0;
  std::vector<float> rows;
  std::size_t kdtree_get_point_count() const { return rows.size() / dimension; }
  float kdtree_get_pt(std::size_t i, std::size_t j) const { return rows[i * dimension + j]; }
  template <class Box>
  bool kdtree_get_bbox(Box& /*box*/) const {
    return false;
  }
};

PointCloud Rows(const NodeStore& tree) {
  PointCloud cloud;
  cloud.dimension = tree.dimension();
  cloud.rows.resize(tree.size() * tree.dimension());
  for (std::size_t i = 0; i < tree.size(); ++i) tree.Get(i, &cloud.rows[i * tree.dimension()]);
  return cloud;
}

using StaticKdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointCloud>, PointCloud, -1, uint32_t>;
using DynamicKdTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointCloud>, PointCloud, -1, uint32_t>;

template <class Index>
uint32_t KdNearest(const Index& index, const float* q) {
  uint32_t best = 0;
  float d2 = 0;
  nanoflann::KNNResultSet<float, uint32_t> result(1);
  result.init(&best, &d2);
  index.findNeighbors(result, q, nanoflann::SearchParams());
  return best;
}

using Gnat = ompl::NearestNeighborsGNATNoThreadSafety<int>;

std::unique_ptr<Gnat> MakeGnat(const PointCloud& cloud) {
  auto gnat = std::make_unique<Gnat>();
  const PointCloud* c = &cloud;
  gnat->setDistanceFunction([c](const int& a, const int& b) {
    double d2 = 0;
    const float* pa = &c->rows[static_cast<std::size_t>(a) * c->dimension];
    const float* pb = &c->rows[static_cast<std::size_t>(b) * c->dimension];
    for (int j = 0; j < c->dimension; ++j) {
      const double e = double(pa[j]) - double(pb[j]);
      d2 += e * e;
    }
    return std::sqrt(d2);
  });
  return gnat;
}

constexpr std::size_t kQueries = 256;

void BM_NearestLinear(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const NodeStore& tree = GrownTree(dim, static_cast<std::size_t>(state.range(1)));
  const std::vector<std::vector<float>> qs = Queries(dim, kQueries);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tree.Nearest(qs[k++ % kQueries].data()));
}

void BM_NearestNanoflannStatic(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const NodeStore& tree = GrownTree(dim, static_cast<std::size_t>(state.range(1)));
  const PointCloud cloud = Rows(tree);
  StaticKdTree index(dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  index.buildIndex();
  const std::vector<std::vector<float>> qs = Queries(dim, kQueries);
  std::size_t k = 0, mismatches = 0;
  for (auto _ : state) {
    const float* q = qs[k++ % kQueries].data();
    benchmark::DoNotOptimize(KdNearest(index, q));
  }
  for (const std::vector<float>& q : qs) {
    mismatches += KdNearest(index, q.data()) != static_cast<uint32_t>(tree.Nearest(q.data()));
  }
  state.counters["mismatches"] = static_cast<double>(mismatches);
}

void BM_NearestNanoflannDynamic(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const NodeStore& tree = GrownTree(dim, static_cast<std::size_t>(state.range(1)));
  const PointCloud cloud = Rows(tree);
  DynamicKdTree index(dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const std::vector<std::vector<float>> qs = Queries(dim, kQueries);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(KdNearest(index, qs[k++ % kQueries].data()));
}

void BM_NearestGnat(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const NodeStore& tree = GrownTree(dim, static_cast<std::size_t>(state.range(1)));
  PointCloud cloud = Rows(tree);
  const std::size_t n = tree.size();
  // Queries are appended to the cloud as points n, n + 1, ... (GNAT takes elements).
  const std::vector<std::vector<float>> qs = Queries(dim, kQueries);
  for (const std::vector<float>& q : qs) cloud.rows.insert(cloud.rows.end(), q.begin(), q.end());
  std::unique_ptr<Gnat> gnat = MakeGnat(cloud);
  for (std::size_t i = 0; i < n; ++i) gnat->add(static_cast<int>(i));
  std::size_t k = 0, mismatches = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gnat->nearest(static_cast<int>(n + k++ % kQueries)));
  }
  for (std::size_t i = 0; i < kQueries; ++i) {
    mismatches += gnat->nearest(static_cast<int>(n + i)) != tree.Nearest(qs[i].data());
  }
  state.counters["mismatches"] = static_cast<double>(mismatches);
}

// Growing to N: the tree's points are replayed in their order of insertion,
// each preceded by a query (the planner's pattern).
void BM_GrowLinear(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const std::size_t n = static_cast<std::size_t>(state.range(1));
  const NodeStore& tree = GrownTree(dim, n);
  const std::vector<std::vector<float>> qs = Queries(dim, kQueries);
  std::vector<float> q(dim);
  for (auto _ : state) {
    NodeStore grown(dim, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) benchmark::DoNotOptimize(grown.Nearest(qs[i % kQueries].data()));
      tree.Get(i, q.data());
      grown.Add(q.data(), -1);
    }
  }
}

void BM_GrowNanoflannDynamic(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const std::size_t n = static_cast<std::size_t>(state.range(1));
  const PointCloud all = Rows(GrownTree(dim, n));
  const std::vector<std::vector<float>> qs = Queries(dim, kQueries);
  for (auto _ : state) {
    PointCloud cloud;
    cloud.dimension = dim;
    cloud.rows.reserve(all.rows.size());
    DynamicKdTree index(dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) benchmark::DoNotOptimize(KdNearest(index, qs[i % kQueries].data()));
      cloud.rows.insert(cloud.rows.end(), all.rows.begin() + i * dim,
                        all.rows.begin() + (i + 1) * dim);
      index.addPoints(static_cast<uint32_t>(i), static_cast<uint32_t>(i));
    }
  }
}

void BM_GrowGnat(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const std::size_t n = static_cast<std::size_t>(state.range(1));
  PointCloud cloud = Rows(GrownTree(dim, n));
  const std::vector<std::vector<float>> qs = Queries(dim, kQueries);
  for (const std::vector<float>& q : qs) cloud.rows.insert(cloud.rows.end(), q.begin(), q.end());
  for (auto _ : state) {
    std::unique_ptr<Gnat> gnat = MakeGnat(cloud);
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) benchmark::DoNotOptimize(gnat->nearest(static_cast<int>(n + i % kQueries)));
      gnat->add(static_cast<int>(i));
    }
  }
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (const int dim : {28, 32}) {
    for (const int n : {100, 1000, 10000, 30000}) b->Args({dim, n});
  }
}

// The trees of a Composite RRT-C plan on the 4-Panda cage (8 or 9 nodes at
// the median, a few dozen at the 90th percentile): the scan's tail.
void SmallSizes(benchmark::internal::Benchmark* b) {
  for (const int n : {9, 20, 30}) b->Args({28, n});
}

void GrowSizes(benchmark::internal::Benchmark* b) {
  for (const int dim : {28, 32}) {
    for (const int n : {100, 1000}) b->Args({dim, n});
  }
}

BENCHMARK(BM_NearestLinear)->Apply(Sizes)->Apply(SmallSizes);
BENCHMARK(BM_NearestNanoflannStatic)->Apply(Sizes);
BENCHMARK(BM_NearestNanoflannDynamic)->Apply(Sizes);
BENCHMARK(BM_NearestGnat)->Apply(Sizes);
BENCHMARK(BM_GrowLinear)->Apply(GrowSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GrowNanoflannDynamic)->Apply(GrowSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GrowGnat)->Apply(GrowSizes)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vamrmp

BENCHMARK_MAIN();
