// Writes the generated FK kernel of the default Panda (VAMP's 59 spheres,
// third_party/robots/panda) into --out_dir: panda59_program.h and
// panda59_fk.inc (robots/internal/chain_codegen.h says why).
//
//   bazel run //robots:chain_codegen --
//   --out_dir=$PWD/robots/internal/generated
#include "robots/internal/chain_codegen.h"

#include <cstdio>
#include <fstream>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "robots/internal/chain_program.h"
#include "robots/panda.h"

ABSL_FLAG(std::string, out_dir, "", "the directory to write the two files into (required)");

namespace {

bool Write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    std::fprintf(stderr, "chain_codegen: cannot write %s\n", path.c_str());
    return false;
  }
  std::printf("wrote %s\n", path.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  const std::string dir = absl::GetFlag(FLAGS_out_dir);
  if (dir.empty()) {
    std::fprintf(stderr, "chain_codegen: --out_dir is required\n");
    return 2;
  }
  const absl::StatusOr<vamrmp::RobotModel> panda = vamrmp::PandaModelOrError();
  if (!panda.ok()) {
    std::fprintf(stderr, "chain_codegen: %s\n", std::string(panda.status().message()).c_str());
    return 1;
  }
  const vamrmp::robots_internal::ChainKernelSource src =
      vamrmp::robots_internal::GenerateChainKernel(*panda->layout().chain,
                                                   vamrmp::robots_internal::kPanda59Name,
                                                   vamrmp::robots_internal::kPanda59What);
  return Write(dir + "/panda59_program.h", src.program_header) &&
                 Write(dir + "/panda59_fk.inc", src.kernel)
             ? 0
             : 1;
}
