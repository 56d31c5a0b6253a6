#include "problems/internal/yaml_fields.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace vamrmp {
namespace problems_internal {

absl::Status YamlField::Error(const std::string& what) const {
  if (path.empty()) return absl::InvalidArgumentError(absl::StrCat(file, ": ", what));
  return absl::InvalidArgumentError(absl::StrCat(file, ": ", path, ": ", what));
}

YamlField YamlField::Get(const std::string& key) const {
  std::string child_path = path.empty() ? key : absl::StrCat(path, ".", key);
  // yaml-cpp's lookup of a missing key gives an "invalid" node that throws
  // on most uses (and on assignment): construct from it, never assign it.
  if (!IsMap()) return {YAML::Node(YAML::NodeType::Undefined), file, std::move(child_path)};
  return {node[key], file, std::move(child_path)};
}

absl::StatusOr<YamlField> YamlField::Required(const std::string& key) const {
  if (!IsMap()) return Error("expected a map");
  YamlField child = Get(key);
  if (!child.present()) return Error(absl::StrCat("missing '", key, "'"));
  return child;
}

absl::StatusOr<std::vector<YamlField>> YamlField::Elements() const {
  if (!IsSequence()) return Error("expected a list");
  std::vector<YamlField> out;
  for (std::size_t k = 0; k < node.size(); ++k) {
    out.push_back({node[k], file, absl::StrCat(path, "[", k, "]")});
  }
  return out;
}

absl::StatusOr<double> YamlField::Double() const {
  if (!IsScalar()) return Error("expected a number");
  double v = 0;
  if (!YAML::convert<double>::decode(node, v)) {
    return Error(absl::StrCat("expected a number, got '", node.Scalar(), "'"));
  }
  if (!std::isfinite(v)) return Error(absl::StrCat("expected a finite number, got ", node.Scalar()));
  return v;
}

absl::StatusOr<std::string> YamlField::String() const {
  if (!IsScalar()) return Error("expected a string");
  return node.Scalar();
}

absl::StatusOr<std::vector<double>> YamlField::Doubles(int n,
                                                       const std::vector<std::string>& keys) const {
  std::vector<YamlField> items;
  if (IsMap() && !keys.empty()) {
    for (const std::string& k : keys) {
      absl::StatusOr<YamlField> f = Required(k);
      if (!f.ok()) return f.status();
      items.push_back(*f);
    }
  } else {
    absl::StatusOr<std::vector<YamlField>> e = Elements();
    if (!e.ok()) return e.status();
    items = *std::move(e);
  }
  if (n >= 0 && items.size() != static_cast<std::size_t>(n)) {
    return Error(absl::StrFormat("expected %d numbers, got %d", n, items.size()));
  }
  std::vector<double> out;
  for (const YamlField& f : items) {
    absl::StatusOr<double> v = f.Double();
    if (!v.ok()) return v.status();
    out.push_back(*v);
  }
  return out;
}

absl::StatusOr<YamlField> ParseYaml(const std::string& text, const std::string& name) {
  try {
    return YamlField{YAML::Load(text), name, ""};
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrFormat("%s: malformed YAML at line %d, column %d: %s",
                                                      name, e.mark.line + 1, e.mark.column + 1,
                                                      e.msg));
  }
}

absl::StatusOr<YamlField> LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open the file"));
  std::stringstream text;
  text << in.rdbuf();
  return ParseYaml(text.str(), path);
}

}  // namespace problems_internal
}  // namespace vamrmp
