// The scalar reference of every FloatBatch / MaskBatch operation.
//
// One plain loop per operation over W lanes, written for obviousness, not
// speed. batch_test.cc checks the SIMD batches against these lane by lane; the
// scalar baselines of the benchmarks are written in the same style.
//
//   vamrmp::ScalarBatch<8> a = vamrmp::ScalarBatch<8>::Broadcast(2.0f);
//   vamrmp::ScalarMask<8> m = a < b;
//   int first = m.FirstSetLane();
#ifndef VAMRMP_SIMD_SCALAR_BATCH_H_
#define VAMRMP_SIMD_SCALAR_BATCH_H_

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "simd/width.h"

namespace vamrmp {

template <std::size_t W = kBatchWidth>
struct ScalarMask {
  std::array<bool, W> lane{};

  static ScalarMask FromBits(uint32_t bits) {
    ScalarMask m;
    for (std::size_t i = 0; i < W; ++i) m.lane[i] = (bits >> i) & 1u;
    return m;
  }
  uint32_t Bits() const {
    uint32_t bits = 0;
    for (std::size_t i = 0; i < W; ++i) bits |= uint32_t{lane[i]} << i;
    return bits;
  }
  bool AnyTrue() const {
    for (bool b : lane) if (b) return true;
    return false;
  }
  bool AllTrue() const {
    for (bool b : lane) if (!b) return false;
    return true;
  }
  bool NoneTrue() const { return !AnyTrue(); }
  std::size_t CountTrue() const {
    std::size_t n = 0;
    for (bool b : lane) n += b;
    return n;
  }
  int FirstSetLane() const {
    for (std::size_t i = 0; i < W; ++i) if (lane[i]) return static_cast<int>(i);
    return -1;
  }
  template <class F>
  static ScalarMask Zip(const ScalarMask& a, const ScalarMask& b, F f) {
    ScalarMask r;
    for (std::size_t i = 0; i < W; ++i) r.lane[i] = f(a.lane[i], b.lane[i]);
    return r;
  }
  friend ScalarMask operator&(const ScalarMask& a, const ScalarMask& b) {
    return Zip(a, b, [](bool x, bool y) { return x && y; });
  }
  friend ScalarMask operator|(const ScalarMask& a, const ScalarMask& b) {
    return Zip(a, b, [](bool x, bool y) { return x || y; });
  }
  friend ScalarMask operator^(const ScalarMask& a, const ScalarMask& b) {
    return Zip(a, b, [](bool x, bool y) { return x != y; });
  }
  friend ScalarMask operator~(const ScalarMask& a) {
    ScalarMask r;
    for (std::size_t i = 0; i < W; ++i) r.lane[i] = !a.lane[i];
    return r;
  }
  friend ScalarMask AndNot(const ScalarMask& a, const ScalarMask& b) {
    return Zip(a, b, [](bool x, bool y) { return !x && y; });
  }
};

template <std::size_t W = kBatchWidth>
struct ScalarBatch {
  std::array<float, W> lane{};

  static ScalarBatch Load(const float* p) {
    ScalarBatch b;
    for (std::size_t i = 0; i < W; ++i) b.lane[i] = p[i];
    return b;
  }
  static ScalarBatch Broadcast(float x) {
    ScalarBatch b;
    b.lane.fill(x);
    return b;
  }
  void Store(float* p) const {
    for (std::size_t i = 0; i < W; ++i) p[i] = lane[i];
  }

  template <class F>
  static ScalarBatch Map(const ScalarBatch& a, F f) {
    ScalarBatch r;
    for (std::size_t i = 0; i < W; ++i) r.lane[i] = f(a.lane[i]);
    return r;
  }
  template <class F>
  static ScalarBatch Map(const ScalarBatch& a, const ScalarBatch& b, F f) {
    ScalarBatch r;
    for (std::size_t i = 0; i < W; ++i) r.lane[i] = f(a.lane[i], b.lane[i]);
    return r;
  }
  template <class F>
  static ScalarMask<W> Compare(const ScalarBatch& a, const ScalarBatch& b, F f) {
    ScalarMask<W> r;
    for (std::size_t i = 0; i < W; ++i) r.lane[i] = f(a.lane[i], b.lane[i]);
    return r;
  }

