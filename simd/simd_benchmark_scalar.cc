#include "simd/simd_benchmark_scalar.h"

#include <cmath>

namespace vamrmp {
namespace bench {

uint32_t AllPairsOverlapScalar(const float* ax, const float* ay, const float* az,
                               const float* ar, std::size_t a_count, const float* bx,
                               const float* by, const float* bz, const float* br,
                               std::size_t b_count, std::size_t lanes) {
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
  float acc[8];
  for (int k = 0; k < 8; ++k) acc[k] = 1.0f + 0.1f * k;
  for (std::size_t it = 0; it < iterations; ++it) {
    for (int k = 0; k < 8; ++k) acc[k] = acc[k] * 0.999999f + 1e-7f;  // no FMA instruction on baseline x86-64
  }
  float sum = 0;
  for (int k = 0; k < 8; ++k) sum += acc[k];
  return sum;
}

}  // namespace bench
}  // namespace vamrmp
