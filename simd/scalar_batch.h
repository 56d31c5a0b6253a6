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
