// Per-target robot collision kernels with hierarchical culling. Self and
// robot pairs: whole-robot bounds per lane (robot pairs), group bounds, then
// each group's spheres near the other group's bound (GroupPairOverlap).
// Environment: per-lane boxes of the robot and of its box groups against
// each obstacle's box, then group bounds by square-root-free tests, then
// the exact sphere tests (geometry/collision-inl.h; against cylinders a
// square-root-free pass over the spheres first).
//
// Include inside a Highway per-target section; dispatched entry points are
// in robots/collision.h.
//
//   const MaskBatch<> hit = hn::RobotVsEnvironmentKernel(layout, spheres_B, env_B, false);
//
// Culling never changes an answer: every sphere lies inside its group bound
// with a margin (kGroupBoundPad of robots/robot_loader.h), every group bound
// inside the lane bound and the lane boxes, and every cheap test errs
// towards "touching" by far more than float rounding, so a lane called
// apart has no overlapping spheres there.
// The masks are therefore those of the brute-force tests, bit for bit
// (collision_test.cc checks this against the scalar brute force on every
// target). Centres must be finite (the API boundary checks configurations).
//
// early_exit = false: exact per-lane masks (for FindFirstConflict).
// early_exit = true: empty iff the exact mask is empty, otherwise a non-empty
// subset of it.

#if defined(VAMRMP_ROBOTS_COLLISION_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VAMRMP_ROBOTS_COLLISION_INL_H_
#undef VAMRMP_ROBOTS_COLLISION_INL_H_
#else
#define VAMRMP_ROBOTS_COLLISION_INL_H_
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "geometry/collision-inl.h"
#include "geometry/environment_view.h"
#include "geometry/sphere_set.h"
#include "hwy/highway.h"
#include "robots/internal/generated_kernels.h"
#include "robots/kinematics-inl.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"
#include "simd/batch-inl.h"
#include "simd/width.h"

HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace robots_collision_internal {

// The kernels take W lanes: kBatchWidth, or 2 x kBatchWidth where two
// batches are checked in one pass (robots/collision_pair.cc); W follows
// from the SphereBatch (BasicSphereBatch<W>) or the FloatBatch<W> given.

// Lanes where two spheres (centres a, b; radii ra, rb per lane) are provably
// apart. Only a culling test, so its rounding need not match the reference:
// the bounds' margins absorb it.
template <std::size_t W>
HWY_INLINE MaskBatch<W> Apart(const FloatBatch<W>& ax, const FloatBatch<W>& ay,
                              const FloatBatch<W>& az, const FloatBatch<W>& bx,
                              const FloatBatch<W>& by, const FloatBatch<W>& bz,
                              const FloatBatch<W>& rr) {
  using FB = FloatBatch<W>;
  const FB dx = ax - bx, dy = ay - by, dz = az - bz;
  return MulAdd(dx, dx, MulAdd(dy, dy, dz * dz)) > rr * rr;
}

// A sphere source whose groups are all computed (ComputeSpheres,
// SpheresToWorld). The robot-pair kernel reads spheres through a source
// and asks for group g's (Need(g)) only once a test reaches them;
// LazyWorldSpheres (robots/kinematics-inl.h) maps them into the world
// frame then.
struct Complete {
  const SphereBatch& s;
  HWY_INLINE const SphereBatch& batch() const { return s; }
  HWY_INLINE void Need(std::size_t) const {}
};

template <std::size_t W>
HWY_INLINE bool Done(const MaskBatch<W>& hit, bool early_exit) {
  return early_exit ? hit.AnyTrue() : hit.AllTrue();
}

// Groups this small are tested sphere by sphere at once: filtering their
// spheres against the other bound first costs more than it saves
// (robots_benchmark, BM_PandaSelfOnly_Simd).
inline constexpr uint32_t kFilterMinPairs = 8;

// A sphere's radius in the cheap test before the exact one: far above the
// rounding of either (~1e-7 m), so "apart" there is "apart" in the exact
// test and in the scalar reference.
inline constexpr float kSphereCullPad = 1e-4f;

// Groups of more than this many spheres are tested whole against the other
// group (GroupPairOverlap's row list lives on the stack, its columns in a
// word).
inline constexpr uint32_t kMaxNear = 64;

// The indices i in [begin, end) where apart(i) (a mask) is not true in
// every lane, into idx, without a branch; returns how many. Listing first
// and then testing the listed ones replaces a branch per culling test,
// mispredicted whenever its outcome varies from batch to batch.
template <class ApartFn>
HWY_INLINE uint32_t ListNotApart(uint32_t begin, uint32_t end, uint32_t* idx,
                                 const ApartFn& apart) {
  uint32_t n = 0;
  for (uint32_t i = begin; i < end; ++i) {
    idx[n] = i;
    n += apart(i).AllTrue() ? 0 : 1;
  }
  return n;
}

// The same as bits: bit i - begin is set iff apart(i) is not true in every
// lane (end - begin <= 64). Cheaper than the list where the set bits are
// visited once: the bits are independent of each other, where each list
// entry's place depends on the previous test.
template <class ApartFn>
HWY_INLINE uint64_t NotApartBits(uint32_t begin, uint32_t end, const ApartFn& apart) {
  uint64_t bits = 0;
  for (uint32_t i = begin; i < end; ++i) {
    bits |= static_cast<uint64_t>(apart(i).AllTrue() ? 0 : 1) << (i - begin);
  }
  return bits;
}

// The sphere pairs a group pair's test visits: all of them (AllSpherePairs:
// robot pairs, padded checks with a pad beyond the padded lists'
// clearance) or those of a self pair that can touch, or come within the
// clearance of touching, somewhere within the joint bounds
// (ListedSpherePairs: RobotLayout::pair_rows or padded_pair_rows,
// robots/internal/self_pair_spheres.h). Row r is a sphere of the first
// group; Cols(r), bit k, sphere k of the second.
struct AllSpherePairs {
  uint32_t a0, na;
  HWY_INLINE uint32_t NumRows() const { return na; }
  HWY_INLINE uint32_t Row(uint32_t r) const { return a0 + r; }
  HWY_INLINE uint64_t Cols(uint32_t) const { return ~uint64_t{0}; }
};
struct ListedSpherePairs {
  const uint32_t* rows;
  const uint64_t* cols;
  uint32_t n;
  HWY_INLINE uint32_t NumRows() const { return n; }
  HWY_INLINE uint32_t Row(uint32_t r) const { return rows[r]; }
  HWY_INLINE uint64_t Cols(uint32_t r) const { return cols[r]; }
};
HWY_INLINE AllSpherePairs AllSpherePairsOf(const RobotLayout& L, std::size_t g) {
  return {L.group_begin[g], L.group_begin[g + 1] - L.group_begin[g]};
}
HWY_INLINE ListedSpherePairs SelfPairSpheres(const RobotLayout& L, std::size_t p) {
  const uint32_t r0 = L.pair_row_begin[p];
  return {L.pair_rows + r0, L.pair_row_cols + r0, L.pair_row_begin[p + 1] - r0};
}
// Those that can come within L.padded_pair_clearance of touching.
HWY_INLINE ListedSpherePairs PaddedSelfPairSpheres(const RobotLayout& L, std::size_t p) {
  const uint32_t r0 = L.padded_pair_row_begin[p];
  return {L.padded_pair_rows + r0, L.padded_pair_row_cols + r0,
          L.padded_pair_row_begin[p + 1] - r0};
}

// Lanes where sphere i of batch s is provably farther than `pad` from the
// bound of group g of batch o (centre cx, cy, cz), surface to surface.
// Culling only: the bound's margin absorbs the rounding.
// (Layouts: RobotLayout, or a generated layout's constants.)
template <class LayS, class LayO, std::size_t W>
HWY_INLINE MaskBatch<W> ApartFromGroupBound(const LayS& Ls, const BasicSphereBatch<W>& s,
                                            uint32_t i, const LayO& Lo, const FloatBatch<W>& cx,
                                            const FloatBatch<W>& cy, const FloatBatch<W>& cz,
                                            std::size_t g, float pad) {
  using FB = FloatBatch<W>;
  const std::size_t os = i * W;
  return Apart(FB::Load(s.x() + os), FB::Load(s.y() + os), FB::Load(s.z() + os), cx, cy, cz,
               FB::Broadcast(Ls.sphere_radius[i] + Lo.group_radius[g] + pad));
}

// Lanes where some sphere of group ga (of batch a) overlaps or touches some
// sphere of group gb (of batch b), over the sphere pairs `pairs` lists (the
// others are apart in every configuration). Exact (the sphere tests are
// geometry's); the culling inside only skips spheres that are apart from
// the other group's bound in every lane: first the rows near gb's bound,
// then only those rows against the columns near ga's bound.
// early_exit: as SphereSetsOverlap.
// kPadded: lanes where some pair of them is closer than `pad` (their
// surfaces less than pad apart), for the certified checks of
// primitives/motion_validation.cc; without it, pad is 0.
template <bool kPadded = false, class Pairs, std::size_t W>
HWY_INLINE MaskBatch<W> GroupPairOverlap(const RobotLayout& La, const BasicSphereBatch<W>& a,
                                         std::size_t ga, const RobotLayout& Lb,
                                         const BasicSphereBatch<W>& b, std::size_t gb,
                                         const Pairs& pairs, bool early_exit, float pad = 0.0f) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  const uint32_t a0 = La.group_begin[ga], a1 = La.group_begin[ga + 1];
  const uint32_t b0 = Lb.group_begin[gb], b1 = Lb.group_begin[gb + 1];
  const uint32_t na = a1 - a0, nb = b1 - b0;
  // Small pairs are tested whole, and so are groups of more than kMaxNear
  // spheres (the row list lives on the stack, the columns in a word).
  if (na > kMaxNear || nb > kMaxNear || (!kPadded && na * nb < kFilterMinPairs)) {
    if constexpr (kPadded) {  // (only groups of more than kMaxNear: rare, so a heap copy)
      std::vector<float> grown(La.sphere_radius + a0, La.sphere_radius + a1);
      for (float& r : grown) r += pad;
      SphereSetLanes sa = a.Spheres(La, a0, a1);
      sa.r = grown.data();
      return SphereSetsOverlap<W>(sa, b.Spheres(Lb, b0, b1), early_exit);
    } else {
      return SphereSetsOverlap<W>(a.Spheres(La, a0, a1), b.Spheres(Lb, b0, b1), early_exit);
    }
  }
  uint32_t rows[kMaxNear];  // indices into pairs' rows
  const std::size_t og = gb * W;
  const FB gbx = FB::Load(b.gx() + og), gby = FB::Load(b.gy() + og), gbz = FB::Load(b.gz() + og);
  const uint32_t nr = ListNotApart(0, pairs.NumRows(), rows, [&](uint32_t r) {
    return ApartFromGroupBound(La, a, pairs.Row(r), Lb, gbx, gby, gbz, gb, pad);
  });
  if (nr == 0) return MB::None();
  // Filtering the columns costs nb tests and saves nr per column dropped:
  // with one or two rows left, testing them against every column is cheaper
  // (a Panda's forearm row against its hand's 18 spheres, the common case).
  uint64_t near_cols = nb == 64 ? ~uint64_t{0} : (uint64_t{1} << nb) - 1;
  if (nr > 2) {
    const std::size_t oa = ga * W;
    const FB gax = FB::Load(a.gx() + oa), gay = FB::Load(a.gy() + oa), gaz = FB::Load(a.gz() + oa);
    near_cols = NotApartBits(b0, b1, [&](uint32_t j) {
      return ApartFromGroupBound(Lb, b, j, La, gax, gay, gaz, ga, pad);
    });
  }
  // The same tests, in the same order, as SphereSetsOverlap on the kept
  // pairs (the others are apart from every sphere of the other group).
  MB apart = MB::All();
  for (uint32_t k = 0; k < nr; ++k) {
    const uint32_t i = pairs.Row(rows[k]);
    const std::size_t oi = i * W;
    const FB ax = FB::Load(a.x() + oi), ay = FB::Load(a.y() + oi), az = FB::Load(a.z() + oi);
    const float ra = La.sphere_radius[i];
    for (uint64_t cols = near_cols & pairs.Cols(rows[k]); cols != 0; cols &= cols - 1) {
      const uint32_t j = b0 + static_cast<uint32_t>(__builtin_ctzll(cols));
      const std::size_t oj = j * W;
      const float rb = Lb.sphere_radius[j];
      const float rr = kPadded ? ra + rb + pad : ra + rb;
      const FB d2 = collision_internal::SquaredNorm3(
          ax - FB::Load(b.x() + oj), ay - FB::Load(b.y() + oj), az - FB::Load(b.z() + oj));
      apart &= d2 > FB::Broadcast(rr * rr);
    }
    if (early_exit ? !apart.AllTrue() : apart.NoneTrue()) break;
  }
  return ~apart;
}

}  // namespace robots_collision_internal

