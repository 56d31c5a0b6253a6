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
//   for (int lane = 0; lane < kBatchWidth; ++lane) Load(path.StateAt(bt.t[lane]));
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

// Gathers the states of `path`-like storage for one batch into
// structure-of-arrays form: out[j * W + lane] = state(t[lane])[j].
// `state_at(t)` returns a pointer to `dimension` floats.
template <class StateAt>
void PackCfgBatch(const BatchTimesteps& bt, int dimension, StateAt state_at, float* out) {
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    const float* q = state_at(bt.t[lane]);
    for (int j = 0; j < dimension; ++j) out[j * kBatchWidth + lane] = q[j];
  }
}

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_PACKING_H_
