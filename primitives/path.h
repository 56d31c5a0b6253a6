// Robot paths on the paper's time grid, and composite straight-line motions.
//
// Every robot moves at most 1/128 units of Euclidean distance in its own
// C-space per timestep (docs/architecture.md). A composite motion from q_a to
// q_b lasts T = max_i ceil(128 * |q_b^i - q_a^i|) timesteps (at least 1);
// every robot is time-scaled to start and finish with the others, so robot i
// is at q_a^i + (t / T) (q_b^i - q_a^i) at t = 0..T: a path of T + 1 states.
//
//   absl::StatusOr<PathSet> paths = DiscretiseCompositeMotion({qa0, qa1}, {qb0, qb1});
//   const float* q = (*paths)[1].StateAt(17);   // padded past the end
#ifndef VAMRMP_PRIMITIVES_PATH_H_
#define VAMRMP_PRIMITIVES_PATH_H_

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"

namespace vamrmp {

// Timesteps per unit of C-space distance (the paper's 1/128 rule).
inline constexpr double kTimestepsPerUnit = 128.0;

namespace path_internal {
// std::allocator, except that a vector's resize leaves new floats
// unwritten: AppendMotion writes every new state at once, and zeroing the
// storage first was a fiftieth of a Composite RRT-C plan.
template <class T>
class UninitializedAllocator : public std::allocator<T> {
 public:
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
}  // namespace path_internal

// The configurations of one robot at consecutive timesteps 0, 1, 2, ...
// A path shorter than the others is padded with its last state: a robot that
// has arrived stays where it is (no "disappearing robot").
class RobotPath {
 public:
  // An empty path of robots with `dimension` degrees of freedom.
  explicit RobotPath(int dimension);

  // From `states` laid out timestep-major (states[t * dimension + j]).
  // Fails on a non-positive dimension, a size that is not a multiple of it,
  // no states at all, or a non-finite value (naming where it is).
  static absl::StatusOr<RobotPath> FromStates(int dimension, std::vector<float> states);
  // The checks of FromStates, on states that stay where they are.
  static absl::Status CheckStates(int dimension, absl::Span<const float> states);

  // A path that reads `states` (timestep-major, as FromStates) in place,
  // neither copied nor checked: for callers that already hold the states in
  // an array of their own (the Python module validates numpy arrays without
  // copying them). The caller keeps the states alive and unchanged while the
  // path, or any copy of it, is in use, and checks them first (CheckStates,
  // or bounds checks that also reject non-finite values). Requires
  // dimension > 0 and states.size() a multiple of it. A mutating call on a
  // view first copies its states into storage of its own.
  static RobotPath View(int dimension, absl::Span<const float> states);

  RobotPath(const RobotPath& other);
  RobotPath(RobotPath&& other) noexcept;
  RobotPath& operator=(const RobotPath& other);
  RobotPath& operator=(RobotPath&& other) noexcept;

  int dimension() const { return dimension_; }
  // Number of timesteps (states).
  std::size_t size() const { return count_ / dimension_; }
  bool empty() const { return count_ == 0; }
  // True iff the states are someone else's (View).
  bool is_view() const { return view_; }

  // The state at timestep t, padded: t >= size() gives the last state.
  // Requires !empty().
  const float* StateAt(std::size_t t) const {
    const std::size_t n = size();
    return data_ + (t < n ? t : n - 1) * dimension_;
  }
  absl::Span<const float> states() const { return absl::MakeConstSpan(data_, count_); }

  // Appends one state (dimension() floats). Not validated: used by planners
  // on states they produced; use FromStates for user input.
  void Append(const float* q);
  // Appends `count` copies of the state q (a robot waiting), growing the
  // storage once. q must not point into this path.
  void AppendCopies(const float* q, std::size_t count);
  // Appends the straight-line motion from the last state to q_b, sampled on
  // the time grid of `timesteps` steps (states at t = 1..timesteps): state t
  // is a + (t / T) (q_b - a) in float (s = float(t) / float(T) first), the
  // last one q_b exactly. Requires !empty() and timesteps >= 1. Grows the
  // storage once per call.
  void AppendMotion(const float* q_b, int timesteps);
  // The path becomes the motion q_a -> q_b over `timesteps` (timesteps + 1
  // states, q_a first), the same states as Append(q_a) then AppendMotion.
  // Reuses the storage: refilling one path per edge allocates nothing once
  // the capacity suffices. q_a and q_b must not point into this path.
  void AssignMotion(const float* q_a, const float* q_b, int timesteps);
  // Appends states first..size()-1 of `other` (same dimension, not this path).
  void AppendPath(const RobotPath& other, std::size_t first = 0);

  // Removes every state (keeps the capacity and the dimension).
  void Clear();
  // Room for `timesteps` states without reallocating.
  void Reserve(std::size_t timesteps);
  // Exactly `timesteps` states: extra ones dropped, new ones zero (to be
  // written through MutableStateAt). One allocation at most.
  void Resize(std::size_t timesteps);
  // Writable state t < size() (not padded).
  float* MutableStateAt(std::size_t t) {
    if (view_) Own();
    return states_.data() + t * dimension_;
  }

 private:
  // A view's states copied into states_ (no-op for an owning path).
  void Own();
  // After states_ and view_ were taken from `other`: read what it read.
  void ReadLike(const RobotPath& other);
  // data_ and count_ after states_ changed.
  void Sync() {
    data_ = states_.data();
    count_ = states_.size();
  }

  int dimension_;
  std::vector<float, path_internal::UninitializedAllocator<float>> states_;  // unused by a view
  // The states read: states_'s, or a view's. Kept in step with states_ so
  // the accessors have no branch.
  const float* data_ = nullptr;
  std::size_t count_ = 0;
  bool view_ = false;
};

// One path per robot, in team order.
using PathSet = std::vector<RobotPath>;

// ceil(128 * |q_b - q_a|), at least 1: the timesteps one robot needs alone.
// Computed in double so the count does not depend on float rounding.
int MotionTimesteps(absl::Span<const float> q_a, absl::Span<const float> q_b);

// The composite straight-line motion q_a -> q_b of a team: T + 1 states per
// robot with T the longest robot's timesteps. Fails (naming the robot) on an
// empty team, mismatched dimensions or non-finite values.
absl::StatusOr<PathSet> DiscretiseCompositeMotion(const std::vector<std::vector<float>>& q_a,
                                                  const std::vector<std::vector<float>>& q_b);

// The longest path's size; 0 for an empty set.
std::size_t MaxTimesteps(const PathSet& paths);

// The same robots' paths, state for state, bit for bit (what a seeded
// search must return on every backend that shares a model).
bool IdenticalPaths(const PathSet& a, const PathSet& b);

// Checks a path set given to a primitive: non-empty, no empty path, each
// path's dimension equal to `dimensions[i]` (one entry per robot).
absl::Status ValidatePathSet(const PathSet& paths, absl::Span<const int> dimensions);

}  // namespace vamrmp

#endif  // VAMRMP_PRIMITIVES_PATH_H_
