#include "planners/node_store.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "primitives/path.h"

namespace vamrmp {

void NodeStore::Init(int dimension, std::size_t reserve) {
  dimension_ = dimension;
  coords_.assign(dimension, {});
  for (std::vector<float>& c : coords_) c.reserve(reserve);
  parent_.clear();
  parent_.reserve(reserve);
  time_.clear();
  time_.reserve(reserve);
  dist_.reserve(reserve);
}

int NodeStore::Add(const float* q, int parent, int64_t time) {
  for (int j = 0; j < dimension_; ++j) coords_[j].push_back(q[j]);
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

void NodeStore::SquaredDistances(const float* q) const {
  const std::size_t n = size();
  dist_.resize(n);
  float* d = dist_.data();
  // The first coordinate writes, the others add: 0 + e * e would give the
  // same bits, this saves a pass.
  {
    const float* c = coords_[0].data();
    const float qj = q[0];
    for (std::size_t i = 0; i < n; ++i) {
      const float e = c[i] - qj;
      d[i] = e * e;
    }
  }
  for (int j = 1; j < dimension_; ++j) {
    const float* c = coords_[j].data();
    const float qj = q[j];
    for (std::size_t i = 0; i < n; ++i) {
      const float e = c[i] - qj;
      d[i] += e * e;
    }
  }
}

int NodeStore::Nearest(const float* q) const {
  SquaredDistances(q);
  const float* d = dist_.data();
  std::size_t best = 0;
  for (std::size_t i = 1; i < size(); ++i) {
    if (d[i] < d[best]) best = i;
  }
  return static_cast<int>(best);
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