namespace robots_collision_internal {

// Self-collision over the model's group pairs; kPadded: pair p's spheres
// closer than pair_pad[p] count as touching.
template <bool kPadded, std::size_t W>
HWY_INLINE MaskBatch<W> SelfCollision(const RobotLayout& L, const BasicSphereBatch<W>& s,
                                      bool early_exit, const float* pair_pad) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  MB hit = MB::None();
  const float* gx = s.gx();
  const float* gy = s.gy();
  const float* gz = s.gz();
  // The pairs whose bounds touch in some lane are found first, as bits
  // (NotApartBits), then tested in order: a branch on each bound test was
  // mispredicted often (the Panda's forearm and hand bounds touch in every
  // batch, three other pairs in 55-77% of them). So BM_PandaSelfOnly_Simd
  // takes 0.91x the time and FK + self + cage 0.88x (robots_benchmark). The
  // same pairs in the same order, so the same mask.
  constexpr uint32_t kChunk = 64;  // pairs listed at a time (bits of a word)
  const uint32_t num_pairs = static_cast<uint32_t>(L.num_self_pairs);
  for (uint32_t p0 = 0; p0 < num_pairs; p0 += kChunk) {
    uint64_t bits = NotApartBits(p0, std::min(num_pairs, p0 + kChunk), [&](uint32_t p) {
      const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
      const std::size_t oa = a * W, ob = b * W;
      const float rr = L.group_radius[a] + L.group_radius[b];
      return Apart(FB::Load(gx + oa), FB::Load(gy + oa), FB::Load(gz + oa), FB::Load(gx + ob),
                   FB::Load(gy + ob), FB::Load(gz + ob),
                   FB::Broadcast(kPadded ? rr + pair_pad[p] : rr));
    });
    for (; bits != 0; bits &= bits - 1) {
      const uint32_t p = p0 + static_cast<uint32_t>(__builtin_ctzll(bits));
      const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
      if constexpr (kPadded) {
        // A pad within the padded lists' clearance reads them (the sphere
        // pairs left out stay farther apart than that); a larger one may
        // bridge any gap: every pair.
        const float pad = pair_pad[p];
        hit |=
            pad <= L.padded_pair_clearance
                ? GroupPairOverlap<true>(L, s, a, L, s, b, PaddedSelfPairSpheres(L, p), early_exit,
                                         pad)
                : GroupPairOverlap<true>(L, s, a, L, s, b, AllSpherePairsOf(L, a), early_exit, pad);
      } else {
        hit |= GroupPairOverlap(L, s, a, L, s, b, SelfPairSpheres(L, p), early_exit);
      }
      if (Done(hit, early_exit)) return hit;
    }
  }
  return hit;
}

// Calls f(integral_constant<I>) for I = 0, 1, ... N - 1 in order while it
// returns false: a loop unrolled at compile time, so the indices (and the
// constants they select) are constants in each call.
template <class F, std::size_t... I>
HWY_INLINE bool UnrolledUntil(const F& f, std::index_sequence<I...>) {
  return (f(std::integral_constant<std::size_t, I>{}) || ...);
}
template <std::size_t N, class F>
HWY_INLINE bool UnrolledUntil(const F& f) {
  return UnrolledUntil(f, std::make_index_sequence<N>{});
}

