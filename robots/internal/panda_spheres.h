// The Franka Panda sphere model: link-local sphere table, groups with their
// bounding spheres, and self-collision group pairs, all constexpr so the FK
// kernel is specialised at compile time (zero coordinates cost nothing).
//
//   constexpr auto& s = vamrmp::panda_internal::kSpheres[12];  // frame, x, y, z, r
//   constexpr auto& b = vamrmp::panda_internal::kGroupBounds[2];
//
// Our own model, built from Franka's public data (docs/architecture.md, "The Panda model")
// (DH table, link envelopes, hand size); no mesh or third-party sphere file
// was used. How it was built:
//  * Frame f (0..7) is DH link frame f of the modified (Craig) convention;
//    frame 8 is the hand frame's orientation (flange frame rotated -pi/4
//    about z7) but with its origin left at o7, so hand spheres have only
//    (y, z) coordinates and the flange offset 0.107 m is folded into z.
//  * A joint housing (cylinder of radius ~0.06 m, length ~0.13 m along joint
//    axis i) is symmetric about z_i, so it is the same volume in frame i for
//    every q_i: its spheres sit on the z_i axis of link i.
//  * Each link i is otherwise a tube (radius 0.055-0.07 m) from o_i towards
//    o_{i+1}; o_{i+1} in frame i is (a_{i+1}, -sin(alpha) d, cos(alpha) d).
//    Spheres are spaced at most ~1.2 radii apart, so neighbours overlap and
//    the tube has no waist thinner than ~0.8 of the radius.
//  * The base (link 0) is a 0.3 x 0.16 x 0.16 m run of three spheres behind
//    the column, lifted 5 mm off the mounting plane so a floor (or ceiling)
//    touching the base plane is not a collision.
//  * Fingers are FIXED OPEN: the gripper's full 0.08 m stroke, so finger
//    centres sit at y_H = +-0.05 (inner faces at +-0.04, fingers 0.02 wide).
//    Open is the conservative choice for planning approaches: closed
//    fingers lie inside the volume the hand spheres already cover.
#ifndef VAMRMP_ROBOTS_INTERNAL_PANDA_SPHERES_H_
#define VAMRMP_ROBOTS_INTERNAL_PANDA_SPHERES_H_

#include <array>
#include <cstddef>
#include <cstdint>

