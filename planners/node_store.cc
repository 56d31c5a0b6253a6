// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "planners/node_store.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <algorithm>
#include <cmath>
#include <limits>

#include "hwy/highway.h"
#include "planners/node_store.h"
#include "primitives/path.h"

// The scans, once per SIMD target: every lane does the scalar loop's IEEE
// operations in the scalar loop's order (subtract, multiply, add, coordinate
// by coordinate; no FMA), so the distances, and the answers, are the same
// bits on every target and as the scalar tail.
HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

float ScalarSquaredDistance(const float* const* columns, int dimension, std::size_t i,
                            const float* q) {
  float e = columns[0][i] - q[0];
  float d = e * e;
  for (int j = 1; j < dimension; ++j) {
    e = columns[j][i] - q[j];
    d += e * e;
  }
  return d;
}

// |node i - q|^2 for the lanes of nodes i, i + 1, ...
template <class D>
HWY_INLINE hn::Vec<D> SquaredDistanceLanes(D df, const float* const* columns, int dimension,
                                           std::size_t i, const float* q) {
  auto e = hn::Sub(hn::LoadU(df, columns[0] + i), hn::Set(df, q[0]));
  auto d = hn::Mul(e, e);
  for (int j = 1; j < dimension; ++j) {
    e = hn::Sub(hn::LoadU(df, columns[j] + i), hn::Set(df, q[j]));
    d = hn::Add(d, hn::Mul(e, e));
  }
  return d;
}

// Adds coordinates [j_begin, j_end) of four consecutive groups of lanes
// (nodes i .. i + 4 lanes - 1) to d[0..3]: four independent add chains hide
// the adder's latency (one chain is latency-bound at a quarter of the
// throughput); each lane's operations are those of the loop above (starting
// from +0: 0 + e * e is e * e, bit for bit).
template <class D>
HWY_INLINE void AddSquares4(D df, const float* const* columns, int j_begin, int j_end,
                            std::size_t i, const float* q, hn::Vec<D>* d) {
  const std::size_t lanes = hn::Lanes(df);
  for (int j = j_begin; j < j_end; ++j) {
    const float* c = columns[j] + i;
    const auto qj = hn::Set(df, q[j]);
    const auto e0 = hn::Sub(hn::LoadU(df, c), qj);
    const auto e1 = hn::Sub(hn::LoadU(df, c + lanes), qj);
    const auto e2 = hn::Sub(hn::LoadU(df, c + 2 * lanes), qj);
    const auto e3 = hn::Sub(hn::LoadU(df, c + 3 * lanes), qj);
    d[0] = hn::Add(d[0], hn::Mul(e0, e0));
    d[1] = hn::Add(d[1], hn::Mul(e1, e1));
    d[2] = hn::Add(d[2], hn::Mul(e2, e2));
    d[3] = hn::Add(d[3], hn::Mul(e3, e3));
  }
}

// The sums of AddSquares4 for kGroups (1 to 4) consecutive groups of lanes
// over every coordinate: the same operations per lane.
template <int kGroups, class D>
HWY_INLINE void AddSquares(D df, const float* const* columns, int dimension, std::size_t i,
                           const float* q, hn::Vec<D>* d) {
  const std::size_t lanes = hn::Lanes(df);
  for (int j = 0; j < dimension; ++j) {
    const float* c = columns[j] + i;
    const auto qj = hn::Set(df, q[j]);
#pragma GCC unroll 4
    for (int k = 0; k < kGroups; ++k) {
      const auto e = hn::Sub(hn::LoadU(df, c + k * lanes), qj);
      d[k] = hn::Add(d[k], hn::Mul(e, e));
    }
  }
}

}  // namespace