// NotApartBits over k = 0 .. N - 1, unrolled: apart(integral_constant<k>).
template <std::size_t N, class ApartFn>
HWY_INLINE uint64_t UnrolledNotApartBits(const ApartFn& apart) {
  static_assert(N <= 64, "bits of a word");
  uint64_t bits = 0;
  UnrolledUntil<N>([&](auto k) {
    bits |= static_cast<uint64_t>(apart(k).AllTrue() ? 0 : 1) << k;
    return false;
  });
  return bits;
}

// GroupPairOverlap for self pair P of a layout known at compile time (Lay:
// the RobotLayout arrays as static constexpr members): the same tests in the
// same order, on constants.
template <class Lay, std::size_t P, std::size_t W>
HWY_INLINE MaskBatch<W> FixedSelfPairOverlap(const BasicSphereBatch<W>& s, bool early_exit) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  constexpr uint32_t ga = Lay::self_pairs[2 * P], gb = Lay::self_pairs[2 * P + 1];
  constexpr uint32_t a0 = Lay::group_begin[ga], a1 = Lay::group_begin[ga + 1];
  constexpr uint32_t b0 = Lay::group_begin[gb], b1 = Lay::group_begin[gb + 1];
  constexpr uint32_t na = a1 - a0, nb = b1 - b0;
  constexpr uint32_t r0 = Lay::pair_row_begin[P];
  constexpr uint32_t num_rows = Lay::pair_row_begin[P + 1] - r0;
  if constexpr (na > kMaxNear || nb > kMaxNear || na * nb < kFilterMinPairs) {
    const std::size_t oa = a0 * W, ob = b0 * W;
    return SphereSetsOverlap<W>(
        SphereSetLanes{s.x() + oa, s.y() + oa, s.z() + oa, Lay::sphere_radius.data() + a0, na},
        SphereSetLanes{s.x() + ob, s.y() + ob, s.z() + ob, Lay::sphere_radius.data() + b0, nb},
        early_exit);
  } else {
    static_assert(num_rows <= na, "a pair's rows are spheres of its first group");
    // (The pad of 0 is the generic kernel's, for its bits.)
    constexpr Lay L{};
    constexpr std::size_t og = gb * W;
    const FB gbx = FB::Load(s.gx() + og), gby = FB::Load(s.gy() + og), gbz = FB::Load(s.gz() + og);
    const uint64_t near_rows = UnrolledNotApartBits<num_rows>([&](auto k) {
      return ApartFromGroupBound(L, s, Lay::pair_rows[r0 + k], L, gbx, gby, gbz, gb, 0.0f);
    });
    if (near_rows == 0) return MB::None();
    uint64_t near_cols = nb == 64 ? ~uint64_t{0} : (uint64_t{1} << nb) - 1;
    if (__builtin_popcountll(near_rows) > 2) {
      constexpr std::size_t oa = ga * W;
      const FB gax = FB::Load(s.gx() + oa), gay = FB::Load(s.gy() + oa),
               gaz = FB::Load(s.gz() + oa);
      near_cols = UnrolledNotApartBits<nb>(
          [&](auto k) { return ApartFromGroupBound(L, s, b0 + k, L, gax, gay, gaz, ga, 0.0f); });
    }
    MB apart = MB::All();
    UnrolledUntil<num_rows>([&](auto k) {
      if (((near_rows >> k) & 1) == 0) return false;
      constexpr uint32_t i = Lay::pair_rows[r0 + k];
      constexpr std::size_t oi = i * W;
      const FB ax = FB::Load(s.x() + oi), ay = FB::Load(s.y() + oi), az = FB::Load(s.z() + oi);
      constexpr float ra = Lay::sphere_radius[i];
      for (uint64_t cols = near_cols & Lay::pair_row_cols[r0 + k]; cols != 0; cols &= cols - 1) {
        const uint32_t j = b0 + static_cast<uint32_t>(__builtin_ctzll(cols));
        const std::size_t oj = j * W;
        const float rr = ra + Lay::sphere_radius[j];
        const FB d2 = collision_internal::SquaredNorm3(
            ax - FB::Load(s.x() + oj), ay - FB::Load(s.y() + oj), az - FB::Load(s.z() + oj));
        apart &= d2 > FB::Broadcast(rr * rr);
      }
      return early_exit ? !apart.AllTrue() : apart.NoneTrue();
    });
    return ~apart;
  }
}

// SelfCollision<false> for a layout known at compile time. Not inlined into
// its callers: robots_benchmark measured it faster out of line on AVX2
// (self alone 362-374 against 413-435 ns per batch, Zen 1).
template <class Lay, std::size_t W>
HWY_NOINLINE MaskBatch<W> FixedSelfCollision(const BasicSphereBatch<W>& s, bool early_exit) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  static_assert(Lay::kNumPairs <= 64, "pairs are bits of a word");
  const float* gx = s.gx();
  const float* gy = s.gy();
  const float* gz = s.gz();
  const uint64_t bits = UnrolledNotApartBits<Lay::kNumPairs>([&](auto p) {
    constexpr uint32_t a = Lay::self_pairs[2 * p], b = Lay::self_pairs[2 * p + 1];
    constexpr std::size_t oa = a * W, ob = b * W;
    return Apart(FB::Load(gx + oa), FB::Load(gy + oa), FB::Load(gz + oa), FB::Load(gx + ob),
                 FB::Load(gy + ob), FB::Load(gz + ob),
                 FB::Broadcast(Lay::group_radius[a] + Lay::group_radius[b]));
  });
  MB hit = MB::None();
  UnrolledUntil<Lay::kNumPairs>([&](auto p) {
    if (((bits >> p) & 1) == 0) return false;
    hit |= FixedSelfPairOverlap<Lay, p>(s, early_exit);
    return Done(hit, early_exit);
  });
  return hit;
}

}  // namespace robots_collision_internal

