// Writes the generated FK kernels and self-collision layouts
// (robots/internal/chain_codegen.h says why) into --out_dir:
// <name>_program.h, <name>_fk.inc and <name>_self.h for each of
// kGeneratedKernels (the Panda with each of its sphere models, the UR5).
//
//   bazel run //robots:chain_codegen -- --out_dir=$PWD/robots/internal/generated
#include "robots/internal/chain_codegen.h"

#include <cstdio>
#include <fstream>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "robots/internal/chain_program.h"

ABSL_FLAG(std::string, out_dir, "", "the directory to write the files into (required)");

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
  for (const vamrmp::robots_internal::GeneratedKernel& g :
       vamrmp::robots_internal::kGeneratedKernels) {
    const absl::StatusOr<vamrmp::RobotModel> model = g.load();
    if (!model.ok()) {
      std::fprintf(stderr, "chain_codegen: %s\n", std::string(model.status().message()).c_str());
      return 1;
    }
    const vamrmp::robots_internal::ChainKernelSource src =
        vamrmp::robots_internal::GenerateChainKernel(model->layout(), g.name, g.what);
    const std::string base = dir + "/" + g.name;
    if (!Write(base + "_program.h", src.program_header) || !Write(base + "_fk.inc", src.kernel) ||
        !Write(base + "_self.h", src.self_header)) {
      return 1;
    }
  }
  return 0;
}