void SquaredDistancesImpl(const float* const* columns, int dimension, std::size_t n,
                          const float* q, float* out) {
  const hn::ScalableTag<float> df;
  const std::size_t lanes = hn::Lanes(df);
  std::size_t i = 0;
  for (; i + 4 * lanes <= n; i += 4 * lanes) {
    hn::Vec<decltype(df)> d[4] = {hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
    AddSquares4(df, columns, 0, dimension, i, q, d);
    for (std::size_t k = 0; k < 4; ++k) hn::StoreU(d[k], df, out + i + k * lanes);
  }
  for (; i + lanes <= n; i += lanes) {
    hn::StoreU(SquaredDistanceLanes(df, columns, dimension, i, q), df, out + i);
  }
  for (; i < n; ++i) out[i] = ScalarSquaredDistance(columns, dimension, i, q);
}

// The lowest index of the smallest |node i - q|^2 (n >= 1). Each lane keeps
// its own best (strictly smaller replaces, so the lane's lowest index wins a
// tie); the lanes are merged by value, then index.
int64_t NearestImpl(const float* const* columns, int dimension, std::size_t n, const float* q) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const std::size_t lanes = hn::Lanes(df);
  auto best = hn::Set(df, std::numeric_limits<float>::infinity());
  auto best_index = hn::Set(di, -1);
  auto index = hn::Iota(di, 0);
  const auto step = hn::Set(di, static_cast<int32_t>(lanes));
  std::size_t i = 0;
  // Partial sums only grow (adding a square never rounds a float sum down),
  // so four groups whose partial sums all reach `bound`, the best distance
  // of the nodes before them, cannot hold the answer (a tie goes to the
  // earlier node): they are dropped before their remaining coordinates.
  auto bound = best;
  constexpr int kCheckEvery = 8;
  for (; i + 4 * lanes <= n; i += 4 * lanes) {
    hn::Vec<decltype(df)> d[4] = {hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
    bool dropped = false;
    for (int j = 0; j < dimension && !dropped; j += kCheckEvery) {
      const int j_end = std::min(dimension, j + kCheckEvery);
      AddSquares4(df, columns, j, j_end, i, q, d);
      dropped = j_end < dimension &&
                hn::AllTrue(df, hn::And(hn::And(hn::Ge(d[0], bound), hn::Ge(d[1], bound)),
                                        hn::And(hn::Ge(d[2], bound), hn::Ge(d[3], bound))));
    }
    if (dropped) {
      index = hn::Add(index, hn::Set(di, static_cast<int32_t>(4 * lanes)));
      continue;
    }
    for (std::size_t k = 0; k < 4; ++k) {  // in index order, as one group at a time
      const auto closer = hn::Lt(d[k], best);
      best = hn::IfThenElse(closer, d[k], best);
      best_index = hn::IfThenElse(hn::RebindMask(di, closer), index, best_index);
      index = hn::Add(index, step);
    }
    bound = hn::MinOfLanes(df, best);
  }
  // The last 1 to 4 groups, the last one partial, in one pass of
  // independent add chains (one chain per group, or a node at a time, was
  // latency-bound: 28 dependent adds each). The columns are padded to whole
  // groups (kColumnPad below), so every load is within them; lanes at or
  // past n never win.
  if (i < n) {
    const std::size_t groups = (n - i + lanes - 1) / lanes;
    hn::Vec<decltype(df)> d[4] = {hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
    switch (groups) {
      case 1: AddSquares<1>(df, columns, dimension, i, q, d); break;
      case 2: AddSquares<2>(df, columns, dimension, i, q, d); break;
      case 3: AddSquares<3>(df, columns, dimension, i, q, d); break;
      default: AddSquares<4>(df, columns, dimension, i, q, d); break;
    }
    const auto count = hn::Set(di, static_cast<int32_t>(n));
    for (std::size_t k = 0; k < groups; ++k) {
      const auto real = hn::RebindMask(df, hn::Lt(index, count));
      const auto closer = hn::And(real, hn::Lt(d[k], best));
      best = hn::IfThenElse(closer, d[k], best);
      best_index = hn::IfThenElse(hn::RebindMask(di, closer), index, best_index);
      index = hn::Add(index, step);
    }
  }
  // The lanes merged in registers: the smallest distance, then the lowest
  // index among the lanes that hold it (a loop over stored lanes cost a
  // branch misprediction or two per query). No finite distance at all
  // (never, for finite coordinates): node 0, as the scalar scan answers.
  const auto min_d = hn::MinOfLanes(df, best);
  if (!(hn::GetLane(min_d) < std::numeric_limits<float>::infinity())) return 0;
  const auto at_min = hn::RebindMask(di, hn::Eq(best, min_d));
  const auto candidates =
      hn::IfThenElse(at_min, best_index, hn::Set(di, std::numeric_limits<int32_t>::max()));
  const int64_t result = hn::GetLane(hn::MinOfLanes(di, candidates));
  return result;
}

// NOLINTNEXTLINE(google-readability-namespace-comments)
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {

HWY_EXPORT(SquaredDistancesImpl);
HWY_EXPORT(NearestImpl);

// Columns grow by whole groups of this many nodes (the widest vector of
// floats), zero until written, so the nearest-neighbour scan loads whole
// vectors past the last node.
constexpr std::size_t kColumnPad = HWY_MAX_BYTES / sizeof(float);

void NodeStore::Init(int dimension, std::size_t reserve) {
  dimension_ = dimension;
  coords_.assign(dimension, {});
  const std::size_t padded = (reserve + kColumnPad - 1) / kColumnPad * kColumnPad;
  for (std::vector<float>& c : coords_) c.reserve(padded);
  padded_ = 0;
  parent_.clear();
  parent_.reserve(reserve);
  time_.clear();
  time_.reserve(reserve);
  dist_.reserve(reserve);
}

int NodeStore::Add(const float* q, int parent, int64_t time) {
  const std::size_t i = parent_.size();
  if (i == padded_) {
    padded_ += kColumnPad;
    for (std::vector<float>& c : coords_) c.resize(padded_, 0.0f);
  }
  for (int j = 0; j < dimension_; ++j) coords_[j][i] = q[j];
  parent_.push_back(parent);
  time_.push_back(time);
  return static_cast<int>(parent_.size() - 1);
}

std::vector<int> NodeStore::RootPath(int node) const {
  std::vector<int> chain;
  for (int n = node; n >= 0; n = parent_[n]) chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

const float* const* NodeStore::Columns() const {
  columns_.resize(coords_.size());
  for (std::size_t j = 0; j < coords_.size(); ++j) columns_[j] = coords_[j].data();
  return columns_.data();
}

void NodeStore::SquaredDistances(const float* q) const {
  dist_.resize(size());
  HWY_DYNAMIC_DISPATCH(SquaredDistancesImpl)(Columns(), dimension_, size(), q, dist_.data());
}

int NodeStore::Nearest(const float* q) const {
  return static_cast<int>(HWY_DYNAMIC_DISPATCH(NearestImpl)(Columns(), dimension_, size(), q));
}

int NodeStore::NearestReachable(const float* q, int64_t t, TimeDirection direction) const {
  constexpr float kStepsPerUnitSquared = float(kTimestepsPerUnit * kTimestepsPerUnit);
  SquaredDistances(q);
  const float* d = dist_.data();
  const bool forward = direction == TimeDirection::kForward;
  int best = -1;
  float best_score = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < size(); ++i) {
    const float dt = static_cast<float>(forward ? t - time_[i] : time_[i] - t);
    if (dt <= 0 || kStepsPerUnitSquared * d[i] > dt * dt) continue;
    const float s = d[i] + dt * dt / kStepsPerUnitSquared;
    if (s < best_score) {
      best_score = s;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void NodeStore::NearestK(const float* q, std::size_t k, std::vector<int>* out) const {
  SquaredDistances(q);
  const std::size_t n = std::min(k, size());
  out->resize(size());
  for (std::size_t i = 0; i < size(); ++i) (*out)[i] = static_cast<int>(i);
  const float* d = dist_.data();
  auto closer = [d](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); };
  std::partial_sort(out->begin(), out->begin() + n, out->end(), closer);
  out->resize(n);
}

bool Steer(const float* from, const float* to, double range, const ConfigurationSampler& space,
           float* out, double* fraction) {
  const int dim = space.dimension();
  double d2 = 0;
  for (int j = 0; j < dim; ++j) {
    const double e = static_cast<double>(to[j]) - static_cast<double>(from[j]);
    d2 += e * e;
  }
  if (d2 <= range * range) {
    std::copy(to, to + dim, out);
    if (fraction != nullptr) *fraction = 1.0;
    return true;
  }
  const double lambda = range / std::sqrt(d2);
  const float s = static_cast<float>(lambda);
  const std::vector<float>& lower = space.lower();
  const std::vector<float>& upper = space.upper();
  for (int j = 0; j < dim; ++j) {
    out[j] = std::clamp(from[j] + s * (to[j] - from[j]), lower[j], upper[j]);
  }
  if (fraction != nullptr) *fraction = lambda;
  return false;
}

bool SteerSpaceTime(const float* q_near, int64_t t_near, const float* q_s, int64_t t_s,
                    TimeDirection direction, double range, const ConfigurationSampler& space,
                    float* q_new, int64_t* t_new, bool* reached) {
  const bool forward = direction == TimeDirection::kForward;
  const int64_t span = forward ? t_s - t_near : t_near - t_s;
  if (span < 1) return false;
  const std::size_t dim = static_cast<std::size_t>(space.dimension());
  double lambda = 1;
  if (Steer(q_near, q_s, range, space, q_new, &lambda)) {
    *t_new = t_s;
    *reached = true;
    return MotionTimesteps({q_near, dim}, {q_new, dim}) <= span;
  }
  const int64_t steps =
      std::max<int64_t>(static_cast<int64_t>(std::ceil(lambda * static_cast<double>(span))),
                        MotionTimesteps({q_near, dim}, {q_new, dim}));
  if (steps > span) return false;
  *t_new = forward ? t_near + steps : t_near - steps;
  *reached = false;
  return true;
}

}  // namespace vamrmp
#endif  // HWY_ONCE