// Self-collision over the model's group pairs; on the constants of a
// generated model where the layout is one (RobotLayout::self_kernel).
template <std::size_t W>
HWY_INLINE MaskBatch<W> SelfCollisionKernel(const RobotLayout& L, const BasicSphereBatch<W>& s,
                                            bool early_exit) {
  namespace rci = robots_collision_internal;
  namespace ri = robots_internal;
#if HWY_TARGET != HWY_SCALAR  // (as the FK: one lane per vector, one code path)
  switch (L.self_kernel) {
    case ri::ChainKernel::kPanda59:
      return rci::FixedSelfCollision<ri::generated_panda59::SelfLayout>(s, early_exit);
    case ri::ChainKernel::kUr5:
      return rci::FixedSelfCollision<ri::generated_ur5::SelfLayout>(s, early_exit);
    case ri::ChainKernel::kPanda50:
      return rci::FixedSelfCollision<ri::generated_panda50::SelfLayout>(s, early_exit);
    case ri::ChainKernel::kPandaCovering:
      return rci::FixedSelfCollision<ri::generated_panda_covering::SelfLayout>(s, early_exit);
    case ri::ChainKernel::kWalk:
      break;
  }
#endif
  return rci::SelfCollision<false>(L, s, early_exit, nullptr);
}

// Lanes where some self pair p's spheres are closer than pair_pad[p] (>= 0;
// [L.num_self_pairs]): a conservative test for certified windows
// (primitives/motion_validation.cc), a superset of SelfCollisionKernel's.
template <std::size_t W>
HWY_INLINE MaskBatch<W> PaddedSelfCollisionKernel(const RobotLayout& L,
                                                  const BasicSphereBatch<W>& s,
                                                  const float* pair_pad, bool early_exit) {
  return robots_collision_internal::SelfCollision<true>(L, s, early_exit, pair_pad);
}

namespace robots_collision_internal {

// Culling against obstacle i of a type: lanes where a bound (centre x, y,
// z; radius R, the same in every lane) is provably apart from it. No square
// root: a cylinder is apart if the bound lies beyond a cap plane or outside
// the cylinder's side grown by R; sharper tests are not worth their cost
// at this level. The bound's margin absorbs rounding.
template <std::size_t W>
HWY_INLINE MaskBatch<W> CullApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                  const FloatBatch<W>& z, float R, const SphereObstacles& o,
                                  std::size_t i) {
  return collision_internal::ApartFromSphere(x, y, z, R, o, i);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> CullApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                  const FloatBatch<W>& z, float R, const CapsuleObstacles& o,
                                  std::size_t i) {
  return collision_internal::ApartFromCapsule(x, y, z, R, o, i);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> CullApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                  const FloatBatch<W>& z, float R, const CylinderObstacles& o,
                                  std::size_t i) {
  using FB = FloatBatch<W>;
  const FB vx = x - FB::Broadcast(o.cx[i]);
  const FB vy = y - FB::Broadcast(o.cy[i]);
  const FB vz = z - FB::Broadcast(o.cz[i]);
  const FB ux = FB::Broadcast(o.ux[i]), uy = FB::Broadcast(o.uy[i]), uz = FB::Broadcast(o.uz[i]);
  const FB h = MulAdd(vx, ux, MulAdd(vy, uy, vz * uz));
  const FB wx = vx - h * ux, wy = vy - h * uy, wz = vz - h * uz;
  const float rr = o.radius[i] + R;
  return (Abs(h) > FB::Broadcast(o.half_length[i] + R)) |
         (MulAdd(wx, wx, MulAdd(wy, wy, wz * wz)) > FB::Broadcast(rr * rr));
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> CullApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                  const FloatBatch<W>& z, float R, const CuboidObstacles& o,
                                  std::size_t i) {
  using FB = FloatBatch<W>;
  return collision_internal::ApartFromCuboid(x, y, z, FB::Broadcast(R * R), o, i);
}

// The axis-aligned cylinders (EnvironmentView's `axis`: along x, y or z
// in the robot's frame) and upright cuboids (`upright`), tested with
// geometry's aligned arithmetic: the same masks, fewer operations.
template <int kAxis>
struct Aligned {
  const CylinderObstacles& all;
};
struct Upright {
  const CuboidObstacles& all;
};

template <int kAxis, std::size_t W>
HWY_INLINE MaskBatch<W> CullApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                  const FloatBatch<W>& z, float R, const Aligned<kAxis>& a,
                                  std::size_t i) {
  using FB = FloatBatch<W>;
  const CylinderObstacles& o = a.all;
  FB along, u, v;
  collision_internal::SplitAtAxis<kAxis>(x - FB::Broadcast(o.cx[i]), y - FB::Broadcast(o.cy[i]),
                                         z - FB::Broadcast(o.cz[i]), along, u, v);
  const float rr = o.radius[i] + R;
  return (Abs(along) > FB::Broadcast(o.half_length[i] + R)) |
         (MulAdd(u, u, v * v) > FB::Broadcast(rr * rr));
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> CullApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                  const FloatBatch<W>& z, float R, const Upright& u,
                                  std::size_t i) {
  using FB = FloatBatch<W>;
  return collision_internal::ApartFromUprightCuboid(x, y, z, FB::Broadcast(R * R), u.all, i);
}

