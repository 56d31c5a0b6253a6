#include "simd/simd_benchmark_scalar.h"

#include <cmath>

namespace vamrmp {
namespace bench {

uint32_t AllPairsOverlapScalar(const float* ax, const float* ay, const float* az, const float* ar,
                               std::size_t a_count, const float* bx, const float* by,
                               const float* bz, const float* br, std::size_t b_count,
                               std::size_t lanes) {
  uint32_t hits = 0;
  for (std::size_t lane = 0; lane < lanes; ++lane) {
    bool hit = false;
    for (std::size_t i = 0; i < a_count; ++i) {
      const float x = ax[i * lanes + lane], y = ay[i * lanes + lane], z = az[i * lanes + lane];
      for (std::size_t j = 0; j < b_count; ++j) {
        const float dx = x - bx[j * lanes + lane];
        const float dy = y - by[j * lanes + lane];
        const float dz = z - bz[j * lanes + lane];
        const float rr = ar[i] + br[j];
        hit |= dx * dx + dy * dy + dz * dz <= rr * rr;
      }
    }
    hits |= uint32_t{hit} << lane;
  }
  return hits;
}

void SinCosScalar(const float* x, float* s, float* c, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = std::sin(x[i]);
    c[i] = std::cos(x[i]);
  }
}

float FmaChainsScalar(std::size_t iterations) {
  // Eight named chains, so they stay in registers (a loop over an array of
  // them kept it on the stack: a load and a store per step).
  float a0 = 1.0f, a1 = 1.1f, a2 = 1.2f, a3 = 1.3f, a4 = 1.4f, a5 = 1.5f, a6 = 1.6f, a7 = 1.7f;
  auto step = [](float a) { return a * 0.999999f + 1e-7f; };  // no FMA on baseline x86-64
  for (std::size_t it = 0; it < iterations; ++it) {
    a0 = step(a0), a1 = step(a1), a2 = step(a2), a3 = step(a3);
    a4 = step(a4), a5 = step(a5), a6 = step(a6), a7 = step(a7);
  }
  return ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7));
}

}  // namespace bench
}  // namespace vamrmp
