#include "runner/scenario/yaml_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "runner/scenario/key_read_log.h"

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

// What a typed read (Number, Integer, …) asks of the key's documentation:
// the same kind of value, and the same range unless the documented range is
// computed (in parentheses, e.g. from the robot's limits).
void CheckTypedRead(const KeyTable* keys, const KeyDoc* documented, const std::string& kind,
                    const Range* range) {
  if (documented == nullptr) return;
  const KeyDoc& doc = *documented;
  const bool kind_ok = kind == "string"   ? doc.type == "string" || doc.type.rfind("enum{", 0) == 0
                       : kind == "vector" ? doc.type.rfind("vector", 0) == 0
                                          : doc.type == kind;
  if (!kind_ok) {
    throw std::logic_error("the key table of " + keys->owner + " documents '" + doc.name + "' as " +
                           doc.type + ", but its parser reads a " + kind);
  }
  const std::string expected = range != nullptr ? range->Describe() : "";
  if (expected.empty() || doc.range.rfind('(', 0) == 0) return;
  if (doc.range.rfind(expected, 0) != 0) {
    throw std::logic_error("the key table of " + keys->owner + " documents the range of '" +
                           doc.name + "' as '" + doc.range + "', but its parser's range is '" +
                           expected + "'");
  }
}

std::function<void(const KeyTable&, const KeyDoc&)>& KeyReadObserver() {
  static std::function<void(const KeyTable&, const KeyDoc&)> observer;
  return observer;
}

}  // namespace

void SetKeyReadObserver(std::function<void(const KeyTable&, const KeyDoc&)> observer) {
  KeyReadObserver() = std::move(observer);
}

std::string SweepValueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

std::string ShortestDecimal(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, end) : FormatNumber(v);
}

std::string Range::Describe() const {
  if (min && max) {
    return std::string(min_exclusive ? "in (" : "in [") + FormatNumber(*min) + ", " +
           FormatNumber(*max) + "]";
  }
  if (min) return (min_exclusive ? "> " : ">= ") + FormatNumber(*min);
  if (max) return "<= " + FormatNumber(*max);
  return "";
}

bool Range::Contains(double v) const {
  if (min && (min_exclusive ? v <= *min : v < *min)) return false;
  if (max && v > *max) return false;
  return true;
}

YamlValue::YamlValue(YAML::Node node, std::string key_path,
                     std::shared_ptr<const SourceMap> sources)
    : node_(std::move(node)), key_path_(std::move(key_path)), sources_(std::move(sources)) {}

SourceLocation YamlValue::where() const {
  const Source& source = this->source();
  const YAML::Mark mark = node_.Mark();
  if (mark.is_null() || !source.has_lines) return {source.label, 0, 0};
  return {source.label, mark.line + 1, mark.column + 1};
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
    const YamlValue item = Child(node_[i], ItemPath(key_path_, i));
    v[static_cast<Eigen::Index>(i)] = item.AsNumber(range);
  }
  return v;
}

std::vector<YamlValue> YamlValue::AsSequence() const {
  if (!node_.IsSequence()) Fail("expected a sequence, got " + Describe());
  std::vector<YamlValue> items;
  for (size_t i = 0; i < node_.size(); ++i) {
    items.push_back(Child(node_[i], ItemPath(key_path_, i)).WithKeys(keys_, scope_ + "[]"));
  }
  return items;
}

YamlValue YamlValue::WithKeys(const KeyTable* keys, std::string scope) const {
  YamlValue v = *this;
  v.keys_ = keys;
  v.scope_ = keys != nullptr ? std::move(scope) : std::string();
  return v;
}

MapReader::MapReader(const YamlValue& value)
    : self_(value), keys_(value.keys()), scope_(value.scope()) {
  if (!value.IsMap()) {
    value.Fail("expected a map of keys, got " +
               std::string(value.node().IsSequence() ? "a sequence" : "a scalar or nothing"));
  }
}

MapReader::MapReader(const YamlValue& value, const KeyTable* keys)
    : MapReader(value.WithKeys(keys, "")) {}

void MapReader::UseKeys(const KeyTable* keys) {
  keys_ = keys;
  scope_.clear();
}

const KeyDoc* MapReader::Documented(const std::string& key) const {
  const std::string path = scope_.empty() ? key : scope_ + "." + key;
  const KeyDoc* doc = keys_->Find(path);
  if (doc == nullptr) {
    throw std::logic_error("the parser of " + keys_->owner + " reads key '" + path +
                           "', which its key table does not document");
  }
  if (KeyReadObserver()) KeyReadObserver()(*keys_, *doc);
  return doc;
}

