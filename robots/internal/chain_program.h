// The FK program of an arm: its kinematic tree compiled at load time into
// the few operations a batched FK must do, with every constant folded in.
// The SIMD kernel (robots/kinematics-inl.h) and its scalar twin
// (robots/scalar_kinematics.cc) both run it through chain_fk.inc.
//
//   absl::StatusOr<ChainProgram> p = CompileChain(description);
//   // p->steps: one moving frame per joint (and per fixed frame worth it)
//
// What is folded (the reason for this form):
//  * a fixed joint's link is expressed in its parent's frame unless giving
//    it a frame of its own costs fewer operations than the extra non-zero
//    coordinates of its points (CompileChain counts both);
//  * links that never move relative to the base are constants;
//  * every joint axis becomes z of its step's frame (a constant rotation
//    folded into the step's `A` and into the coordinates of its points);
//  * entries of A, t and point coordinates that are 0 (or A's that are
//    +-1) cost no multiply;
//  * evenly spaced points of a step (a row of spheres) are emitted as the
//    row's first point plus multiples of one vector, 3 adds each.
#ifndef VAMRMP_ROBOTS_INTERNAL_CHAIN_PROGRAM_H_
#define VAMRMP_ROBOTS_INTERNAL_CHAIN_PROGRAM_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "robots/robot_model.h"

namespace vamrmp {
namespace robots_internal {

// Joint value v = q[dof] * multiplier + offset (identity: v = q[dof]).
struct ChainValue {
  int dof = 0;
  float multiplier = 1, offset = 0;
  bool identity = true;
};

enum class StepKind : uint8_t { kRevolute, kPrismatic, kFixed };

// Point classes: bit 0, 1, 2 set iff the x, y, z coordinate is non-zero.
inline constexpr int kNumPointClasses = 8;

// One frame F of the program, from its parent frame P (-1: the base frame,
// the identity): axes F_j = sum_k A[k][j] P_k (then, for a revolute step,
// turned by the joint angle about F_2), origin o_F = o_P + sum_k t[k] P_k
// (plus value * F_2 for a prismatic step).
struct ChainStep {
  StepKind kind = StepKind::kFixed;
  int parent = -1;
  int value = -1;  // index into ChainProgram::values (revolute, prismatic)
  float A[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  float t[3] = {0, 0, 0};
  // Set by CompileChain so the kernel branches once per step, not per
  // entry: A is a signed permutation (F_j = sign[j] P_perm[j]), or dense;
  // bit k of t_mask is set iff t[k] != 0.
  bool permutation = true;
  uint8_t perm[3] = {0, 1, 2};
  float sign[3] = {1, 1, 1};
  uint8_t t_mask = 0;
  // The step's points, in frame F: class c is [point_begin[c], point_begin[c + 1]).
  uint32_t point_begin[kNumPointClasses + 1] = {};
  // Its rows: ChainProgram::rows[row_begin, row_end).
  uint32_t row_begin = 0, row_end = 0;
};

// Points p_0 + m d (m = 0, 1, ...) of one step, d in the step's frame:
// the first is emitted as any point, each next one as the one before plus
// the frame applied to d. The Panda's hand holds three rows of six spheres
// and its forearm two of four, which then cost 3 adds a sphere instead of
// 12 or 18 operations. Each point's own coordinates are within
// kRowTolerance of p_0 + m d (in double; the float d and the kernel's sums
// add their rounding).
struct ChainRow {
  float d[3] = {0, 0, 0};
  // d is the previous row's (of the same step): its base-frame vector is reused.
  bool reuse_delta = false;
  uint32_t begin = 0, end = 0;  // ChainProgram::points[begin, end), begin the first point
};
inline constexpr double kRowTolerance = 1e-7;  // metres

// A point to emit: coordinates in its step's frame and where it goes:
// dest < num_spheres: sphere dest; otherwise group dest - num_spheres.
// `offset` is where its x goes in a SphereBatch's storage (in floats from
// SphereBatchView::x; y and z follow at SphereBatch::coordinate_stride and
// twice that), so the kernels store without branching.
struct ChainPoint {
  float x, y, z;
  uint32_t dest;
  uint32_t offset;
};

// The kernel that runs a program: the walk over it (ChainRun), or the one
// generated for it (robots/internal/chain_codegen.h), which gives the same
// bits faster.
enum class ChainKernel : uint8_t {
  kWalk,
  kPanda59,  // the default Panda's (robots/internal/generated/panda59_*)
  kUr5,      // the UR5's (robots/internal/generated/ur5_*)
  kPanda50,        // the Panda with our 50 spheres (panda50_*)
  kPandaCovering,  // the Panda with the covering spheres (panda_covering_*)
};

// Steps a program may have (the kernels keep their frames on the stack).
inline constexpr std::size_t kMaxChainSteps = 64;

struct ChainProgram {
  uint32_t num_spheres = 0, num_groups = 0;
  std::vector<ChainValue> values;
  std::vector<ChainStep> steps;
  std::vector<ChainPoint> points;  // by step, then by class, then the rows' points
  std::vector<ChainRow> rows;      // by step
  // Points that never move (on the base link or fixed to it): base-frame
  // coordinates, stored as constants.
  std::vector<ChainPoint> constant_points;
  // Set by CompileChain: a generated kernel where this program is the one
  // it was generated from (SameProgram), else the walk.
  ChainKernel kernel = ChainKernel::kWalk;
};

// A program from its parts (a generated kernel's constants,
// robots/internal/chain_codegen.h): any containers of the element types.
template <class Values, class Steps, class Points, class Rows, class ConstantPoints>
ChainProgram ProgramOf(uint32_t num_spheres, uint32_t num_groups, const Values& values,
                       const Steps& steps, const Points& points, const Rows& rows,
                       const ConstantPoints& constant_points) {
  ChainProgram p;
  p.num_spheres = num_spheres;
  p.num_groups = num_groups;
  p.values.assign(values.begin(), values.end());
  p.steps.assign(steps.begin(), steps.end());
  p.points.assign(points.begin(), points.end());
  p.rows.assign(rows.begin(), rows.end());
  p.constant_points.assign(constant_points.begin(), constant_points.end());
  return p;
}

// Whether a and b are the same program: every field but `kernel`, floats
// bit for bit.
bool SameProgram(const ChainProgram& a, const ChainProgram& b);

// Compiles the tree, spheres and groups of an arm description. Fails only
// on an inconsistent description (RobotModel::Validate catches those first).
absl::StatusOr<ChainProgram> CompileChain(const RobotDescription& desc);

// Multiplies and adds the program's FK performs for its points (not the
// frames): what the rows save is visible here (robots/internal/chain_program_test).
int PointOperations(const ChainProgram& prog);

}  // namespace robots_internal
}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_INTERNAL_CHAIN_PROGRAM_H_
