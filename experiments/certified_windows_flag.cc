#include "experiments/certified_windows_flag.h"

#include "absl/flags/flag.h"
#include "primitives/motion_validation.h"

ABSL_FLAG(bool, certified_windows, true,
          "vamrmp: validate by certified windows (primitives/motion_validation.h; false: every "
          "timestep checked, the paper's Alg. 1; the same answers)");

namespace vamrmp {

void ApplyCertifiedWindowsFlag() { SetCertifiedWindows(absl::GetFlag(FLAGS_certified_windows)); }

}  // namespace vamrmp
