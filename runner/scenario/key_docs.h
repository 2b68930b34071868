#pragma once
// The documented keys of a step type, world feature type or `render:` block:
// what `testbed describe` prints and what the MapReader that parses them
// checks every key it is asked for against, so that the documentation cannot
// drift from the parser.

#include <string>
#include <vector>

namespace testbed::runner {

struct KeyTable;

/// The default text of a key that must be given.
inline constexpr const char* kRequired = "required";

struct KeyDoc {
  /// The key; "a.b" is key b of the map at key a, "a[].b" key b of each item
  /// of the list at a, "a.*" any key of the map at a (names the user
  /// chooses).
  std::string name;
  /// number, integer, bool, string, vector[n], map, list, enum{x|y}, or a
  /// combination ("string | map"); a typed read (Number, Integer, Bool,
  /// String, Vector) must match it.
  std::string type;
  std::string unit;
  /// kRequired; "" when absent means "not used"; a text in parentheses is a
  /// default the parser does not write into the resolved document (computed
  /// from the robot or model, or implicit): described, not checked; anything
  /// else is exactly what the parser writes there, and is checked.
  std::string default_text;
  /// As Range::Describe() words it ("in [0, 1]", "> 0"), then optionally
  /// "; " and what else must hold: checked against the range the parser
  /// passes. In parentheses: computed (from the robot), not checked.
  std::string range;
  std::string meaning;
  /// A map documented by a table of its own (render:).
  const KeyTable* nested = nullptr;
};

struct KeyTable {
  /// What the keys belong to, for messages: "step type calibrate_geometry".
  std::string owner;
  std::vector<KeyDoc> keys;
  /// Keys every table of its kind shares (a step's name and type).
  const KeyTable* common = nullptr;

  /// The entry documenting `path` (here or in `common`), or nullptr.
  const KeyDoc* Find(const std::string& path) const;
  /// The keys directly under `scope` ("" for the top), sorted.
  std::vector<std::string> KeysUnder(const std::string& scope) const;
};

struct MetricDoc {
  /// Without the "<step>." prefix; a trailing '*' stands for any suffix.
  std::string name;
  std::string unit;
  std::string definition;
  /// A safety or clearance metric: under --trials a plain expectation on it
  /// is judged on the worst trial (a min: bound on .min, a max: on .max),
  /// not on the mean, so that one colliding trial fails the study.
  bool worst_case = false;
};

}  // namespace testbed::runner