std::optional<YamlValue> MapReader::Lookup(const std::string& key, const std::string* default_text,
                                           bool resolves, const KeyDoc** documented) {
  known_keys_.insert(key);
  const KeyDoc* doc = keys_ != nullptr ? Documented(key) : nullptr;
  if (documented != nullptr) *documented = doc;
  // A fallback the document does not get (a sentinel outside the range, an
  // empty string) may be documented as no default.
  if (doc != nullptr && default_text != nullptr && doc->default_text.rfind('(', 0) != 0 &&
      doc->default_text != *default_text && (resolves || !doc->default_text.empty())) {
    throw std::logic_error("the key table of " + keys_->owner + " documents the default of '" +
                           doc->name + "' as '" + doc->default_text +
                           "', but its parser's default is '" + *default_text + "'");
  }
  const YAML::Node child = self_.node()[key];
  if (!child) return std::nullopt;
  const YamlValue value = self_.Child(child, ChildPath(self_.key_path(), key));
  if (doc == nullptr) return value;
  // A map with a table of its own is checked against that table's top.
  if (doc->nested != nullptr) return value.WithKeys(doc->nested, "");
  return value.WithKeys(keys_, scope_.empty() ? key : scope_ + "." + key);
}

bool MapReader::Has(const std::string& key) const { return bool(self_.node()[key]); }

YamlValue MapReader::Required(const std::string& key) {
  std::optional<YamlValue> v = Optional(key);
  if (!v) self_.Fail("missing required key '" + key + "'");
  return *v;
}

std::optional<YamlValue> MapReader::Optional(const std::string& key) {
  return Lookup(key, nullptr, false);
}

void MapReader::Resolve(const std::string& key, const std::string& text) {
  YAML::Node node = self_.node();  // a handle: writes go into the document
  node[key] = text;
}

double MapReader::Number(const std::string& key, double fallback, const Range& range) {
  // A sentinel default outside the accepted range ("unset") stays implicit.
  const bool resolves = std::isfinite(fallback) && range.Contains(fallback);
  const std::string text = ShortestDecimal(fallback);
  const KeyDoc* doc = nullptr;
  const std::optional<YamlValue> v = Lookup(key, &text, resolves, &doc);
  CheckTypedRead(keys_, doc, "number", &range);
  if (v) return v->AsNumber(range);
  if (resolves) Resolve(key, text);
  return fallback;
}

std::int64_t MapReader::Integer(const std::string& key, std::int64_t fallback, const Range& range) {
  const bool resolves = range.Contains(static_cast<double>(fallback));
  const std::string text = std::to_string(fallback);
  const KeyDoc* doc = nullptr;
  const std::optional<YamlValue> v = Lookup(key, &text, resolves, &doc);
  CheckTypedRead(keys_, doc, "integer", &range);
  if (v) return v->AsInteger(range);
  if (resolves) Resolve(key, text);
  return fallback;
}

bool MapReader::Bool(const std::string& key, bool fallback) {
  const std::string text = fallback ? "true" : "false";
  const KeyDoc* doc = nullptr;
  const std::optional<YamlValue> v = Lookup(key, &text, true, &doc);
  CheckTypedRead(keys_, doc, "bool", nullptr);
  if (v) return v->AsBool();
  Resolve(key, text);
  return fallback;
}

std::string MapReader::String(const std::string& key, const std::string& fallback) {
  const KeyDoc* doc = nullptr;
  const std::optional<YamlValue> v = Lookup(key, &fallback, !fallback.empty(), &doc);
  CheckTypedRead(keys_, doc, "string", nullptr);
  if (v) return v->AsString();
  if (!fallback.empty()) Resolve(key, fallback);
  return fallback;
}

Eigen::VectorXd MapReader::Vector(const std::string& key, const Eigen::VectorXd& fallback,
                                  const Range& range) {
  std::string text = "[";
  for (const double x : fallback) text += (text.size() > 1 ? ", " : "") + ShortestDecimal(x);
  text += "]";
  const KeyDoc* doc = nullptr;
  const std::optional<YamlValue> v = Lookup(key, &text, true, &doc);
  CheckTypedRead(keys_, doc, "vector", &range);
  if (v) return v->AsVector(static_cast<int>(fallback.size()), range);
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (const double x : fallback) list.push_back(ShortestDecimal(x));
  YAML::Node node = self_.node();
  node[key] = list;
  return fallback;
}

void MapReader::AcceptOnly(std::initializer_list<const char*> keys) {
  for (const char* key : keys) {
    if (keys_ != nullptr) Documented(key);
    known_keys_.insert(key);
  }
  Finish();
}

void MapReader::Finish() const {
  for (const auto& entry : self_.node()) {
    const std::string key = entry.first.Scalar();
    if (known_keys_.count(key)) continue;
    std::set<std::string> accepted = known_keys_;
    if (keys_ != nullptr) {
      for (const std::string& k : keys_->KeysUnder(scope_)) accepted.insert(k);
    }
    std::string allowed;
    for (const std::string& k : accepted) allowed += (allowed.empty() ? "" : ", ") + k;
    self_.Child(entry.first, ChildPath(self_.key_path(), key))
        .Fail("unknown key '" + key + "' (expected one of: " + allowed + ")");
  }
}

}  // namespace testbed::runner
