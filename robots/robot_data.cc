#include "robots/robot_data.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "tools/cpp/runfiles/runfiles.h"

namespace vamrmp {
namespace {

using bazel::tools::cpp::runfiles::Runfiles;

bool Exists(const std::string& path) { return !path.empty() && access(path.c_str(), R_OK) == 0; }

// The runfiles of this process, found from its executable (no argv[0]
// needed) or from the environment Bazel sets for tests and `bazel run`.
const Runfiles* ProcessRunfiles() {
  static const Runfiles* const r = [] {
    std::string exe;
    char buf[4096];
    const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
    if (n > 0) exe.assign(buf, static_cast<std::size_t>(n));
    std::string error;
    return static_cast<const Runfiles*>(Runfiles::Create(exe, &error));
  }();
  return r;
}

}  // namespace

absl::StatusOr<std::string> RobotDataPath(const std::string& relative) {
  std::vector<std::string> tried;
  if (const char* dir = std::getenv("VAMRMP_ROBOTS_DIR"); dir != nullptr && *dir != '\0') {
    const std::string p = absl::StrCat(dir, "/", relative);
    if (Exists(p)) return p;
    tried.push_back(p);
  }
  if (const Runfiles* r = ProcessRunfiles(); r != nullptr) {
    // Our workspace is named vamrmp, so this is the runfiles path both in
    // this workspace and in one that depends on @vamrmp.
    const std::string p = r->Rlocation(absl::StrCat("vamrmp/third_party/robots/", relative));
    if (Exists(p)) return p;
    tried.push_back(p.empty() ? "(runfiles: no entry)" : p);
  } else {
    tried.push_back("(no Bazel runfiles for this binary)");
  }
  return absl::NotFoundError(absl::StrCat(
      "robot data file third_party/robots/", relative, " not found; looked in: ",
      absl::StrJoin(tried, ", "),
      ". Depend on //third_party/robots:panda or :ur5 as data, or set VAMRMP_ROBOTS_DIR"));
}

absl::StatusOr<RobotModel> LoadShippedRobot(RobotFiles files) {
  for (std::string* name : {&files.urdf, &files.spheres_urdf, &files.srdf}) {
    if (name->empty()) continue;
    absl::StatusOr<std::string> path = RobotDataPath(*name);
    if (!path.ok()) return path.status();
    *name = *path;
  }
  return LoadRobotModel(files);
}

const absl::StatusOr<RobotModel>& LoadOnce(absl::StatusOr<RobotModel> (*load)()) {
  static std::mutex* const mu = new std::mutex;
  static auto* const loaded =
      new std::map<absl::StatusOr<RobotModel> (*)(), const absl::StatusOr<RobotModel>*>;
  std::lock_guard<std::mutex> lock(*mu);
  const absl::StatusOr<RobotModel>*& m = (*loaded)[load];
  if (m == nullptr) m = new absl::StatusOr<RobotModel>(load());
  return *m;
}

const RobotModel& LoadOnceOrDie(absl::StatusOr<RobotModel> (*load)(), const char* what) {
  const absl::StatusOr<RobotModel>& r = LoadOnce(load);
  if (!r.ok()) {
    std::fprintf(stderr, "vamrmp: cannot load the %s: %s\n", what,
                 std::string(r.status().message()).c_str());
    // A missing data file is a setup error, not a bug: exit with a
    // failure code rather than abort()'s core dump and "signal 6".
    std::exit(EXIT_FAILURE);
  }
  return *r;
}

}  // namespace vamrmp
