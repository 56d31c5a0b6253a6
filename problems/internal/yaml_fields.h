// Field access for the YAML problem readers: every lookup knows its path in
// the document ("world.collision_objects[2].primitives[0].dimensions"), so an
// error names the file and the field.
//
//   YamlField root{node, "scene.yaml", ""};
//   absl::StatusOr<YamlField> objects = root.Child("world").Child("collision_objects")...
#ifndef VAMRMP_PROBLEMS_INTERNAL_YAML_FIELDS_H_
#define VAMRMP_PROBLEMS_INTERNAL_YAML_FIELDS_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "yaml-cpp/yaml.h"

namespace vamrmp {
namespace problems_internal {

struct YamlField {
  YAML::Node node;
  std::string file;  // for messages
  std::string path;  // "" for the document root

  bool present() const { return node.IsDefined() && !node.IsNull(); }
  // Safe on yaml-cpp's invalid nodes (a missing key), unlike YAML::Node's own.
  bool IsMap() const { return node.IsDefined() && node.IsMap(); }
  bool IsSequence() const { return node.IsDefined() && node.IsSequence(); }
  bool IsScalar() const { return node.IsDefined() && node.IsScalar(); }
  // "file: path: what" (or "file: what" at the root).
  absl::Status Error(const std::string& what) const;

  // A child by key; not an error when absent (check present()).
  YamlField Get(const std::string& key) const;
  // A child that must be there.
  absl::StatusOr<YamlField> Required(const std::string& key) const;
  // The elements of a sequence (an error for anything else).
  absl::StatusOr<std::vector<YamlField>> Elements() const;

  absl::StatusOr<double> Double() const;  // finite
  absl::StatusOr<std::string> String() const;
  // A sequence of `n` finite numbers (n < 0: any length), or a map with the
  // given keys in order (as MoveIt writes poses: {x: .., y: .., z: ..}).
  absl::StatusOr<std::vector<double>> Doubles(int n = -1,
                                              const std::vector<std::string>& keys = {}) const;
};

// Parses a whole file; a missing or malformed file names the path and, for
// syntax errors, the line.
absl::StatusOr<YamlField> LoadYamlFile(const std::string& path);
// The same for text (tests, embedded problems); `name` stands for the file.
absl::StatusOr<YamlField> ParseYaml(const std::string& text, const std::string& name);

}  // namespace problems_internal
}  // namespace vamrmp

#endif  // VAMRMP_PROBLEMS_INTERNAL_YAML_FIELDS_H_
