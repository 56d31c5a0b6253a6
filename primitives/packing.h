// PackCfgBatch: which timesteps of a path go into each SIMD batch.
//
// With num_batches = ceil(t_max / W):
//  - rake (MotionValidation): batch b holds timesteps b, b + num_batches,
//    ..., b + num_batches * (W - 1), spread evenly over the whole motion so
//    that a collision anywhere is likely to be met in the first batches;
//  - linear (FindFirstConflict): batch b holds b * W, ..., b * W + W - 1, so
//    the batches are checked in time order.
// Lanes past t_max repeat a real timestep of the same batch (rake: b; linear:
// t_max - 1), never garbage, and count once as effort.
//
//   const BatchTimesteps bt = PackTimesteps(Packing::kRake, b, t_max);
//   LaneStates s;
//   for (int lane = 0; lane < kBatchWidth; ++lane) s[lane] = path.StateAt(bt.t[lane]);
//   PackCfgBatch(s, path.dimension(), q);   // q[j * kBatchWidth + lane]
#ifndef VAMRMP_PRIMITIVES_PACKING_H_
#define VAMRMP_PRIMITIVES_PACKING_H_

#include <array>
#include <cstddef>

#include "simd/width.h"

namespace vamrmp {

enum class Packing { kRake, kLinear };

const char* PackingName(Packing p);

// Number of batches that cover t_max timesteps (ceil(t_max / W)).
inline std::size_t NumBatches(std::size_t t_max) {
  return (t_max + kBatchWidth - 1) / kBatchWidth;
}

struct BatchTimesteps {
  // The timestep of each lane.
  std::array<std::size_t, kBatchWidth> t;
  // Lanes 0..real_lanes-1 hold distinct timesteps; the rest repeat one.
  std::size_t real_lanes;
};

// The timesteps of batch b (0 <= b < NumBatches(t_max), t_max >= 1).
BatchTimesteps PackTimesteps(Packing packing, std::size_t b, std::size_t t_max);

// The states of one batch's lanes: states[lane] points to the `dimension`
// floats of the state at timestep t[lane] of a BatchTimesteps.
using LaneStates = std::array<const float*, kBatchWidth>;

namespace packing_internal {
template <int kDim>
void PackLanes(const LaneStates& states, int dimension, float* out) {
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    const float* q = states[lane];
    if constexpr (kDim > 0) {
#pragma GCC unroll 8
      for (int j = 0; j < kDim; ++j) out[j * kBatchWidth + lane] = q[j];
    } else {
      for (int j = 0; j < dimension; ++j) out[j * kBatchWidth + lane] = q[j];
    }
  }
}
}  // namespace packing_internal

// Gathers one batch's states into structure-of-arrays form:
// out[j * W + lane] = states[lane][j]. The robots' dimensions (a disc's 2,
// a ball's 3, the UR5's 6, the Panda's 7) run with the dimension as a
// constant, their copies unrolled: the loop over a run-time dimension, with
// a call per lane to find the state, cost about 400 instructions a Panda
// batch (callgrind on cage_validation), over a quarter of the FK's.
inline void PackCfgBatch(const LaneStates& states, int dimension, float* out) {
  switch (dimension) {
    case 2:
      return packing_internal::PackLanes<2>(states, dimension, out);
    case 3:
      return packing_internal::PackLanes<3>(states, dimension, out);
    case 6:
      return packing_internal::PackLanes<6>(states, dimension, out);
    case 7:
      return packing_internal::PackLanes<7>(states, dimension, out);
    default:
      return packing_internal::PackLanes<0>(states, dimension, out);
  }
}

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_PACKING_H_