// The exact sphere test of geometry/collision-inl.h (the scalar reference's bits).
template <std::size_t W>
HWY_INLINE MaskBatch<W> ExactApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                   const FloatBatch<W>& z, float r, const SphereObstacles& o,
                                   std::size_t i) {
  return collision_internal::ApartFromSphere(x, y, z, r, o, i);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> ExactApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                   const FloatBatch<W>& z, float r, const CapsuleObstacles& o,
                                   std::size_t i) {
  return collision_internal::ApartFromCapsule(x, y, z, r, o, i);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> ExactApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                   const FloatBatch<W>& z, float r, const CylinderObstacles& o,
                                   std::size_t i) {
  using FB = FloatBatch<W>;
  return collision_internal::ApartFromCylinder(x, y, z, FB::Broadcast(r * r), o, i);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> ExactApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                   const FloatBatch<W>& z, float r, const CuboidObstacles& o,
                                   std::size_t i) {
  using FB = FloatBatch<W>;
  return collision_internal::ApartFromCuboid(x, y, z, FB::Broadcast(r * r), o, i);
}
template <int kAxis, std::size_t W>
HWY_INLINE MaskBatch<W> ExactApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                   const FloatBatch<W>& z, float r, const Aligned<kAxis>& a,
                                   std::size_t i) {
  using FB = FloatBatch<W>;
  return collision_internal::ApartFromAlignedCylinder<kAxis>(x, y, z, FB::Broadcast(r * r), a.all,
                                                             i);
}
template <std::size_t W>
HWY_INLINE MaskBatch<W> ExactApart(const FloatBatch<W>& x, const FloatBatch<W>& y,
                                   const FloatBatch<W>& z, float r, const Upright& u,
                                   std::size_t i) {
  using FB = FloatBatch<W>;
  return collision_internal::ApartFromUprightCuboid(x, y, z, FB::Broadcast(r * r), u.all, i);
}

// Lanes whose box [lo, hi] misses obstacle i's box (ObstacleBoxes: it
// already holds the obstacle with a margin for the rounding of both boxes).
template <std::size_t W>
HWY_INLINE MaskBatch<W> BoxesApart(const FloatBatch<W>* lo, const FloatBatch<W>* hi,
                                   const ObstacleBoxes& box, std::size_t i) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  MB apart = MB::None();
  for (int k = 0; k < 3; ++k) {
    apart |= (lo[k] > FB::Broadcast(box.hi[k][i])) | (hi[k] < FB::Broadcast(box.lo[k][i]));
  }
  return apart;
}

// Whether CullApart is cheaper than ExactApart for an obstacle type (no
// square root): only then does a sphere pass of the cheap test before the
// exact one pay. For the others the two are the same arithmetic, so a
// padded pass would only repeat the exact one.
template <class Obstacles>
inline constexpr bool kCheaperCull =
    std::is_same_v<Obstacles, CylinderObstacles> || std::is_same_v<Obstacles, Aligned<0>> ||
    std::is_same_v<Obstacles, Aligned<1>> || std::is_same_v<Obstacles, Aligned<2>>;

// Lanes where a sphere of group g touches obstacle i: the group bound by the
// cheap test, then (where it is cheaper, kCheaperCull) its spheres by the
// cheap test with the radius widened by a margin, so a sphere it calls
// apart is apart in the exact test too, then exactly.
template <class Obstacles, std::size_t W>
HWY_INLINE MaskBatch<W> GroupVsObstacle(const RobotLayout& L, const BasicSphereBatch<W>& s,
                                        std::size_t g, const Obstacles& all, std::size_t i) {
  using FB = FloatBatch<W>;
  using MB = MaskBatch<W>;
  const std::size_t o = g * W;
  if (CullApart(FB::Load(s.gx() + o), FB::Load(s.gy() + o), FB::Load(s.gz() + o), L.group_radius[g],
                all, i)
          .AllTrue()) {
    return MB::None();
  }
  const uint32_t k0 = L.group_begin[g], k1 = L.group_begin[g + 1];
  if constexpr (kCheaperCull<Obstacles>) {
    MB culled = MB::All();
    for (uint32_t k = k0; k < k1; ++k) {
      const std::size_t ok = k * W;
      culled &= CullApart(FB::Load(s.x() + ok), FB::Load(s.y() + ok), FB::Load(s.z() + ok),
                          L.sphere_radius[k] + kSphereCullPad, all, i);
    }
    if (culled.AllTrue()) return MB::None();
  }
  MB apart = MB::All();
  for (uint32_t k = k0; k < k1; ++k) {
    const std::size_t ok = k * W;
    apart &= ExactApart(FB::Load(s.x() + ok), FB::Load(s.y() + ok), FB::Load(s.z() + ok),
                        L.sphere_radius[k], all, i);
  }
  return ~apart;
}

// Per-lane boxes: [0] the whole robot's, [1 + k] box group k's.
template <std::size_t W>
struct LaneBoxes {
  FloatBatch<W> lo[1 + kMaxBoxGroups][3], hi[1 + kMaxBoxGroups][3];
};

