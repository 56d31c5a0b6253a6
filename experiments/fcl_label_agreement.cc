// How often FCL on the robots' collision meshes (Franka's, for the Panda) and
// the sphere model disagree about a state (the paper saw 3% of validity
// labels differ between its meshes and spheres).
//
//   bazel run //experiments:fcl_label_agreement -- --states=5000
//
// For each cage team size: uniformly random joint configurations of every
// Panda (no rejection sampling), labelled by "ss" (spheres) and "fcl"
// (meshes); also single Pandas against the cage and themselves. The two
// kinds of disagreement are counted apart: "only spheres collide" (the
// spheres reach past the meshes) and "only meshes collide".
#include <iostream>
#include <random>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_format.h"
#include "experiments/markdown_table.h"
#include "experiments/scenarios.h"
#include "primitives/backends.h"

ABSL_FLAG(int, states, 5000, "random states per row");
ABSL_FLAG(uint64_t, seed, 1, "seed");

namespace vamrmp {
namespace {

std::vector<float> RandomPanda(const RobotModel& m, std::mt19937_64& rng) {
  std::vector<float> q(m.dof());
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = std::uniform_real_distribution<float>(m.description().lower[j],
                                                 m.description().upper[j])(rng);
  }
  return q;
}

int Fail(const absl::Status& s) {
  std::cerr << "fcl_label_agreement: " << s.message() << "\n";
  return 1;
}

int Main() {
  const int states = absl::GetFlag(FLAGS_states);
  if (states <= 0) {
    std::cerr << "fcl_label_agreement: --states must be positive\n";
    return 2;
  }
  std::mt19937_64 rng(absl::GetFlag(FLAGS_seed));
  MarkdownTable t({"states", "robots", "sphere-valid", "mesh-valid", "labels differ", "rate",
                   "only spheres collide", "only meshes collide"});
  for (const int n : {4, 8, 16}) {
    absl::StatusOr<Scenario> scenario = MakeScenario({"cage", n, true});
    if (!scenario.ok()) return Fail(scenario.status());
    const Scenario& s = *scenario;
    absl::StatusOr<std::unique_ptr<ValidationBackend>> ss = MakeValidationBackend("ss", s.team);
    if (!ss.ok()) return Fail(ss.status());
    absl::StatusOr<std::unique_ptr<ValidationBackend>> fcl = MakeValidationBackend("fcl", s.team);
    if (!fcl.ok()) return Fail(fcl.status());
    for (const bool single : {true, false}) {
      if (single && n != 4) continue;  // a single Panda is the same in every team
      int a_valid = 0, b_valid = 0, differ = 0, only_spheres = 0;
      for (int k = 0; k < states; ++k) {
        absl::StatusOr<bool> a, b;
        if (single) {
          const std::vector<float> q = RandomPanda(s.team->model(0), rng);
          a = (*ss)->StateValid(0, q);
          b = (*fcl)->StateValid(0, q);
        } else {
          PathSet paths;
          for (int i = 0; i < n; ++i) {
            absl::StatusOr<RobotPath> p =
                RobotPath::FromStates(s.team->dimensions()[i], RandomPanda(s.team->model(i), rng));
            if (!p.ok()) return Fail(p.status());
            paths.push_back(*std::move(p));
          }
          a = (*ss)->MotionValidation(paths);
          b = (*fcl)->MotionValidation(paths);
        }
        if (!a.ok()) return Fail(a.status());
        if (!b.ok()) return Fail(b.status());
        a_valid += *a;
        b_valid += *b;
        differ += *a != *b;
        only_spheres += !*a && *b;
      }
      t.AddRow({single ? "one Panda in the cage" : absl::StrFormat("cage-%d team", n),
                single ? "1" : std::to_string(n), std::to_string(a_valid), std::to_string(b_valid),
                std::to_string(differ), absl::StrFormat("%.2f%%", 100.0 * differ / states),
                std::to_string(only_spheres), std::to_string(differ - only_spheres)});
      std::cerr << "[fcl_label_agreement] " << t.cells().back()[0] << " done\n";
    }
  }
  std::cout << absl::StrFormat(
                   "# FCL mesh vs sphere labels, %d uniformly random states per row\n\n", states)
            << t.ToString();
  return 0;
}

}  // namespace
}  // namespace vamrmp

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  return vamrmp::Main();
}
