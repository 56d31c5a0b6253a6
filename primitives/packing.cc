#include "primitives/packing.h"

namespace vamrmp {

const char* PackingName(Packing p) { return p == Packing::kRake ? "rake" : "linear"; }

BatchTimesteps PackTimesteps(Packing packing, std::size_t b, std::size_t t_max) {
  const std::size_t num_batches = NumBatches(t_max);
  BatchTimesteps bt;
  bt.real_lanes = 0;
  for (std::size_t lane = 0; lane < kBatchWidth; ++lane) {
    const std::size_t t = packing == Packing::kRake ? b + num_batches * lane : b * kBatchWidth + lane;
    if (t < t_max) {
      bt.t[lane] = t;
      ++bt.real_lanes;
    } else {
      // Real timesteps fill the low lanes in both packings, so the padding
      // repeats one of them: lane 0 for rake, the batch's last real one for
      // linear (which keeps lanes in time order for FindFirstConflict).
      bt.t[lane] = packing == Packing::kRake ? b : t_max - 1;
    }
  }
  return bt;
}

}  // namespace vamrmp