template <std::size_t W>
HWY_INLINE void ComputeLaneBoxes(const RobotLayout& L, const BasicSphereBatch<W>& s,
                                 LaneBoxes<W>* b) {
  using FB = FloatBatch<W>;
  for (std::size_t k = 0; k < L.num_box_groups; ++k) {
    GroupsBox(L, s.gx(), s.gy(), s.gz(), L.box_begin[k], L.box_begin[k + 1], b->lo[1 + k],
              b->hi[1 + k]);
  }
  if (L.num_box_groups == 0) return;
  // The whole robot's box: the union of its box groups' (min and max are
  // exact, so the same box as over all its groups at once).
  FB lo_x = b->lo[1][0], lo_y = b->lo[1][1], lo_z = b->lo[1][2];
  FB hi_x = b->hi[1][0], hi_y = b->hi[1][1], hi_z = b->hi[1][2];
  for (std::size_t k = 1; k < L.num_box_groups; ++k) {
    lo_x = Min(lo_x, b->lo[1 + k][0]);
    lo_y = Min(lo_y, b->lo[1 + k][1]);
    lo_z = Min(lo_z, b->lo[1 + k][2]);
    hi_x = Max(hi_x, b->hi[1 + k][0]);
    hi_y = Max(hi_y, b->hi[1 + k][1]);
    hi_z = Max(hi_z, b->hi[1 + k][2]);
  }
  b->lo[0][0] = lo_x, b->lo[0][1] = lo_y, b->lo[0][2] = lo_z;
  b->hi[0][0] = hi_x, b->hi[0][1] = hi_y, b->hi[0][2] = hi_z;
}

// Obstacle i (of `all`, its box in `box`) box group by box group, each
// skipped if every lane's box of it misses the obstacle's, and their groups
// (GroupVsObstacle). Returns true when done.
template <class Obstacles, std::size_t W>
HWY_INLINE bool AccumulateObstacle(const RobotLayout& L, const BasicSphereBatch<W>& s,
                                   const LaneBoxes<W>& boxes, const ObstacleBoxes& box,
                                   const Obstacles& all, std::size_t i, bool early_exit,
                                   MaskBatch<W>& hit) {
  for (std::size_t bg = 0; bg < L.num_box_groups; ++bg) {
    if (L.num_box_groups > 1 && BoxesApart(boxes.lo[1 + bg], boxes.hi[1 + bg], box, i).AllTrue()) {
      continue;
    }
    for (std::size_t g = L.box_begin[bg]; g < L.box_begin[bg + 1]; ++g) {
      hit |= GroupVsObstacle(L, s, g, all, i);
      if (Done(hit, early_exit)) return true;
    }
  }
  return false;
}

// Obstacle by obstacle: skipped if its box misses every lane's box of the
// robot; else AccumulateObstacle, with the aligned arithmetic where the
// obstacle is axis-aligned or upright. Returns true when done.
template <class Obstacles, std::size_t W>
HWY_INLINE bool AccumulateObstacles(const RobotLayout& L, const BasicSphereBatch<W>& s,
                                    const LaneBoxes<W>& boxes, const Obstacles& all,
                                    bool early_exit, MaskBatch<W>& hit) {
  for (std::size_t i = 0; i < all.count; ++i) {
    if (BoxesApart(boxes.lo[0], boxes.hi[0], all.box, i).AllTrue()) continue;
    bool done;
    if constexpr (std::is_same_v<Obstacles, CylinderObstacles>) {
      switch (all.axis[i]) {
        case 0:
          done = AccumulateObstacle(L, s, boxes, all.box, Aligned<0>{all}, i, early_exit, hit);
          break;
        case 1:
          done = AccumulateObstacle(L, s, boxes, all.box, Aligned<1>{all}, i, early_exit, hit);
          break;
        case 2:
          done = AccumulateObstacle(L, s, boxes, all.box, Aligned<2>{all}, i, early_exit, hit);
          break;
        default:
          done = AccumulateObstacle(L, s, boxes, all.box, all, i, early_exit, hit);
      }
    } else if constexpr (std::is_same_v<Obstacles, CuboidObstacles>) {
      done = all.upright[i] != 0
                 ? AccumulateObstacle(L, s, boxes, all.box, Upright{all}, i, early_exit, hit)
                 : AccumulateObstacle(L, s, boxes, all.box, all, i, early_exit, hit);
    } else {
      done = AccumulateObstacle(L, s, boxes, all.box, all, i, early_exit, hit);
    }
    if (done) return true;
  }
  return false;
}

}  // namespace robots_collision_internal

// The robot's spheres (base frame) against an environment expressed in the
// same base frame. Obstacle by obstacle, so a group whose bound touches one
// post tests its spheres against that post only.
template <std::size_t W>
HWY_INLINE MaskBatch<W> EnvironmentCollisionKernel(const RobotLayout& L,
                                                   const BasicSphereBatch<W>& s,
                                                   const EnvironmentView& env, bool early_exit) {
  namespace rci = robots_collision_internal;
  MaskBatch<W> hit = MaskBatch<W>::None();
  if (env.empty()) return hit;
  rci::LaneBoxes<W> boxes;  // per lane, no roots (unlike LaneBound)
  rci::ComputeLaneBoxes(L, s, &boxes);
  if (rci::AccumulateObstacles(L, s, boxes, env.spheres, early_exit, hit) ||
      rci::AccumulateObstacles(L, s, boxes, env.capsules, early_exit, hit) ||
      rci::AccumulateObstacles(L, s, boxes, env.cylinders, early_exit, hit)) {
    return hit;
  }
  rci::AccumulateObstacles(L, s, boxes, env.cuboids, early_exit, hit);
  return hit;
}

