#pragma once
// A small strict reader for the robot description files: every key must be
// known, every value of the expected type and length, and every error names
// file:line:column, the key path and what was expected. (The scenario reader
// in runner/scenario is the runner's; models must not depend on it.)

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "models/description/robot_file_error.h"

namespace testbed::models {

/// A YAML node with its key path and file.
class Field {
 public:
  Field(YAML::Node node, std::string key_path, std::string file);

  const std::string& key_path() const { return key_path_; }
  const std::string& file() const { return file_; }
  [[noreturn]] void Fail(const std::string& message) const;

  double Number() const;
  std::string String() const;
  /// The items of a sequence; `size` < 0 accepts any non-empty length.
  std::vector<Field> Sequence(int size = -1) const;
  Eigen::VectorXd Vector(int size) const;
  std::vector<std::string> Strings(int size) const;
  /// The keys of a map, in file order.
  std::vector<std::string> Keys() const;
  bool IsMap() const { return node_.IsMap(); }

 private:
  friend class Fields;
  std::string Describe() const;  // "a map", "'abc'", ...
  YAML::Node node_;
  std::string key_path_;
  std::string file_;
};

/// The keys of one map; Finish() rejects any key no call asked for.
class Fields {
 public:
  /// Fails unless `map` is a map.
  explicit Fields(const Field& map);

  const Field& self() const { return self_; }
  Field Required(const std::string& key);
  std::optional<Field> Optional(const std::string& key);
  /// Exactly one of `key + suffix_a`, `key + suffix_b` (e.g. "_deg", "_rad");
  /// returns the field and sets `*suffix` to the one present.
  Field OneOf(const std::string& key, const std::string& suffix_a, const std::string& suffix_b,
              std::string* suffix);
  void Finish() const;

 private:
  Field self_;
  std::set<std::string> known_;
};

/// Parses a YAML file; a missing file or a syntax error is a RobotFileError.
Field LoadYaml(const std::string& path);

}  // namespace testbed::models
