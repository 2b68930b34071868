#include "runner/scenario/yaml_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace testbed::runner {
namespace {

std::string FormatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

bool ParseDouble(const std::string& text, double* out) {
  // YAML's special floats are not accepted: a scenario value must be finite.
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, *out);
  return ec == std::errc() && ptr == end && std::isfinite(*out);
}

}  // namespace

std::string Range::Describe() const {
  if (min && max) return "in [" + FormatNumber(*min) + ", " + FormatNumber(*max) + "]";
  if (min) return (min_exclusive ? "> " : ">= ") + FormatNumber(*min);
  if (max) return "<= " + FormatNumber(*max);
  return "";
}

bool Range::Contains(double v) const {
  if (min && (min_exclusive ? v <= *min : v < *min)) return false;
  if (max && v > *max) return false;
  return true;
}

YamlValue::YamlValue(YAML::Node node, std::string key_path, std::string file)
    : node_(std::move(node)), key_path_(std::move(key_path)), file_(std::move(file)) {}

SourceLocation YamlValue::where() const {
  const YAML::Mark mark = node_.Mark();
  if (mark.is_null()) return {file_, 0, 0};
  return {file_, mark.line + 1, mark.column + 1};
}

void YamlValue::Fail(const std::string& message) const {
  throw ScenarioError(where(), key_path_, message);
}

std::string YamlValue::Describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing (null)";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a sequence of " + std::to_string(node_.size());
  return "'" + node_.Scalar() + "'";
}

double YamlValue::AsNumber(const Range& range) const {
  double v = 0.0;
  if (!node_.IsScalar() || !ParseDouble(node_.Scalar(), &v)) {
    Fail("expected a finite number" + (range.Describe().empty() ? "" : " " + range.Describe()) +
         ", got " + Describe());
  }
  if (!range.Contains(v)) {
    Fail("expected a number " + range.Describe() + ", got " + node_.Scalar());
  }
  return v;
}

std::int64_t YamlValue::AsInteger(const Range& range) const {
  std::int64_t v = 0;
  bool ok = node_.IsScalar();
  if (ok) {
    const std::string& s = node_.Scalar();
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    ok = ec == std::errc() && ptr == s.data() + s.size();
  }
  if (!ok) {
    Fail("expected an integer" + (range.Describe().empty() ? "" : " " + range.Describe()) +
         ", got " + Describe());
  }
  if (!range.Contains(static_cast<double>(v))) {
    Fail("expected an integer " + range.Describe() + ", got " + node_.Scalar());
  }
  return v;
}

bool YamlValue::AsBool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  Fail("expected true or false, got " + Describe());
}

std::string YamlValue::AsString() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) {
    Fail("expected a non-empty string, got " + Describe());
  }
  return node_.Scalar();
}

Eigen::VectorXd YamlValue::AsVector(int size, const Range& range) const {
  const std::string expected = (size < 0 ? std::string("a non-empty sequence of numbers")
                                         : "a sequence of " + std::to_string(size) + " numbers") +
                               (range.Describe().empty() ? "" : " " + range.Describe());
  if (!node_.IsSequence() || node_.size() == 0 ||
      (size >= 0 && static_cast<int>(node_.size()) != size)) {
    Fail("expected " + expected + ", got " + Describe());
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(node_.size()));
  for (size_t i = 0; i < node_.size(); ++i) {
    YamlValue item(node_[i], key_path_ + "[" + std::to_string(i) + "]", file_);
    v[static_cast<Eigen::Index>(i)] = item.AsNumber(range);
  }
  return v;
}

std::vector<YamlValue> YamlValue::AsSequence() const {
  if (!node_.IsSequence()) Fail("expected a sequence, got " + Describe());
  std::vector<YamlValue> items;
  for (size_t i = 0; i < node_.size(); ++i) {
    items.emplace_back(node_[i], key_path_ + "[" + std::to_string(i) + "]", file_);
  }
  return items;
}

MapReader::MapReader(const YamlValue& value) : self_(value) {
  if (!value.IsMap()) {
    value.Fail("expected a map of keys, got " +
               std::string(value.node().IsSequence() ? "a sequence" : "a scalar or nothing"));
  }
}

bool MapReader::Has(const std::string& key) const { return bool(self_.node()[key]); }

YamlValue MapReader::Required(const std::string& key) {
  std::optional<YamlValue> v = Optional(key);
  if (!v) self_.Fail("missing required key '" + key + "'");
  return *v;
}

std::optional<YamlValue> MapReader::Optional(const std::string& key) {
  known_keys_.insert(key);
  const YAML::Node child = self_.node()[key];
  if (!child) return std::nullopt;
  const std::string path = self_.key_path().empty() ? key : self_.key_path() + "." + key;
  return YamlValue(child, path, self_.where().file);
}

double MapReader::Number(const std::string& key, double fallback, const Range& range) {
  const std::optional<YamlValue> v = Optional(key);
  return v ? v->AsNumber(range) : fallback;
}

std::int64_t MapReader::Integer(const std::string& key, std::int64_t fallback, const Range& range) {
  const std::optional<YamlValue> v = Optional(key);
  return v ? v->AsInteger(range) : fallback;
}

bool MapReader::Bool(const std::string& key, bool fallback) {
  const std::optional<YamlValue> v = Optional(key);
  return v ? v->AsBool() : fallback;
}

std::string MapReader::String(const std::string& key, const std::string& fallback) {
  const std::optional<YamlValue> v = Optional(key);
  return v ? v->AsString() : fallback;
}

void MapReader::AcceptOnly(std::initializer_list<const char*> keys) {
  for (const char* key : keys) known_keys_.insert(key);
  Finish();
}

void MapReader::Finish() const {
  for (const auto& entry : self_.node()) {
    const std::string key = entry.first.Scalar();
    if (known_keys_.count(key)) continue;
    std::string allowed;
    for (const std::string& k : known_keys_) allowed += (allowed.empty() ? "" : ", ") + k;
    const std::string path = self_.key_path().empty() ? key : self_.key_path() + "." + key;
    YamlValue(entry.first, path, self_.where().file)
        .Fail("unknown key '" + key + "' (expected one of: " + allowed + ")");
  }
}

YamlValue LoadYamlFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ScenarioError({path, 0, 0}, "", "cannot open scenario file: no such file");
  }
  try {
    return YamlValue(YAML::LoadFile(path), "", path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError({path, e.mark.line + 1, e.mark.column + 1}, "",
                        "YAML syntax error: " + e.msg);
  }
}

}  // namespace testbed::runner
