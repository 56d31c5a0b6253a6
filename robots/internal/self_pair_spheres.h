// Which sphere pairs of each self-collision group pair can touch (or come
// within a clearance of touching) in some configuration within the joint
// bounds, found once at load time so that the self-collision kernels test
// only those. On the Panda the forearm's group touches the bounds of
// link7's and of the hand's in every configuration, but only 4 of its 60
// sphere pairs with link7 and 45 of its 216 with the hand are kept
// (self_pair_spheres_test prints them).
//
//   SelfPairSpheres s = FindSelfPairLists(model).touching;
//   // self pair p (group a, group b): rows s.rows[s.row_begin[p] ..
//   // s.row_begin[p + 1]) are the spheres of a that can touch some sphere
//   // of b, and s.cols[r] has bit k set iff row r can touch sphere
//   // group_begin[b] + k.
//
// Why it holds: the spheres of a pair move relative to each other only
// through the joints below their links' common ancestor, and by at most
// sum_j pair_motion[p * dof + j] |dq_j| along a straight motion
// (robots/internal/motion_bound.h). So a sphere pair whose gap (centre
// distance minus both radii, in double precision at a box's centre) exceeds
// that bound over the box's half-widths plus kSelfPairMargin is apart in
// the whole box. Boxes of the pair's joints are split until every sphere
// pair is proved apart in each, or found within kSelfPairNear at a box's
// centre, or the split budget runs out: then it is kept. A kept pair may
// never touch; a dropped one never does. Self pairs moved by the same
// joints share their boxes (one FK per box for all of them), so models with
// many small groups load about as fast. With a clearance c, each gap is
// taken less c: a dropped pair's gap exceeds c + kSelfPairMargin
// everywhere, so a padded check with pad <= c calls it apart too (the
// certified windows' check, robots/collision-inl.h). Both lists are proved
// in one pass over the boxes, each with its own budget, so each is the
// list its proof alone would give. Pairs that depend on
// more than kMaxSelfPairJoints joints, or whose second group has more than
// 64 spheres, keep every sphere pair.
#ifndef VAMRMP_ROBOTS_INTERNAL_SELF_PAIR_SPHERES_H_
#define VAMRMP_ROBOTS_INTERNAL_SELF_PAIR_SPHERES_H_

#include <cstdint>
#include <vector>

namespace vamrmp {

class RobotModel;

namespace robots_internal {

// A dropped sphere pair's gap is above this everywhere in the joint bounds
// (metres): far above the float FK's error (fk_reference_test: 1e-5 m), so
// the kernel's float test calls it apart too.
inline constexpr double kSelfPairMargin = 1e-3;

// A sphere pair this close (gap, metres) at a box's centre is kept at once:
// proving apart the pairs that come nearly this close would take very small
// boxes. Chosen with kMaxSelfPairBoxes by the sphere pairs kept and the
// time taken (the Panda: 423 of 690 kept in 10-12 ms; 1 mm: over 90 ms and the
// budget runs out on the forearm and the hand, keeping all 216).
inline constexpr double kSelfPairNear = 5e-3;

// Pairs moved by more joints than this keep all their sphere pairs: the
// boxes to split grow as the power of the joints (the Panda's wrist pairs
// have 2; link2 and the forearm, with 3, ran out of boxes).
inline constexpr int kMaxSelfPairJoints = 2;

// Boxes the pairs of one set of joints may split into before their open
// sphere pairs are kept.
inline constexpr int kMaxSelfPairBoxes = 1 << 12;

// The padded self check's clearance (metres): a self pair whose pad is at
// most this reads the padded lists, a larger pad every sphere pair. A
// small clearance prunes more pairs, a large one serves more pads. Chosen
// by the instructions of the single-robot cage queries' planning
// (callgrind; 22.34 M with every pair): 21.82 M at 1 cm, 21.64 M at 1.5 cm,
// 21.72 M at 2 cm, 21.93 M at 4 cm, 22.16 M at 6 cm. In those queries 63%
// of the fine windows' pads are below 2 cm, none above 5 cm.
inline constexpr double kPaddedPairClearance = 0.015;

struct SelfPairSpheres {
  std::vector<uint32_t> row_begin;  // [num_self_pairs + 1]
  std::vector<uint32_t> rows;       // sphere indices (of the pair's first group)
  std::vector<uint64_t> cols;       // per row: bit k for sphere group_begin[b] + k
};

// The pairs that can touch (the exact self check's) and those that can come
// within kPaddedPairClearance (the padded check's), as a model keeps them.
struct SelfPairLists {
  SelfPairSpheres touching;
  SelfPairSpheres padded;
};

// For an arm; point robots (one sphere, no self pairs) get empty lists.
// model's layout must be built (its pair_motion is the bound used).
SelfPairLists FindSelfPairLists(const RobotModel& model);

}  // namespace robots_internal
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_SELF_PAIR_SPHERES_H_
