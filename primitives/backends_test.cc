// ValidationBackend::ForTeam: a backend of the same kind for a sub-team
// answers as a brute-force check of that sub-team (the sphere backends) or as
// a freshly made backend of its kind ("fcl", whose meshes differ from the
// spheres).

#include "primitives/backends.h"

#include <random>

#include "gtest/gtest.h"
#include "primitives/testing/brute_force.h"
#include "robots/panda.h"

namespace vamrmp {
namespace {

std::shared_ptr<const Team> ThreePandas(std::vector<int> which) {
  std::vector<TeamMember> all;
  for (int k = 0; k < 3; ++k) {
    const float a = 2 * kPi * k / 3;
    all.push_back(
        {PandaModel(), Mount::Floor({0.6f * std::cos(a), 0.6f * std::sin(a), 0}, a + kPi)});
  }
  Environment env;
  EXPECT_TRUE(env.AddSphere({{0, 0, 1.0f}, 0.1f}).ok());
  std::vector<TeamMember> robots;
  for (const int k : which) robots.push_back(all[k]);
  return *Team::Create(std::move(robots), std::move(env));
}

TEST(ForTeamTest, MakesABackendOfTheSameKindForASubTeam) {
  const std::shared_ptr<const Team> full = ThreePandas({0, 1, 2});
  const std::shared_ptr<const Team> sub = ThreePandas({0, 2});
  std::mt19937_64 rng(3);
  const RobotDescription& d = full->model(0).description();
  for (const std::string& name : ValidationBackendNames()) {
    std::unique_ptr<ValidationBackend> backend = *MakeValidationBackend(name, full);
    absl::StatusOr<std::unique_ptr<ValidationBackend>> made = backend->ForTeam(sub);
    ASSERT_TRUE(made.ok()) << name << ": " << made.status();
    EXPECT_EQ((*made)->name(), name);
    EXPECT_EQ(&(*made)->team(), sub.get());
    std::unique_ptr<ValidationBackend> fresh = *MakeValidationBackend(name, sub);
    int valid = 0, invalid = 0;
    for (int k = 0; k < 200; ++k) {
      std::vector<std::vector<float>> a(2), b(2);
      for (int r = 0; r < 2; ++r) {
        for (std::size_t j = 0; j < d.dof(); ++j) {
          a[r].push_back(std::uniform_real_distribution<float>(d.lower[j], d.upper[j])(rng));
          b[r].push_back(
              std::clamp(a[r][j] + std::uniform_real_distribution<float>(-0.3f, 0.3f)(rng),
                         d.lower[j], d.upper[j]));
        }
      }
      const PathSet paths = *DiscretiseCompositeMotion(a, b);
      const bool got = *(*made)->MotionValidation(paths);
      const bool want = name == "fcl" ? *fresh->MotionValidation(paths)
                                      : testing_internal::BruteForce(*sub, paths).valid(true);
      EXPECT_EQ(got, want) << name << " motion " << k;
      (got ? valid : invalid)++;
    }
    EXPECT_GT(valid, 0) << name;
    EXPECT_GT(invalid, 0) << name;
    // A three-robot path set is the wrong shape for the sub-team.
    EXPECT_FALSE((*made)->MotionValidation(PathSet(3, RobotPath(7))).ok());
  }
}

TEST(ForTeamTest, RejectsNoTeam) {
  std::unique_ptr<ValidationBackend> backend = *MakeValidationBackend("vamrmp", ThreePandas({0}));
  EXPECT_EQ(backend->ForTeam(nullptr).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace vamrmp