namespace vamrmp {
namespace panda_internal {

inline constexpr int kDof = 7;
inline constexpr int kNumFrames = 9;
inline constexpr int kHandFrame = 8;

// Modified DH parameters (a, d) per joint; alpha is +-pi/2 or 0 and is
// exploited structurally in the kernels, so it is listed for documentation
// and for the tests' Eigen chain.
struct Dh {
  float a, d;
  int alpha_sign;  // alpha = alpha_sign * pi/2
};
inline constexpr Dh kDh[kDof + 1] = {
    {0.0f, 0.333f, 0},  {0.0f, 0.0f, -1},       {0.0f, 0.316f, 1},
    {0.0825f, 0.0f, 1}, {-0.0825f, 0.384f, -1}, {0.0f, 0.0f, 1},
    {0.088f, 0.0f, 1},  {0.0f, 0.107f, 0},  // flange (no joint)
};
inline constexpr float kFlangeZ = 0.107f;
inline constexpr float kTcpZ = 0.1034f;          // past the hand frame
inline constexpr float kSqrtHalf = 0.70710678f;  // cos(pi/4) = sin(pi/4)

struct LocalSphere {
  int frame;
  float x, y, z, r;
};

// Shorthands for the hand row heights: body from the flange to 0.0584 m past
// it, fingers from there to the TCP at 0.1034 m.
inline constexpr float kHandLow = kFlangeZ + 0.020f;
inline constexpr float kHandHigh = kFlangeZ + 0.045f;
inline constexpr float kFingerLow = kFlangeZ + 0.0584f + 0.0125f;
inline constexpr float kFingerTip = kFlangeZ + kTcpZ - 0.0085f;

// Sphere i belongs to the group whose [begin, end) holds i (kGroups below).
inline constexpr LocalSphere kSpheres[] = {
    // link0 (base block, behind the column at x = 0): 3
    {0, 0.0f, 0.0f, 0.085f, 0.08f},
    {0, -0.075f, 0.0f, 0.085f, 0.08f},
    {0, -0.15f, 0.0f, 0.085f, 0.08f},
    // link1 (column from the base top, z0 = 0.14, up to o1 at z0 = 0.333): 4
    {1, 0.0f, 0.0f, -0.17f, 0.075f},
    {1, 0.0f, 0.0f, -0.12f, 0.07f},
    {1, 0.0f, 0.0f, -0.07f, 0.07f},
    {1, 0.0f, 0.0f, -0.02f, 0.07f},
    // link2 (joint-2 housing on z2; upper arm along -y2 towards o3): 4
    {2, 0.0f, 0.0f, -0.045f, 0.07f},
    {2, 0.0f, 0.0f, 0.045f, 0.07f},
    {2, 0.0f, -0.08f, 0.0f, 0.065f},
    {2, 0.0f, -0.15f, 0.0f, 0.06f},
    // link3 (the upper arm's top half along z3, ending at o3; it starts 0.166 m
    // above the shoulder so it clears the column at q2 = +-1.76): 3
    {3, 0.0f, 0.0f, -0.15f, 0.06f},
    {3, 0.0f, 0.0f, -0.11f, 0.06f},
    {3, 0.0f, 0.0f, -0.07f, 0.06f},
    // link4 (elbow housing on z4 around o4; the forearm's root at
    // x4 = -0.0825, which is o3 when the arm is straight): 3
    {4, 0.0f, 0.0f, -0.045f, 0.065f},
    {4, 0.0f, 0.0f, 0.045f, 0.065f},
    {4, -0.0825f, 0.0f, 0.0f, 0.055f},
    // link5 (forearm along z5, elbow end at z5 = -0.384, wrist at o5;
    // slimmer towards the wrist so the hand folded alongside it at q6 = 0
    // clears it, as on the real arm): 7
    {5, 0.0f, 0.0f, -0.30f, 0.055f},
    {5, 0.0f, 0.0f, -0.255f, 0.055f},
    {5, 0.0f, 0.0f, -0.21f, 0.05f},
    {5, 0.0f, 0.0f, -0.165f, 0.05f},
    {5, 0.0f, 0.0f, -0.12f, 0.05f},
    {5, 0.0f, 0.0f, -0.075f, 0.05f},
    {5, 0.0f, 0.0f, -0.03f, 0.055f},
    // link6 (wrist housing on z6; head out to o7 = (0.088, 0, 0)): 4
    {6, 0.0f, 0.0f, -0.035f, 0.065f},
    {6, 0.0f, 0.0f, 0.035f, 0.065f},
    {6, 0.045f, 0.0f, 0.0f, 0.06f},
    {6, 0.088f, 0.0f, 0.0f, 0.06f},
    // link7 (joint-7 housing and flange stub along z7 up to the flange): 4
    {7, 0.0f, 0.0f, 0.0f, 0.06f},
    {7, 0.0f, 0.0f, 0.04f, 0.055f},
    {7, 0.0f, 0.0f, 0.075f, 0.05f},
    {7, 0.0f, 0.0f, 0.10f, 0.045f},
    // hand (0.2 m along y_H, ~0.07 m thick and tall): two rows of seven: 14
    {8, 0.0f, -0.066f, kHandLow, 0.033f},
    {8, 0.0f, -0.044f, kHandLow, 0.033f},
    {8, 0.0f, -0.022f, kHandLow, 0.033f},
    {8, 0.0f, 0.0f, kHandLow, 0.033f},
    {8, 0.0f, 0.022f, kHandLow, 0.033f},
    {8, 0.0f, 0.044f, kHandLow, 0.033f},
    {8, 0.0f, 0.066f, kHandLow, 0.033f},
    {8, 0.0f, -0.066f, kHandHigh, 0.033f},
    {8, 0.0f, -0.044f, kHandHigh, 0.033f},
    {8, 0.0f, -0.022f, kHandHigh, 0.033f},
    {8, 0.0f, 0.0f, kHandHigh, 0.033f},
    {8, 0.0f, 0.022f, kHandHigh, 0.033f},
    {8, 0.0f, 0.044f, kHandHigh, 0.033f},
    {8, 0.0f, 0.066f, kHandHigh, 0.033f},
    // left finger (+y_H, open): 2
    {8, 0.0f, 0.05f, kFingerLow, 0.0135f},
    {8, 0.0f, 0.05f, kFingerTip, 0.0135f},
    // right finger (-y_H, open): 2
    {8, 0.0f, -0.05f, kFingerLow, 0.0135f},
    {8, 0.0f, -0.05f, kFingerTip, 0.0135f},
};
inline constexpr std::size_t kNumSpheres = sizeof(kSpheres) / sizeof(kSpheres[0]);

struct GroupSpec {
  const char* name;
  int frame;
  uint32_t begin, end;  // spheres [begin, end)
  int body;             // rigid body: link index; hand and fingers are link 7's
};
inline constexpr GroupSpec kGroups[] = {
    {"link0", 0, 0, 3, 0},         {"link1", 1, 3, 7, 1},          {"link2", 2, 7, 11, 2},
    {"link3", 3, 11, 14, 3},       {"link4", 4, 14, 17, 4},        {"link5", 5, 17, 24, 5},
    {"link6", 6, 24, 28, 6},       {"link7", 7, 28, 32, 7},        {"hand", 8, 32, 46, 7},
    {"finger_left", 8, 46, 48, 7}, {"finger_right", 8, 48, 50, 7},
};
inline constexpr std::size_t kNumGroups = sizeof(kGroups) / sizeof(kGroups[0]);

constexpr bool GroupsMatchTable() {
  uint32_t next = 0;
  for (const GroupSpec& g : kGroups) {
    if (g.begin != next || g.end <= g.begin) return false;
    for (uint32_t i = g.begin; i < g.end; ++i) {
      if (kSpheres[i].frame != g.frame) return false;
    }
    next = g.end;
  }
  return next == kNumSpheres;
}
static_assert(GroupsMatchTable(), "groups must tile the sphere table, one frame per group");

// Added to every group's bounding radius so that containment survives float
// rounding of the FK (~1e-7 m at 1 m): culling must never change an answer.
inline constexpr float kBoundPad = 1e-3f;

namespace detail {
constexpr double Sqrt(double v) {
  if (v <= 0) return 0;
  double x = v > 1 ? v : 1;
  for (int i = 0; i < 64; ++i) x = 0.5 * (x + v / x);
  return x;
}
constexpr LocalSphere Bound(const GroupSpec& g) {
  // Centre: middle of the box around the member spheres; radius: the
  // farthest member surface, plus the pad. Rounded up by 1e-6 for the
  // double->float conversion.
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  for (uint32_t i = g.begin; i < g.end; ++i) {
    const LocalSphere& s = kSpheres[i];
    const double p[3] = {s.x, s.y, s.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = p[k] - s.r < lo[k] ? p[k] - s.r : lo[k];
      hi[k] = p[k] + s.r > hi[k] ? p[k] + s.r : hi[k];
    }
  }
  const float c[3] = {static_cast<float>(0.5 * (lo[0] + hi[0])),
                      static_cast<float>(0.5 * (lo[1] + hi[1])),
                      static_cast<float>(0.5 * (lo[2] + hi[2]))};
  double r = 0;
  for (uint32_t i = g.begin; i < g.end; ++i) {
    const LocalSphere& s = kSpheres[i];
    const double dx = s.x - c[0], dy = s.y - c[1], dz = s.z - c[2];
    const double e = Sqrt(dx * dx + dy * dy + dz * dz) + s.r;
    r = e > r ? e : r;
  }
  return {g.frame, c[0], c[1], c[2], static_cast<float>(r + kBoundPad + 1e-6)};
}
constexpr std::array<LocalSphere, kNumGroups> Bounds() {
  std::array<LocalSphere, kNumGroups> b{};
  for (std::size_t g = 0; g < kNumGroups; ++g) b[g] = Bound(kGroups[g]);
  return b;
}
}  // namespace detail

// Bounding sphere of each group, in the group's frame.
inline constexpr std::array<LocalSphere, kNumGroups> kGroupBounds = detail::Bounds();

// Group pairs tested for self-collision (24 of the 39 candidates).
// Candidates are all pairs of groups on rigid bodies at least two joints
// apart, so adjacent links, and the rigid link7/hand/fingers body, are never
// tested. Dropped (kPrunedPairs), each because its relative pose depends on
// at most three joints, so sampling (2M states, joint-4 lower limit
// oversampled) measures the closest approach reliably; panda_test.cc
// (PrunedPairsKeepClear) re-checks every one:
//   link0-link2 (8 cm), link0-link3 (7.5 cm): the shoulder never comes down
//     to the base; link1-link3 (3.3 cm): the upper arm starts 0.166 m above
//     the shoulder; link1-link4 (15 cm); link2-link4 (5.7 cm), link2-link5
//     (2.2 cm), link3-link5 (4.5 cm): the 0.0825 m elbow offsets keep the
//     folded forearm off the upper arm down to the q4 limit; link3-link6
//     (6.6 cm), link3-link7 (3 cm); link4 vs link6, link7, hand, fingers
//     (>= 10 cm).
//   link5-link7: link 7's housing orbits the wrist 0.088 m from o5, beside
//     the forearm's wrist end; our spheres there overlap in 72% of states,
//     an artefact of modelling the wrist as two tubes (the real joint-6
//     housing separates them). The hand and fingers vs link5 stay tested.
// With these pairs, 16.7% of uniformly random states are in self-collision.
struct GroupPair {
  uint32_t a, b;
};
inline constexpr GroupPair kSelfPairs[] = {
    {0, 4},   // link0 - link4
    {0, 5},   // link0 - link5
    {0, 6},   // link0 - link6
    {0, 7},   // link0 - link7
    {0, 8},   // link0 - hand
    {0, 9},   // link0 - finger_left
    {0, 10},  // link0 - finger_right
    {1, 5},   // link1 - link5
    {1, 6},   // link1 - link6
    {1, 7},   // link1 - link7
    {1, 8},   // link1 - hand
    {1, 9},   // link1 - finger_left
    {1, 10},  // link1 - finger_right
    {2, 6},   // link2 - link6
    {2, 7},   // link2 - link7
    {2, 8},   // link2 - hand
    {2, 9},   // link2 - finger_left
    {2, 10},  // link2 - finger_right
    {3, 8},   // link3 - hand
    {3, 9},   // link3 - finger_left
    {3, 10},  // link3 - finger_right
    {5, 8},   // link5 - hand
    {5, 9},   // link5 - finger_left
    {5, 10},  // link5 - finger_right
};
inline constexpr std::size_t kNumSelfPairs = sizeof(kSelfPairs) / sizeof(kSelfPairs[0]);

// The candidates that are not tested, with the closest approach (m) of their
// spheres that sampling found; panda_test.cc checks none gets closer than
// half of it (link5-link7 is listed with -1: not re-checked, see above).
struct PrunedPair {
  uint32_t a, b;
  float sampled_clearance;
};
inline constexpr PrunedPair kPrunedPairs[] = {
    {0, 2, 0.079f}, {0, 3, 0.075f}, {1, 3, 0.033f}, {1, 4, 0.15f},  {2, 4, 0.056f},
    {2, 5, 0.022f}, {3, 5, 0.044f}, {3, 6, 0.065f}, {3, 7, 0.029f}, {4, 6, 0.2f},
    {4, 7, 0.17f},  {4, 8, 0.13f},  {4, 9, 0.1f},   {4, 10, 0.1f},  {5, 7, -1.0f},
};

}  // namespace panda_internal
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_PANDA_SPHERES_H_
