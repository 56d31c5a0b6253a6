// Fixed-width float batches over Highway: the vocabulary of every kernel.
//
// Include this only inside a Highway per-target section (after
// hwy/foreach_target.h, between HWY_BEFORE_NAMESPACE/HWY_AFTER_NAMESPACE), as
// in Highway's skeleton example. It is re-included once per compiled target:
//
//   using B = vamrmp::HWY_NAMESPACE::FloatBatch<>;
//   B d2 = MulAdd(dx, dx, MulAdd(dy, dy, dz * dz));
//   if ((d2 <= r2).AnyTrue()) { ... }
//
// FloatBatch<W> holds W float lanes whatever the target: one AVX2 register,
// two 128-bit registers, the lower half of an AVX-512 register, or
// one lane at a time (HWY_SCALAR, the portable fallback: Highway's EMU128
// is disabled on GCC < 12.3 for a compiler bug). Behaviour is identical on all of them and equal, lane by lane,
// to simd/scalar_batch.h (tested in batch_test.cc), with two exceptions:
// Min/Max with a NaN operand and Sin/Cos, which are approximations with the
// error bound stated in batch_test.cc.

// Per-target include guard (Highway's idiom): toggled once per target.
#if defined(VAMRMP_SIMD_BATCH_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VAMRMP_SIMD_BATCH_INL_H_
#undef VAMRMP_SIMD_BATCH_INL_H_
#else
#define VAMRMP_SIMD_BATCH_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include "hwy/contrib/math/math-inl.h"
#include "hwy/highway.h"
#include "simd/width.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

template <std::size_t W>
class MaskBatch;

template <std::size_t W = kBatchWidth>
class FloatBatch {
 public:
  using D = hn::CappedTag<float, W>;
  using V = hn::Vec<D>;
  static constexpr std::size_t kWidth = W;
  static constexpr std::size_t kLanesPerVector = hn::MaxLanes(D());
  static constexpr std::size_t kVectors = W / kLanesPerVector;
  static_assert(kVectors * kLanesPerVector == W,
                "W must be a multiple of the target's lane count");

  FloatBatch() = default;

  // Loads W floats; `p` need not be aligned.
  static HWY_INLINE FloatBatch Load(const float* HWY_RESTRICT p) {
    FloatBatch b;
    for (std::size_t i = 0; i < kVectors; ++i) {
      b.v_[i] = hn::LoadU(D(), p + i * kLanesPerVector);
    }
    return b;
  }
  static HWY_INLINE FloatBatch Broadcast(float x) {
    FloatBatch b;
    for (std::size_t i = 0; i < kVectors; ++i) b.v_[i] = hn::Set(D(), x);
    return b;
  }
  static HWY_INLINE FloatBatch Zero() { return Broadcast(0.0f); }

  // Stores W floats; `p` need not be aligned.
  HWY_INLINE void Store(float* HWY_RESTRICT p) const {
    for (std::size_t i = 0; i < kVectors; ++i) {
      hn::StoreU(v_[i], D(), p + i * kLanesPerVector);
    }
  }
  // One lane, for tests and result extraction (not for hot loops).
  HWY_INLINE float Lane(std::size_t lane) const {
    HWY_ALIGN float tmp[W];
    Store(tmp);
    return tmp[lane];
  }

  HWY_INLINE V& vec(std::size_t i) { return v_[i]; }
  HWY_INLINE const V& vec(std::size_t i) const { return v_[i]; }

  template <class F>
  static HWY_INLINE FloatBatch Map(const FloatBatch& a, F f) {
    FloatBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) r.v_[i] = f(a.v_[i]);
    return r;
  }
  template <class F>
  static HWY_INLINE FloatBatch Map(const FloatBatch& a, const FloatBatch& b,
                                   F f) {
    FloatBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) r.v_[i] = f(a.v_[i], b.v_[i]);
    return r;
  }
  template <class F>
  static HWY_INLINE FloatBatch Map(const FloatBatch& a, const FloatBatch& b,
                                   const FloatBatch& c, F f) {
    FloatBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) {
      r.v_[i] = f(a.v_[i], b.v_[i], c.v_[i]);
    }
    return r;
  }
  template <class F>
  static HWY_INLINE MaskBatch<W> Compare(const FloatBatch& a,
                                         const FloatBatch& b, F f);

 private:
  V v_[kVectors];
};

