#include "models/description/yaml_fields.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "models/description/text_file.h"

namespace testbed::models {

Field::Field(YAML::Node node, std::string key_path, std::string file)
    : node_(std::move(node)), key_path_(std::move(key_path)), file_(std::move(file)) {}

void Field::Fail(const std::string& message) const {
  std::string where = file_;
  const YAML::Mark mark = node_.Mark();
  if (!mark.is_null()) {
    where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }
  throw RobotFileError(where + ": " + (key_path_.empty() ? "" : key_path_ + ": ") + message);
}

std::string Field::Describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing (null)";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a sequence of " + std::to_string(node_.size());
  return "'" + node_.Scalar() + "'";
}

double Field::Number() const {
  // from_chars rounds correctly, so "0.0825" is the same double as the C++
  // literal 0.0825; YAML's .inf and .nan are rejected.
  double v = 0.0;
  bool ok = node_.IsScalar();
  if (ok) {
    const std::string& s = node_.Scalar();
    const char* begin = s.data();
    const char* end = begin + s.size();
    if (begin != end && *begin == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, end, v);
    ok = ec == std::errc() && ptr == end && std::isfinite(v);
  }
  if (!ok) Fail("expected a finite number, got " + Describe());
  return v;
}

std::string Field::String() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) {
    Fail("expected a non-empty string, got " + Describe());
  }
  return node_.Scalar();
}

std::vector<Field> Field::Sequence(int size) const {
  if (!node_.IsSequence() || node_.size() == 0 ||
      (size >= 0 && static_cast<int>(node_.size()) != size)) {
    Fail("expected a sequence of " +
         (size < 0 ? std::string("at least one item") : std::to_string(size) + " items") +
         ", got " + Describe());
  }
  std::vector<Field> out;
  for (size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], key_path_ + "[" + std::to_string(i) + "]", file_);
  }
  return out;
}

Eigen::VectorXd Field::Vector(int size) const {
  if (!node_.IsSequence() || static_cast<int>(node_.size()) != size) {
    Fail("expected a sequence of " + std::to_string(size) + " numbers, got " + Describe());
  }
  const std::vector<Field> items = Sequence(size);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = items[static_cast<size_t>(i)].Number();
  return v;
}

std::vector<std::string> Field::Strings(int size) const {
  if (!node_.IsSequence() || static_cast<int>(node_.size()) != size) {
    Fail("expected a sequence of " + std::to_string(size) + " names, got " + Describe());
  }
  std::vector<std::string> out;
  for (const Field& item : Sequence(size)) out.push_back(item.String());
  return out;
}

std::vector<std::string> Field::Keys() const {
  if (!node_.IsMap()) Fail("expected a map, got " + Describe());
  std::vector<std::string> out;
  for (const auto& item : node_) out.push_back(item.first.Scalar());
  return out;
}

Fields::Fields(const Field& map) : self_(map) {
  if (!map.IsMap()) map.Fail("expected a map, got " + map.Describe());
}

std::optional<Field> Fields::Optional(const std::string& key) {
  known_.insert(key);
  const YAML::Node& map = self_.node_;  // const: a missing key must not be inserted
  const YAML::Node node = map[key];
  if (!node.IsDefined()) return std::nullopt;
  return Field(node, self_.key_path_.empty() ? key : self_.key_path_ + "." + key, self_.file_);
}

Field Fields::Required(const std::string& key) {
  std::optional<Field> f = Optional(key);
  if (!f) {
    Field(self_.node_, self_.key_path_.empty() ? key : self_.key_path_ + "." + key, self_.file_)
        .Fail("missing required key");
  }
  return *f;
}

Field Fields::OneOf(const std::string& key, const std::string& suffix_a,
                    const std::string& suffix_b, std::string* suffix) {
  std::optional<Field> a = Optional(key + suffix_a);
  std::optional<Field> b = Optional(key + suffix_b);
  if (a && b) b->Fail("give either " + key + suffix_a + " or " + key + suffix_b + ", not both");
  if (!a && !b) {
    Field(self_.node_, self_.key_path_.empty() ? key : self_.key_path_ + "." + key, self_.file_)
        .Fail("missing required key " + key + suffix_a + " or " + key + suffix_b);
  }
  *suffix = a ? suffix_a : suffix_b;
  return a ? *a : *b;
}

void Fields::Finish() const {
  for (const auto& item : self_.node_) {
    const std::string key = item.first.Scalar();
    if (known_.count(key) != 0) continue;
    std::string accepted;
    for (const std::string& k : known_) accepted += (accepted.empty() ? "" : ", ") + k;
    Field(item.first, self_.key_path_.empty() ? key : self_.key_path_ + "." + key, self_.file_)
        .Fail("unknown key (expected one of: " + accepted + ")");
  }
}

Field LoadYaml(const std::string& path) {
  std::string text, why;
  if (!ReadSmallTextFile(path, &text, &why)) {
    throw RobotFileError(path + ": robot description file: " + why);
  }
  try {
    return Field(YAML::Load(text), "", path);
  } catch (const YAML::Exception& e) {
    throw RobotFileError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                         std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

}  // namespace testbed::models