// A state's check on spheres already computed: the environment, then
// self-collision (obstacles are hit far more often than the robot itself),
// the second skipped once the first decides (a hit with early_exit, every
// lane hit without).
template <std::size_t W>
HWY_INLINE MaskBatch<W> EnvironmentAndSelfKernel(const RobotLayout& L, const BasicSphereBatch<W>& s,
                                                 const EnvironmentView& env, bool early_exit) {
  MaskBatch<W> hit = EnvironmentCollisionKernel(L, s, env, early_exit);
  if (early_exit ? hit.AnyTrue() : hit.AllTrue()) return hit;
  hit |= SelfCollisionKernel(L, s, early_exit);
  return hit;
}

namespace robots_collision_internal {

// (kBatchWidth lanes only: robot pairs are never checked two batches at once.)
template <class SourceA, class SourceB>
HWY_INLINE MaskBatch<kBatchWidth> RobotRobotCollision(const RobotLayout& La, SourceA& src_a,
                                                      const RobotLayout& Lb, SourceB& src_b,
                                                      bool early_exit) {
  using FB = FloatBatch<kBatchWidth>;
  using MB = MaskBatch<kBatchWidth>;
  MB hit = MB::None();
  const SphereBatch& a = src_a.batch();
  const SphereBatch& b = src_b.batch();
  const FB bbx = FB::Load(b.bx()), bby = FB::Load(b.by()), bbz = FB::Load(b.bz());
  const FB bbr = FB::Load(b.br());
  if (Apart(FB::Load(a.bx()), FB::Load(a.by()), FB::Load(a.bz()), bbx, bby, bbz,
            FB::Load(a.br()) + bbr)
          .AllTrue()) {
    return hit;
  }
  // A's groups that touch B's bound, then for each the groups of B that
  // touch it, found as bits before they are tested (NotApartBits, as in
  // SelfCollisionKernel): the same pairs in the same order as a branch on
  // each bound test.
  constexpr uint32_t kChunk = 64;  // groups listed at a time (bits of a word)
  const uint32_t na = static_cast<uint32_t>(La.num_groups);
  const uint32_t nb = static_cast<uint32_t>(Lb.num_groups);
  for (uint32_t a0 = 0; a0 < na; a0 += kChunk) {
    uint64_t near_a = NotApartBits(a0, std::min(na, a0 + kChunk), [&](uint32_t ga) {
      const std::size_t oa = ga * kBatchWidth;
      return Apart(FB::Load(a.gx() + oa), FB::Load(a.gy() + oa), FB::Load(a.gz() + oa), bbx, bby,
                   bbz, FB::Broadcast(La.group_radius[ga]) + bbr);
    });
    for (; near_a != 0; near_a &= near_a - 1) {
      const uint32_t ga = a0 + static_cast<uint32_t>(__builtin_ctzll(near_a));
      const std::size_t oa = ga * kBatchWidth;
      const FB ax = FB::Load(a.gx() + oa), ay = FB::Load(a.gy() + oa), az = FB::Load(a.gz() + oa);
      const FB ar = FB::Broadcast(La.group_radius[ga]);
      for (uint32_t b0 = 0; b0 < nb; b0 += kChunk) {
        uint64_t near_b = NotApartBits(b0, std::min(nb, b0 + kChunk), [&](uint32_t gb) {
          const std::size_t ob = gb * kBatchWidth;
          return Apart(ax, ay, az, FB::Load(b.gx() + ob), FB::Load(b.gy() + ob),
                       FB::Load(b.gz() + ob), ar + FB::Broadcast(Lb.group_radius[gb]));
        });
        for (; near_b != 0; near_b &= near_b - 1) {
          const uint32_t gb = b0 + static_cast<uint32_t>(__builtin_ctzll(near_b));
          src_a.Need(ga);
          src_b.Need(gb);
          hit |= GroupPairOverlap(La, a, ga, Lb, b, gb, AllSpherePairsOf(La, ga), early_exit);
          if (Done(hit, early_exit)) return hit;
        }
      }
    }
  }
  return hit;
}

}  // namespace robots_collision_internal

// Two robots, both in the world frame (after SpheresToWorld, which also
// fills the lane bounds).
HWY_INLINE MaskBatch<kBatchWidth> RobotRobotCollisionKernel(const RobotLayout& La,
                                                            const SphereBatch& a,
                                                            const RobotLayout& Lb,
                                                            const SphereBatch& b, bool early_exit) {
  robots_collision_internal::Complete src_a{a}, src_b{b};
  return robots_collision_internal::RobotRobotCollision(La, src_a, Lb, src_b, early_exit);
}

// The same on world-frame spheres mapped group by group as the tests reach
// them (LazyWorldSpheres, after Compute()): the same mask, without mapping
// the groups that no test reaches.
HWY_INLINE MaskBatch<kBatchWidth> RobotRobotCollisionKernel(const RobotLayout& La,
                                                            LazyWorldSpheres& a,
                                                            const RobotLayout& Lb,
                                                            LazyWorldSpheres& b, bool early_exit) {
  return robots_collision_internal::RobotRobotCollision(La, a, Lb, b, early_exit);
}

}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
