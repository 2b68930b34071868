#pragma once
// Strict, typed reading of YAML maps: every key must be known, every value of
// the expected type and range, and every error names file:line:column, the
// key path and what was expected.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "runner/scenario/key_docs.h"
#include "runner/scenario/scenario_error.h"
#include "runner/scenario/source_map.h"

namespace testbed::runner {

/// Inclusive numeric bounds for a value; unset ends are open.
struct Range {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;

  static Range Any() { return {}; }
  static Range AtLeast(double v) { return {v, std::nullopt, false}; }
  static Range Positive() { return {0.0, std::nullopt, true}; }
  static Range Between(double lo, double hi) { return {lo, hi, false}; }
  std::string Describe() const;
  bool Contains(double v) const;
};

/// A YAML node with where it came from.
class YamlValue {
 public:
  /// A node of a document whose parts may come from several sources.
  YamlValue(YAML::Node node, std::string key_path, std::shared_ptr<const SourceMap> sources);

  const YAML::Node& node() const { return node_; }
  const std::string& key_path() const { return key_path_; }
  /// Another node of the same document (not checked against a key table).
  YamlValue Child(YAML::Node node, std::string key_path) const {
    return YamlValue(std::move(node), std::move(key_path), sources_);
  }
  /// This value with the key table a MapReader made from it checks against;
  /// `scope` is its place in the table ("" for the table's top, "random" for
  /// the map at key random, "links[]" for an item of the list at links).
  YamlValue WithKeys(const KeyTable* keys, std::string scope) const;
  const KeyTable* keys() const { return keys_; }
  const std::string& scope() const { return scope_; }
  /// The file (or command-line option) this value came from.
  const Source& source() const { return sources_->SourceOf(key_path_); }
  SourceLocation where() const;
  [[noreturn]] void Fail(const std::string& message) const;

  double AsNumber(const Range& range = Range::Any()) const;
  std::int64_t AsInteger(const Range& range = Range::Any()) const;
  bool AsBool() const;
  std::string AsString() const;
  /// A sequence of numbers; `size` < 0 accepts any non-empty length.
  Eigen::VectorXd AsVector(int size = -1, const Range& range = Range::Any()) const;
  std::vector<YamlValue> AsSequence() const;
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }

 private:
  std::string Describe() const;  // "a number 3", "a sequence", ...
  YAML::Node node_;
  std::string key_path_;
  std::shared_ptr<const SourceMap> sources_;
  const KeyTable* keys_ = nullptr;
  std::string scope_;
};

/// Reads the keys of one map; Finish() rejects any key that was not read.
///
/// With a key table (from the value, see YamlValue::WithKeys, or UseKeys)
/// every key asked for must be documented in it and every default must be
/// the documented one; otherwise the parser and its documentation disagree,
/// which is a programming error: std::logic_error naming the table's owner
/// and the key. Values read from such a reader carry the table on, so the
/// maps nested in them are checked too.
class MapReader {
 public:
  /// Fails unless `value` is a map.
  explicit MapReader(const YamlValue& value);
  MapReader(const YamlValue& value, const KeyTable* keys);

  /// Checks the keys asked for from now on against `keys` (the top of it).
  void UseKeys(const KeyTable* keys);

  const YamlValue& self() const { return self_; }
  bool Has(const std::string& key) const;
  /// The value at `key`; fails with "missing required key" if absent.
  YamlValue Required(const std::string& key);
  /// The value at `key`, or nullopt if absent.
  std::optional<YamlValue> Optional(const std::string& key);

  /// Number, Integer, Bool and String read an optional key; when it is
  /// absent they return `fallback` and write it into the document, so that
  /// the document ends up fully resolved (what `testbed dump` prints).
  double Number(const std::string& key, double fallback, const Range& range = Range::Any());
  std::int64_t Integer(const std::string& key, std::int64_t fallback,
                       const Range& range = Range::Any());
  bool Bool(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback);
  /// A vector of `fallback.size()` numbers.
  Eigen::VectorXd Vector(const std::string& key, const Eigen::VectorXd& fallback,
                         const Range& range = Range::Any());

  /// Declares the accepted keys up front and fails at once on any other, so
  /// that a misspelt key is reported before the errors it causes.
  void AcceptOnly(std::initializer_list<const char*> keys);

  /// Fails on the first key that no Required/Optional/… call asked for,
  /// listing the keys this map accepts (with a key table, the documented
  /// ones too).
  void Finish() const;

 private:
  // Writes a default into the document (see Number).
  void Resolve(const std::string& key, const std::string& text);
  // Optional() after checking `key` against the table; `default_text` is the
  // parser's fallback as text (nullptr when it has none: Required,
  // Optional), `resolves` whether it is written into the document when the
  // key is absent; `*documented` (if given) gets the key's table entry.
  std::optional<YamlValue> Lookup(const std::string& key, const std::string* default_text,
                                  bool resolves, const KeyDoc** documented = nullptr);
  const KeyDoc* Documented(const std::string& key) const;

  YamlValue self_;
  std::set<std::string> known_keys_;  // every key asked for, present or not
  const KeyTable* keys_ = nullptr;
  std::string scope_;
};

/// The shortest decimal text that reads back to exactly `v`.
std::string ShortestDecimal(double v);

/// A sweep value as the text of a `--set` override: a scalar as it is, a
/// list or map in YAML's flow style ("[0.4, 0.2, 0.5]", "{min: 1}").
std::string SweepValueText(const YAML::Node& value);

}  // namespace testbed::runner