template <std::size_t W = kBatchWidth>
class MaskBatch {
 public:
  using D = typename FloatBatch<W>::D;
  using M = hn::Mask<D>;
  static constexpr std::size_t kLanesPerVector = FloatBatch<W>::kLanesPerVector;
  static constexpr std::size_t kVectors = FloatBatch<W>::kVectors;
  static_assert(W <= 32, "Bits() packs lanes into 32 bits");

  MaskBatch() = default;

  static HWY_INLINE MaskBatch None() { return FromBool(false); }
  static HWY_INLINE MaskBatch All() { return FromBool(true); }
  // Lane i is set iff bit i of `bits` is set.
  static HWY_INLINE MaskBatch FromBits(uint32_t bits) {
    HWY_ALIGN int32_t lanes[W];
    for (std::size_t i = 0; i < W; ++i) lanes[i] = ((bits >> i) & 1u) ? -1 : 0;
    const hn::RebindToSigned<D> di;
    MaskBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) {
      r.m_[i] = hn::RebindMask(
          D(), hn::Lt(hn::LoadU(di, lanes + i * kLanesPerVector), hn::Zero(di)));
    }
    return r;
  }

  HWY_INLINE bool AnyTrue() const {
    M any = m_[0];
    for (std::size_t i = 1; i < kVectors; ++i) any = hn::Or(any, m_[i]);
    return !hn::AllFalse(D(), any);
  }
  HWY_INLINE bool AllTrue() const {
    M all = m_[0];
    for (std::size_t i = 1; i < kVectors; ++i) all = hn::And(all, m_[i]);
    return hn::AllTrue(D(), all);
  }
  HWY_INLINE bool NoneTrue() const { return !AnyTrue(); }
  HWY_INLINE std::size_t CountTrue() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < kVectors; ++i) n += hn::CountTrue(D(), m_[i]);
    return n;
  }
  // Index of the lowest set lane, or -1 if none is set.
  HWY_INLINE int FirstSetLane() const {
    for (std::size_t i = 0; i < kVectors; ++i) {
      const intptr_t lane = hn::FindFirstTrue(D(), m_[i]);
      if (lane >= 0) return static_cast<int>(i * kLanesPerVector + lane);
    }
    return -1;
  }
  // Bit i set iff lane i is set.
  HWY_INLINE uint32_t Bits() const {
    uint32_t bits = 0;
    for (std::size_t i = 0; i < kVectors; ++i) {
      uint8_t bytes[8] = {0};
      hn::StoreMaskBits(D(), m_[i], bytes);
      uint32_t part = 0;
      for (std::size_t k = 0; k < (kLanesPerVector + 7) / 8; ++k) {
        part |= static_cast<uint32_t>(bytes[k]) << (8 * k);
      }
      if (kLanesPerVector < 32) part &= (1u << kLanesPerVector) - 1u;
      bits |= part << (i * kLanesPerVector);
    }
    return bits;
  }
  HWY_INLINE bool Lane(std::size_t lane) const { return (Bits() >> lane) & 1u; }

  HWY_INLINE M& mask(std::size_t i) { return m_[i]; }
  HWY_INLINE const M& mask(std::size_t i) const { return m_[i]; }

  friend HWY_INLINE MaskBatch operator&(const MaskBatch& a, const MaskBatch& b) {
    MaskBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) r.m_[i] = hn::And(a.m_[i], b.m_[i]);
    return r;
  }
  friend HWY_INLINE MaskBatch operator|(const MaskBatch& a, const MaskBatch& b) {
    MaskBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) r.m_[i] = hn::Or(a.m_[i], b.m_[i]);
    return r;
  }
  friend HWY_INLINE MaskBatch operator^(const MaskBatch& a, const MaskBatch& b) {
    MaskBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) r.m_[i] = hn::Xor(a.m_[i], b.m_[i]);
    return r;
  }
  friend HWY_INLINE MaskBatch operator~(const MaskBatch& a) {
    MaskBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) r.m_[i] = hn::Not(a.m_[i]);
    return r;
  }
  HWY_INLINE MaskBatch& operator|=(const MaskBatch& b) { return *this = *this | b; }
  HWY_INLINE MaskBatch& operator&=(const MaskBatch& b) { return *this = *this & b; }
  // ~a & b, one instruction on most targets.
  friend HWY_INLINE MaskBatch AndNot(const MaskBatch& a, const MaskBatch& b) {
    MaskBatch r;
    for (std::size_t i = 0; i < kVectors; ++i) r.m_[i] = hn::AndNot(a.m_[i], b.m_[i]);
    return r;
  }

 private:
  template <std::size_t>
  friend class FloatBatch;
  static HWY_INLINE MaskBatch FromBool(bool set) {
    MaskBatch r;
    const auto zero = hn::Zero(D());
    for (std::size_t i = 0; i < kVectors; ++i) {
      r.m_[i] = set ? hn::Eq(zero, zero) : hn::Lt(zero, zero);
    }
    return r;
  }
  M m_[kVectors];
};