  friend ScalarBatch operator+(const ScalarBatch& a, const ScalarBatch& b) {
    return Map(a, b, [](float x, float y) { return x + y; });
  }
  friend ScalarBatch operator-(const ScalarBatch& a, const ScalarBatch& b) {
    return Map(a, b, [](float x, float y) { return x - y; });
  }
  friend ScalarBatch operator*(const ScalarBatch& a, const ScalarBatch& b) {
    return Map(a, b, [](float x, float y) { return x * y; });
  }
  friend ScalarBatch operator/(const ScalarBatch& a, const ScalarBatch& b) {
    return Map(a, b, [](float x, float y) { return x / y; });
  }
  friend ScalarBatch operator-(const ScalarBatch& a) {
    return Map(a, [](float x) { return -x; });
  }
  friend ScalarMask<W> operator<(const ScalarBatch& a, const ScalarBatch& b) {
    return Compare(a, b, [](float x, float y) { return x < y; });
  }
  friend ScalarMask<W> operator<=(const ScalarBatch& a, const ScalarBatch& b) {
    return Compare(a, b, [](float x, float y) { return x <= y; });
  }
  friend ScalarMask<W> operator>(const ScalarBatch& a, const ScalarBatch& b) {
    return Compare(a, b, [](float x, float y) { return x > y; });
  }
  friend ScalarMask<W> operator>=(const ScalarBatch& a, const ScalarBatch& b) {
    return Compare(a, b, [](float x, float y) { return x >= y; });
  }
  friend ScalarMask<W> operator==(const ScalarBatch& a, const ScalarBatch& b) {
    return Compare(a, b, [](float x, float y) { return x == y; });
  }
  friend ScalarMask<W> operator!=(const ScalarBatch& a, const ScalarBatch& b) {
    return Compare(a, b, [](float x, float y) { return x != y; });
  }
};

// a * b + c with a single rounding (std::fma).
template <std::size_t W>
ScalarBatch<W> MulAdd(const ScalarBatch<W>& a, const ScalarBatch<W>& b,
                      const ScalarBatch<W>& c) {
  ScalarBatch<W> r;
  for (std::size_t i = 0; i < W; ++i) r.lane[i] = std::fma(a.lane[i], b.lane[i], c.lane[i]);
  return r;
}
// c - a * b with a single rounding.
template <std::size_t W>
ScalarBatch<W> NegMulAdd(const ScalarBatch<W>& a, const ScalarBatch<W>& b,
                         const ScalarBatch<W>& c) {
  ScalarBatch<W> r;
  for (std::size_t i = 0; i < W; ++i) r.lane[i] = std::fma(-a.lane[i], b.lane[i], c.lane[i]);
  return r;
}
template <std::size_t W>
ScalarBatch<W> Sqrt(const ScalarBatch<W>& a) {
  return ScalarBatch<W>::Map(a, [](float x) { return std::sqrt(x); });
}
template <std::size_t W>
ScalarBatch<W> Min(const ScalarBatch<W>& a, const ScalarBatch<W>& b) {
  return ScalarBatch<W>::Map(a, b, [](float x, float y) { return x < y ? x : y; });
}
template <std::size_t W>
ScalarBatch<W> Max(const ScalarBatch<W>& a, const ScalarBatch<W>& b) {
  return ScalarBatch<W>::Map(a, b, [](float x, float y) { return x > y ? x : y; });
}
template <std::size_t W>
ScalarBatch<W> Abs(const ScalarBatch<W>& a) {
  return ScalarBatch<W>::Map(a, [](float x) { return std::fabs(x); });
}
template <std::size_t W>
ScalarBatch<W> Select(const ScalarMask<W>& m, const ScalarBatch<W>& yes,
                      const ScalarBatch<W>& no) {
  ScalarBatch<W> r;
  for (std::size_t i = 0; i < W; ++i) r.lane[i] = m.lane[i] ? yes.lane[i] : no.lane[i];
  return r;
}
template <std::size_t W>
float ReduceMin(const ScalarBatch<W>& a) {
  float m = a.lane[0];
  for (std::size_t i = 1; i < W; ++i) m = a.lane[i] < m ? a.lane[i] : m;
  return m;
}
template <std::size_t W>
float ReduceMax(const ScalarBatch<W>& a) {
  float m = a.lane[0];
  for (std::size_t i = 1; i < W; ++i) m = a.lane[i] > m ? a.lane[i] : m;
  return m;
}
// The scalar twin of SinCos in batch-inl.h: the same float operations in
// the same order (contraction is off in our copts), hence the same bits.
inline void ScalarSinCos(float x, float* sin_x, float* cos_x) {
  constexpr float kTwoOverPi = 0.636619772367581343f;
  constexpr float kRoundMagic = 12582912.0f;  // 1.5 * 2^23: rounds to nearest even
  constexpr float kPiOver2Hi = 1.5703125f, kPiOver2Mid = 4.837512969970703125e-4f,
                  kPiOver2Lo = 7.54978995489188216e-8f;
  constexpr float kSin1 = -1.6666654611e-1f, kSin2 = 8.3321608736e-3f,
                  kSin3 = -1.9515295891e-4f;
  constexpr float kCos1 = 4.166664568298827e-2f, kCos2 = -1.388731625493765e-3f,
                  kCos3 = 2.443315711809948e-5f;
  const float t = x * kTwoOverPi + kRoundMagic;
  const float q = t - kRoundMagic;
  float r = x - q * kPiOver2Hi;
  r = r - q * kPiOver2Mid;
  r = r - q * kPiOver2Lo;
  const float z = r * r;
  const float ps = kSin1 + z * (kSin2 + z * kSin3);
  const float s = r + (r * z) * ps;
  const float pc = kCos1 + z * (kCos2 + z * kCos3);
  const float c = (1.0f - 0.5f * z) + (z * z) * pc;
  // The quadrant from t's low bits, as SinCos (simd/batch-inl.h) reads it.
  int32_t n;
  std::memcpy(&n, &t, sizeof n);
  const float sv = (n & 1) ? c : s;
  const float cv = (n & 1) ? s : c;
  *sin_x = (n & 2) ? -sv : sv;
  *cos_x = ((n + 1) & 2) ? -cv : cv;
}

template <std::size_t W>
void SinCos(const ScalarBatch<W>& a, ScalarBatch<W>* s, ScalarBatch<W>* c) {
  for (std::size_t i = 0; i < W; ++i) ScalarSinCos(a.lane[i], &s->lane[i], &c->lane[i]);
}

template <std::size_t W>
ScalarBatch<W> Sin(const ScalarBatch<W>& a) {
  return ScalarBatch<W>::Map(a, [](float x) { return std::sin(x); });
}
template <std::size_t W>
ScalarBatch<W> Cos(const ScalarBatch<W>& a) {
  return ScalarBatch<W>::Map(a, [](float x) { return std::cos(x); });
}

}  // namespace vamrmp

#endif  // VAMRMP_SIMD_SCALAR_BATCH_H_
