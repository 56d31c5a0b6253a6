#include "primitives/path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "absl/strings/str_format.h"

namespace vamrmp {

RobotPath::RobotPath(int dimension) : dimension_(dimension) {}

RobotPath::RobotPath(const RobotPath& other)
    : dimension_(other.dimension_), states_(other.states_), view_(other.view_) {
  ReadLike(other);
}

RobotPath::RobotPath(RobotPath&& other) noexcept
    : dimension_(other.dimension_), states_(std::move(other.states_)), view_(other.view_) {
  ReadLike(other);
  other.Clear();
}

RobotPath& RobotPath::operator=(const RobotPath& other) {
  if (this != &other) *this = RobotPath(other);
  return *this;
}

RobotPath& RobotPath::operator=(RobotPath&& other) noexcept {
  if (this == &other) return *this;
  dimension_ = other.dimension_;
  states_ = std::move(other.states_);
  view_ = other.view_;
  ReadLike(other);
  other.Clear();
  return *this;
}

void RobotPath::ReadLike(const RobotPath& other) {
  if (view_) {
    data_ = other.data_;
    count_ = other.count_;
  } else {
    Sync();
  }
}

absl::Status RobotPath::CheckStates(int dimension, absl::Span<const float> states) {
  if (dimension <= 0) {
    return absl::InvalidArgumentError(absl::StrFormat("path dimension must be positive, got %d",
                                                      dimension));
  }
  if (states.empty()) return absl::InvalidArgumentError("path has no states");
  if (states.size() % dimension != 0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "path of dimension %d has %d values, not a multiple of the dimension", dimension,
        states.size()));
  }
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (!std::isfinite(states[k])) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "path state %d, coordinate %d is %f", k / dimension, k % dimension, states[k]));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<RobotPath> RobotPath::FromStates(int dimension, std::vector<float> states) {
  if (absl::Status s = CheckStates(dimension, states); !s.ok()) return s;
  RobotPath path(dimension);
  path.states_.assign(states.begin(), states.end());  // (another allocator: a copy)
  path.Sync();
  return path;
}

RobotPath RobotPath::View(int dimension, absl::Span<const float> states) {
  // An internal invariant, not user input: the caller checked the shape.
  if (dimension <= 0 || states.size() % static_cast<std::size_t>(dimension) != 0) {
    std::fprintf(stderr, "RobotPath::View: %zu values do not make states of dimension %d\n",
                 states.size(), dimension);
    std::abort();
  }
  RobotPath path(dimension);
  path.view_ = true;
  path.data_ = states.data();
  path.count_ = states.size();
  return path;
}

void RobotPath::Own() {
  if (!view_) return;
  states_.assign(data_, data_ + count_);
  view_ = false;
  Sync();
}

void RobotPath::Append(const float* q) {
  Own();
  states_.insert(states_.end(), q, q + dimension_);
  Sync();
}

namespace {

// States t = 1..timesteps-1 of a -> b: a[j] + s (b[j] - a[j]), s = t / T.
// For kDim > 0 (= dim), a and b - a are held in registers for the whole
// motion: the solution paths a planner builds (thousands of states per
// plan) took a tenth of a Composite RRT-C plan with a load per operand.
// The same float operations either way. (Vectorised over runs of 8
// timesteps, it was no faster.)
template <int kDim>
void Interpolate(const float* a, const float* b, int timesteps, int dim, float* out) {
  const float steps = static_cast<float>(timesteps);
  if constexpr (kDim > 0) {
    float a_j[kDim], d_j[kDim];
    for (int j = 0; j < kDim; ++j) {
      a_j[j] = a[j];
      d_j[j] = b[j] - a[j];
    }
    for (int t = 1; t < timesteps; ++t, out += kDim) {
      const float s = static_cast<float>(t) / steps;
#pragma GCC unroll 8
      for (int j = 0; j < kDim; ++j) out[j] = a_j[j] + s * d_j[j];
    }
  } else {
    for (int t = 1; t < timesteps; ++t, out += dim) {
      const float s = static_cast<float>(t) / steps;
      for (int j = 0; j < dim; ++j) out[j] = a[j] + s * (b[j] - a[j]);
    }
  }
}

}  // namespace

void RobotPath::AppendMotion(const float* q_b, int timesteps) {
  Own();
  const std::size_t first = states_.size();
  states_.resize(first + static_cast<std::size_t>(timesteps) * dimension_);
  const float* a = states_.data() + first - dimension_;
  float* out = states_.data() + first;
  switch (dimension_) {  // the robots' dimensions, unrolled (see Interpolate)
    case 2: Interpolate<2>(a, q_b, timesteps, dimension_, out); break;
    case 3: Interpolate<3>(a, q_b, timesteps, dimension_, out); break;
    case 6: Interpolate<6>(a, q_b, timesteps, dimension_, out); break;
    case 7: Interpolate<7>(a, q_b, timesteps, dimension_, out); break;
    default: Interpolate<0>(a, q_b, timesteps, dimension_, out); break;
  }
  out += static_cast<std::size_t>(timesteps - 1) * dimension_;
  // The last state is q_b exactly, not q_a + 1.0 * (q_b - q_a).
  std::copy(q_b, q_b + dimension_, out);
  Sync();
}