template <std::size_t W>
template <class F>
HWY_INLINE MaskBatch<W> FloatBatch<W>::Compare(const FloatBatch& a,
                                               const FloatBatch& b, F f) {
  MaskBatch<W> r;
  for (std::size_t i = 0; i < kVectors; ++i) r.mask(i) = f(a.v_[i], b.v_[i]);
  return r;
}

// ---- Arithmetic -----------------------------------------------------------

template <std::size_t W>
HWY_INLINE FloatBatch<W> operator+(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Map(a, b, [](auto x, auto y) { return hn::Add(x, y); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> operator-(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Map(a, b, [](auto x, auto y) { return hn::Sub(x, y); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> operator*(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Map(a, b, [](auto x, auto y) { return hn::Mul(x, y); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> operator/(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Map(a, b, [](auto x, auto y) { return hn::Div(x, y); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> operator-(const FloatBatch<W>& a) {
  return FloatBatch<W>::Map(a, [](auto x) { return hn::Neg(x); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W>& operator+=(FloatBatch<W>& a, const FloatBatch<W>& b) {
  return a = a + b;
}
template <std::size_t W>
HWY_INLINE FloatBatch<W>& operator-=(FloatBatch<W>& a, const FloatBatch<W>& b) {
  return a = a - b;
}
template <std::size_t W>
HWY_INLINE FloatBatch<W>& operator*=(FloatBatch<W>& a, const FloatBatch<W>& b) {
  return a = a * b;
}

// a * b + c, fused (one rounding) where the target has FMA (AVX2, AVX-512);
// elsewhere a multiply and an add. Tests allow for either rounding.
template <std::size_t W>
HWY_INLINE FloatBatch<W> MulAdd(const FloatBatch<W>& a, const FloatBatch<W>& b,
                                const FloatBatch<W>& c) {
  return FloatBatch<W>::Map(a, b, c, [](auto x, auto y, auto z) { return hn::MulAdd(x, y, z); });
}
// c - a * b, fused like MulAdd.
template <std::size_t W>
HWY_INLINE FloatBatch<W> NegMulAdd(const FloatBatch<W>& a, const FloatBatch<W>& b,
                                   const FloatBatch<W>& c) {
  return FloatBatch<W>::Map(a, b, c, [](auto x, auto y, auto z) { return hn::NegMulAdd(x, y, z); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> Sqrt(const FloatBatch<W>& a) {
  return FloatBatch<W>::Map(a, [](auto x) { return hn::Sqrt(x); });
}
// Min/Max of a NaN operand are unspecified (they follow the x86 instruction).
template <std::size_t W>
HWY_INLINE FloatBatch<W> Min(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Map(a, b, [](auto x, auto y) { return hn::Min(x, y); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> Max(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Map(a, b, [](auto x, auto y) { return hn::Max(x, y); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> Abs(const FloatBatch<W>& a) {
  return FloatBatch<W>::Map(a, [](auto x) { return hn::Abs(x); });
}

// ---- Comparisons (IEEE: false for NaN, except !=) ---------------------------

template <std::size_t W>
HWY_INLINE MaskBatch<W> operator<(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Compare(a, b, [](auto x, auto y) { return hn::Lt(x, y); });
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> operator<=(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Compare(a, b, [](auto x, auto y) { return hn::Le(x, y); });
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> operator>(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Compare(a, b, [](auto x, auto y) { return hn::Gt(x, y); });
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> operator>=(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Compare(a, b, [](auto x, auto y) { return hn::Ge(x, y); });
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> operator==(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return FloatBatch<W>::Compare(a, b, [](auto x, auto y) { return hn::Eq(x, y); });
}
// IEEE (and C++) !=: true when either lane is NaN. Highway 1.0's Ne is the
// ordered comparison (false for NaN), so this is Not(Eq) instead.
template <std::size_t W>
HWY_INLINE MaskBatch<W> operator!=(const FloatBatch<W>& a, const FloatBatch<W>& b) {
  return ~(a == b);
}

// Lane i of the result is yes[i] where mask[i] is set, else no[i].
template <std::size_t W>
HWY_INLINE FloatBatch<W> Select(const MaskBatch<W>& mask, const FloatBatch<W>& yes,
                                const FloatBatch<W>& no) {
  FloatBatch<W> r;
  for (std::size_t i = 0; i < FloatBatch<W>::kVectors; ++i) {
    r.vec(i) = hn::IfThenElse(mask.mask(i), yes.vec(i), no.vec(i));
  }
  return r;
}

// ---- Horizontal reductions -----------------------------------------------

template <std::size_t W>
HWY_INLINE float ReduceMin(const FloatBatch<W>& a) {
  using D = typename FloatBatch<W>::D;
  auto m = a.vec(0);
  for (std::size_t i = 1; i < FloatBatch<W>::kVectors; ++i) m = hn::Min(m, a.vec(i));
  return hn::GetLane(hn::MinOfLanes(D(), m));
}
template <std::size_t W>
HWY_INLINE float ReduceMax(const FloatBatch<W>& a) {
  using D = typename FloatBatch<W>::D;
  auto m = a.vec(0);
  for (std::size_t i = 1; i < FloatBatch<W>::kVectors; ++i) m = hn::Max(m, a.vec(i));
  return hn::GetLane(hn::MaxOfLanes(D(), m));
}

// ---- Trigonometry -----------------------------------------------------------

// Sine and cosine of every lane from the same IEEE operations on every
// target: no FMA, no target-specific rounding instruction (k is rounded with
// the 1.5 * 2^23 trick, pure float adds), and our copts turn off contraction.
// The results are therefore bit-identical on AVX-512, AVX2, SSE4 and SCALAR,
// and equal to ScalarSinCos (simd/scalar_batch.h): kernels whose answers
// must not depend on the CPU (forward kinematics) use this. Cody-Waite
// reduction by pi/2, then minimax polynomials on [-pi/4, pi/4]; accurate to
// the bound in batch_test.cc for |x| < 1e4.
namespace sincos_internal {
inline constexpr float kTwoOverPi = 0.636619772367581343f;
inline constexpr float kRoundMagic = 12582912.0f;  // 1.5 * 2^23
inline constexpr float kPiOver2Hi = 1.5703125f;     // 8 significant bits: k * hi is exact
inline constexpr float kPiOver2Mid = 4.837512969970703125e-4f;
inline constexpr float kPiOver2Lo = 7.54978995489188216e-8f;
inline constexpr float kSin1 = -1.6666654611e-1f;
inline constexpr float kSin2 = 8.3321608736e-3f;
inline constexpr float kSin3 = -1.9515295891e-4f;
inline constexpr float kCos1 = 4.166664568298827e-2f;
inline constexpr float kCos2 = -1.388731625493765e-3f;
inline constexpr float kCos3 = 2.443315711809948e-5f;
}  // namespace sincos_internal

template <std::size_t W>
HWY_INLINE void SinCos(const FloatBatch<W>& x, FloatBatch<W>* sin_x, FloatBatch<W>* cos_x) {
  namespace k = sincos_internal;
  using D = typename FloatBatch<W>::D;
  const D d;
  const hn::RebindToSigned<D> di;
  for (std::size_t i = 0; i < FloatBatch<W>::kVectors; ++i) {
    const auto v = x.vec(i);
    const auto magic = hn::Set(d, k::kRoundMagic);
    // t holds round(x 2/pi) in its low mantissa bits (magic's exponent puts
    // the units bit at bit 0, and magic's own low bits are 0), so the
    // quadrant is read from t's bits: no float-to-int conversion.
    const auto t = hn::Add(hn::Mul(v, hn::Set(d, k::kTwoOverPi)), magic);
    const auto q = hn::Sub(t, magic);
    auto r = hn::Sub(v, hn::Mul(q, hn::Set(d, k::kPiOver2Hi)));
    r = hn::Sub(r, hn::Mul(q, hn::Set(d, k::kPiOver2Mid)));
    r = hn::Sub(r, hn::Mul(q, hn::Set(d, k::kPiOver2Lo)));
    const auto z = hn::Mul(r, r);
    auto ps = hn::Add(hn::Set(d, k::kSin2), hn::Mul(z, hn::Set(d, k::kSin3)));
    ps = hn::Add(hn::Set(d, k::kSin1), hn::Mul(z, ps));
    const auto s = hn::Add(r, hn::Mul(hn::Mul(r, z), ps));
    auto pc = hn::Add(hn::Set(d, k::kCos2), hn::Mul(z, hn::Set(d, k::kCos3)));
    pc = hn::Add(hn::Set(d, k::kCos1), hn::Mul(z, pc));
    const auto c = hn::Add(hn::Sub(hn::Set(d, 1.0f), hn::Mul(hn::Set(d, 0.5f), z)),
                           hn::Mul(hn::Mul(z, z), pc));
    // Quadrant n = q mod 4: sin x = (s, c, -s, -c)[n], cos x = (c, -s, -c, s)[n].
    const auto n = hn::BitCast(di, t);
    const auto one = hn::Set(di, 1), two = hn::Set(di, 2);
    const auto swap = hn::RebindMask(d, hn::Eq(hn::And(n, one), one));
    const auto sin_neg = hn::RebindMask(d, hn::Eq(hn::And(n, two), two));
    const auto cos_neg = hn::RebindMask(d, hn::Eq(hn::And(hn::Add(n, one), two), two));
    const auto sv = hn::IfThenElse(swap, c, s);
    const auto cv = hn::IfThenElse(swap, s, c);
    sin_x->vec(i) = hn::IfThenElse(sin_neg, hn::Neg(sv), sv);
    cos_x->vec(i) = hn::IfThenElse(cos_neg, hn::Neg(cv), cv);
  }
}

// Highway contrib/math Sin and Cos: more accurate over a wider range, but
// they use FMA where the target has it, so the last bit can differ between
// targets. For throughput-only uses; see SinCos above.

template <std::size_t W>
HWY_INLINE FloatBatch<W> Sin(const FloatBatch<W>& a) {
  using D = typename FloatBatch<W>::D;
  return FloatBatch<W>::Map(a, [](auto x) { return hn::Sin(D(), x); });
}
template <std::size_t W>
HWY_INLINE FloatBatch<W> Cos(const FloatBatch<W>& a) {
  using D = typename FloatBatch<W>::D;
  return FloatBatch<W>::Map(a, [](auto x) { return hn::Cos(D(), x); });
}

}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
