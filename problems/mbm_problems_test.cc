#include "problems/mbm_problems.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace vamrmp {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kPanda = {"panda_joint1", "panda_joint2", "panda_joint3",
                                         "panda_joint4", "panda_joint5", "panda_joint6",
                                         "panda_joint7"};

TEST(MbmProblemsTest, LoadsEveryProblemOfTheVendoredFamiliesInOrder) {
  absl::StatusOr<std::vector<std::string>> families = ListMbmFamilies("third_party/mbm_panda");
  ASSERT_TRUE(families.ok()) << families.status();
  ASSERT_EQ(families->size(), 3u);
  for (const std::string& folder : *families) {
    absl::StatusOr<std::vector<MbmProblem>> problems = LoadMbmFamily(folder, kPanda);
    ASSERT_TRUE(problems.ok()) << problems.status();
    ASSERT_EQ(problems->size(), 100u) << folder;
    const std::string family = std::filesystem::path(folder).filename().string();
    EXPECT_EQ((*problems)[0].name, family + "/0001");
    EXPECT_EQ((*problems)[99].name, family + "/0100");
    for (const MbmProblem& p : *problems) {
      EXPECT_EQ(p.request.start.size(), 7u);
      EXPECT_FALSE(p.environment.empty()) << p.name;
    }
  }
}

TEST(MbmProblemsTest, ARequestWithoutItsSceneStopsTheFamily) {
  const std::string dir = std::string(std::getenv("TEST_TMPDIR")) + "/family";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file("third_party/mbm_panda/box_panda/request0001.yaml",
                             dir + "/request0001.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  absl::StatusOr<std::vector<MbmProblem>> problems = LoadMbmFamily(dir, kPanda);
  ASSERT_FALSE(problems.ok());
  EXPECT_THAT(problems.status().message(), HasSubstr("request0001.yaml has no scene0001.yaml"));
  EXPECT_EQ(LoadMbmFamily(dir + "/none", kPanda).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace vamrmp
