// --certified_windows, shared by the benchmarks that plan with the vamrmp
// backend (planner_benchmark, mbm_benchmark, single_robot_benchmark): the
// process-wide switch of primitives/motion_validation.h, for A/B runs.
//
//   absl::ParseCommandLine(argc, argv);
//   vamrmp::ApplyCertifiedWindowsFlag();
#ifndef VAMRMP_EXPERIMENTS_CERTIFIED_WINDOWS_FLAG_H_
#define VAMRMP_EXPERIMENTS_CERTIFIED_WINDOWS_FLAG_H_

namespace vamrmp {

// SetCertifiedWindows(--certified_windows); call it before the first plan.
void ApplyCertifiedWindowsFlag();

}  // namespace vamrmp

#endif  // VAMRMP_EXPERIMENTS_CERTIFIED_WINDOWS_FLAG_H_
