#include "primitives/packing.h"

#include <set>
#include <vector>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

constexpr std::size_t kW = kBatchWidth;

// Over all batches, every timestep appears in exactly one real lane, and
// padding lanes repeat a real timestep of the same batch.
void ExpectPartition(Packing packing, std::size_t t_max) {
  std::multiset<std::size_t> seen;
  for (std::size_t b = 0; b < NumBatches(t_max); ++b) {
    const BatchTimesteps bt = PackTimesteps(packing, b, t_max);
    ASSERT_GE(bt.real_lanes, 1u);
    std::set<std::size_t> real;
    for (std::size_t lane = 0; lane < kW; ++lane) {
      ASSERT_LT(bt.t[lane], t_max) << "lane " << lane << " is not a real timestep";
      if (lane < bt.real_lanes) {
        seen.insert(bt.t[lane]);
        real.insert(bt.t[lane]);
      }
    }
    for (std::size_t lane = bt.real_lanes; lane < kW; ++lane) {
      EXPECT_TRUE(real.count(bt.t[lane])) << "padding repeats a timestep of its own batch";
    }
  }
  ASSERT_EQ(seen.size(), t_max);
  for (std::size_t t = 0; t < t_max; ++t) EXPECT_EQ(seen.count(t), 1u) << "timestep " << t;
}

TEST(PackingTest, EveryTimestepOnceForManyLengths) {
  for (std::size_t t_max = 1; t_max <= 300; ++t_max) {
    ExpectPartition(Packing::kRake, t_max);
    ExpectPartition(Packing::kLinear, t_max);
  }
}

TEST(PackingTest, RakeMatchesThePaper) {
  // t_max = 20 at the paper's W = 8: num_batches = 3; batch 1 holds 1, 4, 7,
  // ..., 19, then pads (at W = 16: 2 batches, batch 1 holds 1, 3, ..., 19).
  const std::size_t nb = NumBatches(20);
  ASSERT_EQ(nb, (20 + kW - 1) / kW);
  const BatchTimesteps bt = PackTimesteps(Packing::kRake, 1, 20);
  std::size_t lane = 0;
  for (std::size_t t = 1; t < 20; t += nb, ++lane) EXPECT_EQ(bt.t[lane], t) << "lane " << lane;
  EXPECT_EQ(bt.real_lanes, lane);
  if (kW == 8) {
    EXPECT_EQ(bt.real_lanes, 7u);
  }
  for (; lane < kW; ++lane) EXPECT_EQ(bt.t[lane], 1u);
}

TEST(PackingTest, LinearIsConsecutive) {
  // The last batch of 20 timesteps: 16..19 at W = 8 (batch 2) and W = 16 (batch 1).
  const std::size_t last = NumBatches(20) - 1, start = last * kW;
  const BatchTimesteps bt = PackTimesteps(Packing::kLinear, last, 20);
  for (std::size_t lane = 0; lane < 20 - start; ++lane) EXPECT_EQ(bt.t[lane], start + lane);
  EXPECT_EQ(bt.real_lanes, 20 - start);
  for (std::size_t lane = 20 - start; lane < kW; ++lane) EXPECT_EQ(bt.t[lane], 19u);
}

// Every dimension, those with a fixed-size copy (2, 3, 6, 7) and the others,
// against a plain transposition.
TEST(PackingTest, GathersStructureOfArraysInEveryDimension) {
  for (int dim = 1; dim <= 12; ++dim) {
    SCOPED_TRACE(dim);
    const std::size_t t_max = 37;
    std::vector<float> states(t_max * dim);
    for (std::size_t k = 0; k < states.size(); ++k) states[k] = 0.5f * k - 3.0f;
    for (std::size_t b = 0; b < NumBatches(t_max); ++b) {
      const BatchTimesteps bt = PackTimesteps(Packing::kRake, b, t_max);
      LaneStates lanes;
      for (std::size_t lane = 0; lane < kW; ++lane) lanes[lane] = states.data() + bt.t[lane] * dim;
      std::vector<float> soa(dim * kW + 1, -1.0f);
      PackCfgBatch(lanes, dim, soa.data());
      for (int j = 0; j < dim; ++j) {
        for (std::size_t lane = 0; lane < kW; ++lane) {
          ASSERT_EQ(soa[j * kW + lane], states[bt.t[lane] * dim + j])
              << "j " << j << " lane " << lane;
        }
      }
      EXPECT_EQ(soa[dim * kW], -1.0f);  // nothing written past the batch
    }
  }
}

}  // namespace
}  // namespace vamrmp
