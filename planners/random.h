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

namespace vamrmp {

// xoshiro256** (Blackman and Vigna), its state filled from the seed by
// SplitMix64: a 64-bit generator whose seeding costs four steps, where
// std::mt19937_64 fills 312 words (microseconds per Plan() call, more than
// a fast single-robot query's whole search). A UniformRandomBitGenerator,
// so std::shuffle takes it.
class Xoshiro256 {
 public:
  using result_type = uint64_t;
  explicit Xoshiro256(uint64_t seed) {
    for (uint64_t& w : s_) {
      seed += 0x9e3779b97f4a7c15ull;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      w = z ^ (z >> 31);
    }
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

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

  Xoshiro256& engine() { return engine_; }

 private:
  Xoshiro256 engine_;
};

}  // namespace vamrmp

#endif  // VAMRMP_PLANNERS_RANDOM_H_
