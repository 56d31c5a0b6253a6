#include "problems/mbm_problems.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace vamrmp {
namespace {

namespace fs = std::filesystem;

// "scene0001.yaml" -> ("scene", "0001").
bool SplitName(const std::string& file, std::string* kind, std::string* number) {
  static const std::regex pattern("(scene|request)([0-9]+)\\.yaml");
  std::smatch m;
  if (!std::regex_match(file, m, pattern)) return false;
  *kind = m[1];
  *number = m[2];
  return true;
}

}  // namespace

absl::StatusOr<std::vector<MbmProblem>> LoadMbmFamily(const std::string& folder,
                                                      const std::vector<std::string>& joint_names,
                                                      const PlanningSceneOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    return absl::NotFoundError(absl::StrCat(folder, ": not a folder"));
  }
  std::map<std::string, std::pair<std::string, std::string>> files;  // number -> scene, request
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    std::string kind, number;
    if (!e.is_regular_file() || !SplitName(e.path().filename().string(), &kind, &number)) continue;
    (kind == "scene" ? files[number].first : files[number].second) = e.path().string();
  }
  if (ec) return absl::InternalError(absl::StrCat(folder, ": ", ec.message()));
  if (files.empty()) {
    return absl::NotFoundError(absl::StrCat(folder, ": no sceneNNNN.yaml / requestNNNN.yaml files"));
  }
  fs::path family_path = fs::path(folder).lexically_normal();
  if (family_path.filename().empty()) family_path = family_path.parent_path();  // "dir/"
  const std::string family = family_path.filename().string();
  std::vector<MbmProblem> out;
  for (const auto& [number, pair] : files) {
    if (pair.first.empty()) {
      return absl::NotFoundError(absl::StrFormat("%s: request%s.yaml has no scene%s.yaml", folder,
                                                 number, number));
    }
    if (pair.second.empty()) {
      return absl::NotFoundError(absl::StrFormat("%s: scene%s.yaml has no request%s.yaml", folder,
                                                 number, number));
    }
    MbmProblem p;
    p.name = absl::StrCat(family, "/", number);
    absl::StatusOr<Environment> env = LoadPlanningScene(pair.first, options);
    if (!env.ok()) return env.status();
    absl::StatusOr<JointRequest> request = LoadMotionPlanRequest(pair.second, joint_names);
    if (!request.ok()) return request.status();
    p.environment = *std::move(env);
    p.request = *std::move(request);
    out.push_back(std::move(p));
  }
  return out;
}

absl::StatusOr<std::vector<std::string>> ListMbmFamilies(const std::string& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return absl::NotFoundError(absl::StrCat(root, ": not a folder"));
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
    if (!e.is_directory()) continue;
    bool has_request = false;
    for (const fs::directory_entry& f : fs::directory_iterator(e.path(), ec)) {
      std::string kind, number;
      if (SplitName(f.path().filename().string(), &kind, &number) && kind == "request") {
        has_request = true;
        break;
      }
    }
    if (has_request) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) return absl::NotFoundError(absl::StrCat(root, ": no problem families inside"));
  return out;
}

}  // namespace vamrmp
