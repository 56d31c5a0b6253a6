// Batched forward kinematics (SIMD, dispatched to the best target of this
// CPU): sphere and group-bound centres of kBatchWidth configurations, in the
// robot's base frame, and their transform into the world frame.
//
//   vamrmp::SphereBatch spheres_B(panda), spheres_W(panda);
//   vamrmp::ComputeSpheres(panda, q_soa, &spheres_B);           // q_soa[j * 8 + lane]
//   vamrmp::SpheresToWorld(panda, mount, spheres_B, &spheres_W);
//
// The unchecked functions are the hot path: inputs must already be valid
// (CheckBatch), and `out` must be sized for the model.
#ifndef VAMRMP_ROBOTS_KINEMATICS_H_
#define VAMRMP_ROBOTS_KINEMATICS_H_

#include "absl/status/status.h"
#include "absl/types/span.h"
#include "robots/mount.h"
#include "robots/robot_model.h"
#include "robots/sphere_batch.h"

namespace vamrmp {

// FK of kBatchWidth configurations q_soa[j * kBatchWidth + lane]: sphere and
// group centres in the base frame. The whole-robot bound is left unset.
void ComputeSpheres(const RobotModel& model, const float* q_soa, SphereBatch* out) noexcept;
// The same on a model's layout (RobotModel::layout()), for a caller that
// holds only the layout (robots_benchmark runs the walk over the default
// Panda's program through it, against its generated kernel).
void ComputeSpheres(const RobotLayout& layout, const float* q_soa, SphereBatch* out) noexcept;

// ComputeSpheres of two batches at once, with the same bits. Where one SIMD
// register holds 2 x kBatchWidth lanes (AVX-512 at 8 configurations per
// batch) the FK runs once for both; elsewhere it is two calls.
// ComputeSpheresPairInOnePass() says which.
// Takes the model's layout (RobotModel::layout()), so kernels can call it.
void ComputeSpheresPair(const RobotLayout& layout, const float* q0_soa, const float* q1_soa,
                        SphereBatch* out0, SphereBatch* out1) noexcept;
bool ComputeSpheresPairInOnePass() noexcept;

// Whether ComputeSpheresPair on this layout costs less than two
// ComputeSpheres calls, so that pairing batches pays: the vamrmp backend
// pairs a robot's batches only then. That depends on the CPU's 512-bit
// units: the one pass took 0.77x the time of two calls on a Zen 5 EPYC
// (robots_benchmark BM_FkPair), about 1.2x on the AVX-512 machine of one CI
// run (its perf guard). So it is timed, once per process and FK kernel
// (the generated kernel of a known robot, or the walk:
// robots/internal/chain_program.h), at the first ask; that takes about
// 0.2 ms. False where the pair cannot run in one pass, and for point robots.
bool ComputeSpheresPairPays(const RobotLayout& layout) noexcept;

// What ComputeSpheresPairPays answers: as timed (the default), or always /
// never, so tests cover the callers' pairing both ways on any CPU (the
// answers are the same bits either way; kAlways pairs where the pair is
// two calls, too). Process-wide; set it before the backends it governs are
// made.
enum class PairedFk { kAsMeasured, kAlways, kNever };
void SetPairedFkForTest(PairedFk mode) noexcept;

// Sphere and group centres mapped by the mount into the world frame, and the
// whole-robot bounding sphere of every lane (SphereBatch::bx() ... br()).
void SpheresToWorld(const RobotModel& model, const Mount& mount, const SphereBatch& spheres_B,
                    SphereBatch* spheres_W) noexcept;

// Checked versions for callers at the API boundary: the batch must have
// dof() * kBatchWidth finite values within the joint bounds, and the batches
// must be sized for the model.
absl::Status ComputeSpheresChecked(const RobotModel& model, absl::Span<const float> q_soa,
                                   SphereBatch* out);
absl::Status SpheresToWorldChecked(const RobotModel& model, const Mount& mount,
                                   const SphereBatch& spheres_B, SphereBatch* spheres_W);

}  // namespace vamrmp

#endif  // VAMRMP_ROBOTS_KINEMATICS_H_
