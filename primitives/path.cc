// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "primitives/path.cc"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "absl/strings/str_format.h"
#include "hwy/highway.h"
#include "primitives/path.h"

// The states of a straight motion, once per SIMD target (AppendMotion).
HWY_BEFORE_NAMESPACE();
namespace vamrmp {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

// States t = 1..timesteps-1 of a -> b into out (timestep-major): a[j] +
// s (b[j] - a[j]) with s = float(t) / float(timesteps), the same IEEE
// operations in every lane as in the scalar loop, so the same bits on every
// target. The solution paths a planner builds hold thousands of states per
// plan, and one scalar operation per coordinate took 3% of a Composite
// RRT-C plan on the 4-Panda cage. Here each state is one vector store (more
// for dimensions above the lanes) that runs past the state into the next
// one, which the next store overwrites; s is divided for a vector of
// timesteps at once and spread to each state in registers (through memory,
// the reload stalled every block). For the Panda's 7 coordinates on AVX2
// that is 1.5 and 1.8 times faster for motions of 160 and 400 steps. The
// last states, whose stores would run past out's end, are written one
// coordinate at a time.
void InterpolateImpl(const float* a, const float* b, int timesteps, int dim, float* out) {
  const hn::ScalableTag<float> df;
  const std::size_t lanes = hn::Lanes(df);
  const float steps = static_cast<float>(timesteps);
  const std::size_t n = static_cast<std::size_t>(dim);
  if (n == 0) return;  // no coordinates to write (and no division by n below)
  const std::size_t vectors = (n + lanes - 1) / lanes, width = vectors * lanes;
  // out holds `timesteps` states (the last is b's, which the caller writes).
  const std::size_t room = static_cast<std::size_t>(timesteps) * n;
  constexpr std::size_t kMaxVectors = 4;  // more: scalar (32 coordinates on AVX2)
  int t = 1;
  if (vectors <= kMaxVectors && width <= room) {
    // States [1, t_end) by vectors: state t's stores end at (t - 1) n + width.
    const int t_end = static_cast<int>(std::min<std::size_t>(
        static_cast<std::size_t>(timesteps), (room - width) / n + 2));
    constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(float);
    alignas(HWY_MAX_BYTES) float a_j[kMaxVectors * kMaxLanes];
    alignas(HWY_MAX_BYTES) float d_j[kMaxVectors * kMaxLanes];
    for (std::size_t j = 0; j < width; ++j) {  // zero-padded to whole vectors
      a_j[j] = j < n ? a[j] : 0.0f;
      d_j[j] = j < n ? b[j] - a[j] : 0.0f;
    }
    hn::Vec<decltype(df)> av[kMaxVectors], dv[kMaxVectors];
    for (std::size_t v = 0; v < vectors; ++v) {
      av[v] = hn::Load(df, a_j + v * lanes);
      dv[v] = hn::Load(df, d_j + v * lanes);
    }
    auto store_state = [&](const hn::Vec<decltype(df)> s_v) {
      if (vectors == 1) {  // the robots' dimensions on AVX2: a and d in registers
        hn::StoreU(hn::Add(av[0], hn::Mul(s_v, dv[0])), df, out);
      } else {
        for (std::size_t v = 0; v < vectors; ++v) {
          hn::StoreU(hn::Add(av[v], hn::Mul(s_v, dv[v])), df, out + v * lanes);
        }
      }
      out += n;
    };
    const auto step_count = hn::Set(df, steps);
    const auto lane_count = hn::Set(df, static_cast<float>(lanes));
    // t, t + 1, ... as floats, counted up (exact below 2^24), not made by
    // Iota per block (a store and a reload, which stalled the division).
    auto t_lanes = hn::Iota(df, 1.0f);
    const hn::RebindToSigned<decltype(df)> di;
    for (; t + static_cast<int>(lanes) <= t_end; t += static_cast<int>(lanes)) {
      const auto s = hn::Div(t_lanes, step_count);
      t_lanes = hn::Add(t_lanes, lane_count);
      for (std::size_t l = 0; l < lanes; ++l) {
        store_state(hn::TableLookupLanes(
            s, hn::IndicesFromVec(df, hn::Set(di, static_cast<int32_t>(l)))));
      }
    }
    for (; t < t_end; ++t) store_state(hn::Set(df, static_cast<float>(t) / steps));
  }
  for (; t < timesteps; ++t, out += n) {
    const float s = static_cast<float>(t) / steps;
    for (std::size_t j = 0; j < n; ++j) out[j] = a[j] + s * (b[j] - a[j]);
  }
}

// NOLINTNEXTLINE(google-readability-namespace-comments)
}  // namespace HWY_NAMESPACE
}  // namespace vamrmp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vamrmp {

HWY_EXPORT(InterpolateImpl);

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

void RobotPath::AppendCopies(const float* q, std::size_t count) {
  Own();
  const std::size_t first = states_.size(), dim = static_cast<std::size_t>(dimension_);
  states_.resize(first + count * dim);
  for (float* out = states_.data() + first; out != states_.data() + states_.size(); out += dim) {
    std::copy(q, q + dim, out);
  }
  Sync();
}

void RobotPath::AppendMotion(const float* q_b, int timesteps) {
  Own();
  const std::size_t first = states_.size();
  states_.resize(first + static_cast<std::size_t>(timesteps) * dimension_);
  const float* a = states_.data() + first - dimension_;
  float* out = states_.data() + first;
  HWY_DYNAMIC_DISPATCH(InterpolateImpl)(a, q_b, timesteps, dimension_, out);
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
#endif  // HWY_ONCE
