// The planners' random generator: explicitly seeded, owned by one search,
// with the few draws the planners need. No process-global state, so a seed
// reproduces a run bit for bit on any machine with the same standard library.
//
//   Rng rng(options.seed);
//   const float x = rng.Uniform(lower[j], upper[j]);
//   std::shuffle(order.begin(), order.end(), rng.engine());
#ifndef VAMRMP_PLANNERS_RANDOM_H_
#define VAMRMP_PLANNERS_RANDOM_H_

#include <cstdint>
#include <random>

namespace vamrmp {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1): the top 24 bits of one draw, so every float value is
  // exactly representable and the mapping does not depend on the library's
  // distribution implementations.
  float Uniform01() { return static_cast<float>(engine_() >> 40) * (1.0f / 16777216.0f); }
  // Uniform in [lo, hi] (hi reached only by rounding).
  float Uniform(float lo, float hi) { return lo + (hi - lo) * Uniform01(); }
  // Uniform integer in [lo, hi]; requires lo <= hi. Modulo bias is below
  // 2^-40 for the ranges used here (time bounds, priorities).
  int64_t UniformInt(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return lo + static_cast<int64_t>(engine_() % span);
  }

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_RANDOM_H_