void RobotPath::AssignMotion(const float* q_a, const float* q_b, int timesteps) {
  view_ = false;  // the view's states are dropped, not copied
  states_.clear();
  states_.reserve(static_cast<std::size_t>(timesteps + 1) * dimension_);
  states_.insert(states_.end(), q_a, q_a + dimension_);
  AppendMotion(q_b, timesteps);
}

void RobotPath::AppendPath(const RobotPath& other, std::size_t first) {
  if (first >= other.size()) return;
  Own();
  states_.insert(states_.end(), other.data_ + first * dimension_, other.data_ + other.count_);
  Sync();
}

void RobotPath::Clear() {
  view_ = false;
  states_.clear();
  Sync();
}

void RobotPath::Reserve(std::size_t timesteps) {
  Own();
  states_.reserve(timesteps * dimension_);
  Sync();
}

void RobotPath::Resize(std::size_t timesteps) {
  Own();
  states_.resize(timesteps * dimension_, 0.0f);  // new states zero, not left unwritten
  Sync();
}

int MotionTimesteps(absl::Span<const float> q_a, absl::Span<const float> q_b) {
  double d2 = 0.0;
  for (std::size_t j = 0; j < q_a.size(); ++j) {
    const double d = static_cast<double>(q_b[j]) - static_cast<double>(q_a[j]);
    d2 += d * d;
  }
  const double steps = std::ceil(kTimestepsPerUnit * std::sqrt(d2));
  return std::max(1, static_cast<int>(steps));
}

absl::StatusOr<PathSet> DiscretiseCompositeMotion(const std::vector<std::vector<float>>& q_a,
                                                  const std::vector<std::vector<float>>& q_b) {
  if (q_a.empty()) return absl::InvalidArgumentError("composite motion of an empty team");
  if (q_a.size() != q_b.size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "composite motion has %d start configurations but %d goal configurations", q_a.size(),
        q_b.size()));
  }
  int timesteps = 1;
  for (std::size_t i = 0; i < q_a.size(); ++i) {
    if (q_a[i].empty() || q_a[i].size() != q_b[i].size()) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "robot %d: start has dimension %d, goal has dimension %d", i, q_a[i].size(),
          q_b[i].size()));
    }
    for (std::size_t j = 0; j < q_a[i].size(); ++j) {
      if (!std::isfinite(q_a[i][j]) || !std::isfinite(q_b[i][j])) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "robot %d, coordinate %d: start %f, goal %f (must be finite)", i, j, q_a[i][j],
            q_b[i][j]));
      }
    }
    timesteps = std::max(timesteps, MotionTimesteps(q_a[i], q_b[i]));
  }
  PathSet paths;
  paths.reserve(q_a.size());
  for (std::size_t i = 0; i < q_a.size(); ++i) {
    RobotPath path(static_cast<int>(q_a[i].size()));
    path.Append(q_a[i].data());
    path.AppendMotion(q_b[i].data(), timesteps);
    paths.push_back(std::move(path));
  }
  return paths;
}

std::size_t MaxTimesteps(const PathSet& paths) {
  std::size_t t_max = 0;
  for (const RobotPath& p : paths) t_max = std::max(t_max, p.size());
  return t_max;
}

bool IdenticalPaths(const PathSet& a, const PathSet& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const absl::Span<const float> x = a[i].states(), y = b[i].states();
    if (a[i].dimension() != b[i].dimension() || x.size() != y.size() ||
        !std::equal(x.begin(), x.end(), y.begin())) {
      return false;
    }
  }
  return true;
}

absl::Status ValidatePathSet(const PathSet& paths, absl::Span<const int> dimensions) {
  if (paths.empty()) return absl::InvalidArgumentError("no paths: the team is empty");
  if (paths.size() != dimensions.size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%d paths given for a team of %d robots", paths.size(), dimensions.size()));
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (paths[i].empty()) {
      return absl::InvalidArgumentError(absl::StrFormat("path of robot %d is empty", i));
    }
    if (paths[i].dimension() != dimensions[i]) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "path of robot %d has dimension %d, the robot has %d", i, paths[i].dimension(),
          dimensions[i]));
    }
  }
  return absl::OkStatus();
}

}  // namespace vamrmp
