#include "runner/scenario/scenario_document.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "models/description/text_file.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxExtendsDepth = 16;

Source FileSource(const std::string& file) {
  return {file, fs::absolute(file).parent_path().string(), true};
}

// Whether every item of a list is a map with a scalar `name`.
bool IsNamedList(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) return false;
  return std::all_of(node.begin(), node.end(), [](const YAML::Node& item) {
    return item.IsMap() && item["name"] && item["name"].IsScalar();
  });
}

// Index of the item named `name` in a named list, or -1.
int FindNamed(const YAML::Node& list, const std::string& name) {
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i].IsMap() && list[i]["name"] && list[i]["name"].Scalar() == name)
      return static_cast<int>(i);
  }
  return -1;
}

[[noreturn]] void FailAt(const YAML::Node& node, const Source& source, const std::string& path,
                         const std::string& message) {
  const YAML::Mark mark = node.Mark();
  throw ScenarioError(
      {source.label, mark.is_null() ? 0 : mark.line + 1, mark.is_null() ? 0 : mark.column + 1},
      path, message);
}

// An item `{name: X, remove: true}` of a named list removes X from the base.
bool IsRemoval(const YAML::Node& item) {
  return item.size() == 2 && item["remove"] && item["remove"].IsScalar() &&
         item["remove"].Scalar() == "true";
}

// Lays `over` (from `source`) onto `target` in place; `path` is target's key
// path. Nodes are shared, not copied, so that they keep their line marks.
void Overlay(YAML::Node target, const YAML::Node& over, const std::string& path,
             const Source& source, SourceMap* sources) {
  if (target.IsMap() && over.IsMap()) {
    for (const auto& entry : over) {
      const std::string key = entry.first.Scalar();
      const std::string child = ChildPath(path, key);
      const YAML::Node& existing = static_cast<const YAML::Node&>(target)[key];
      if (entry.second.IsNull()) {
        // `key: null` (or `key: ~`) removes the base's key.
        if (!existing) {
          FailAt(
              entry.first, source, child,
              "a null value removes a key of the base scenario, but the base has no '" + key + "'");
        }
        target.remove(key);
        sources->Assign(child, source);
      } else if (existing) {
        Overlay(target[key], entry.second, child, source, sources);
      } else {
        // The file's own key node, not one made from its text: errors at
        // the key keep its line.
        target.force_insert(entry.first, entry.second);
        sources->Assign(child, source);
      }
    }
    return;
  }
  if (IsNamedList(target) && IsNamedList(over)) {
    for (const YAML::Node& item : over) {
      const int i = FindNamed(target, item["name"].Scalar());
      if (IsRemoval(item)) {
        if (i < 0) {
          FailAt(item, source, path,
                 "no item named '" + item["name"].Scalar() + "' in the base scenario to remove");
        }
        target.remove(static_cast<size_t>(i));
        // Later items moved up by one: their recorded sources would now name
        // the wrong items, so the whole list is this file's from here on.
        sources->Assign(path, source);
      } else if (i >= 0) {
        Overlay(target[static_cast<size_t>(i)], item, ItemPath(path, static_cast<size_t>(i)),
                source, sources);
      } else {
        sources->Assign(ItemPath(path, target.size()), source);
        target.push_back(item);
      }
    }
    return;
  }
  target = over;
  sources->Assign(path, source);
}

// A document expands its aliases wherever it is read: ten aliases of ten
// aliases of … ("billion laughs") make a 1 KB file of 10^9 values, and every
// walk over it would never end. The largest bundled scenario has ~3,000.
constexpr int kMaxDocumentValues = 200000;
// An alias inside its own anchor (`a: &a [*a]`) makes yaml-cpp build a
// cycle: every walk would recurse until the stack overflows. Bundled
// scenarios nest 8 levels at most.
constexpr int kMaxDocumentDepth = 64;

// YAML forbids a key twice in one map; yaml-cpp keeps both and finds the
// first, so a second `name:` would be silently ignored. Refused, naming both.
// Also counts the values, aliases expanded, against kMaxDocumentValues.
void CheckDocument(const YAML::Node& node, const std::string& file, int* values, int depth = 0) {
  if (depth > kMaxDocumentDepth) {
    const YAML::Mark mark = node.Mark();
    throw ScenarioError({file, mark.line + 1, mark.column + 1}, "",
                        "the document nests deeper than " + std::to_string(kMaxDocumentDepth) +
                            " levels (a YAML alias inside its own anchor?)");
  }
  if (++*values > kMaxDocumentValues) {
    const YAML::Mark mark = node.Mark();
    throw ScenarioError({file, mark.line + 1, mark.column + 1}, "",
                        "the document expands to more than " + std::to_string(kMaxDocumentValues) +
                            " values (through YAML aliases?); a scenario is far smaller");
  }
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) CheckDocument(item, file, values, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& entry : node) {
    if (entry.first.IsScalar()) {
      const std::string key = entry.first.Scalar();
      const YAML::Mark mark = entry.first.Mark();
      const auto [it, inserted] = seen.emplace(key, mark);
      if (!inserted) {
        throw ScenarioError({file, mark.line + 1, mark.column + 1}, "",
                            "key '" + key + "' appears twice in one map (first at line " +
                                std::to_string(it->second.line + 1) + ")");
      }
    } else {
      CheckDocument(entry.first, file, values, depth + 1);
    }
    CheckDocument(entry.second, file, values, depth + 1);
  }
}

YAML::Node ParseFile(const std::string& file) {
  if (!models::IsRegularFile(file)) {
    throw ScenarioError({file, 0, 0}, "", "cannot open scenario file: no such file");
  }
  std::string text, why;
  if (!models::ReadSmallTextFile(file, &text, &why)) throw ScenarioError({file, 0, 0}, "", why);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError({file, e.mark.line + 1, e.mark.column + 1}, "",
                        "YAML syntax error: " + e.msg);
  }
  int values = 0;
  CheckDocument(root, file, &values);
  return root;
}

ScenarioDocument LoadWithBases(const std::string& file, std::vector<std::string>* chain) {
  ScenarioDocument doc;
  doc.file = file;
  doc.root = ParseFile(file);
  doc.sources = std::make_shared<SourceMap>(FileSource(file));
  const YamlValue root = doc.Root();
  if (!doc.root.IsMap() || !doc.root["extends"]) return doc;

  const YamlValue extends = root.Child(doc.root["extends"], "extends");
  // Relative to the extending file, and printed the way that file was named.
  const fs::path relative(extends.AsString());
  const std::string base_file =
      (relative.is_absolute() ? relative : fs::path(file).parent_path() / relative)
          .lexically_normal()
          .string();
  std::error_code canonical_error;  // a name the system refuses: compared as written
  std::string canonical = fs::weakly_canonical(base_file, canonical_error).string();
  if (canonical_error) canonical = base_file;
  if (std::find(chain->begin(), chain->end(), canonical) != chain->end()) {
    extends.Fail("extends itself through '" + base_file + "' (a cycle)");
  }
  if (static_cast<int>(chain->size()) >= kMaxExtendsDepth) {
    extends.Fail("more than " + std::to_string(kMaxExtendsDepth) + " levels of 'extends'");
  }
  if (!models::IsRegularFile(base_file)) extends.Fail("base scenario not found: " + base_file);
  chain->push_back(canonical);
  ScenarioDocument base = LoadWithBases(base_file, chain);
  chain->pop_back();
  if (!base.root.IsMap()) {
    throw ScenarioError({base_file, 1, 1}, "", "expected a map of keys at the top of a scenario");
  }

  // The base's top-level keys keep its name; everything this file sets, and
  // whatever is new, is this file's.
  YAML::Node own = doc.root;
  own.remove("extends");
  for (const auto& entry : base.root) {
    const std::string key = entry.first.Scalar();
    if (!base.sources->IsAssigned(key)) base.sources->Assign(key, FileSource(base_file));
  }
  base.sources->SetRoot(FileSource(file));
  Overlay(base.root, own, "", FileSource(file), base.sources.get());
  base.file = file;
  return base;
}

// Splits "a.b[2].c" into {"a", "b", "2", "c"}.
std::vector<std::string> SplitPath(const std::string& path) {
  std::string text = path;
  std::replace(text.begin(), text.end(), '[', '.');
  text.erase(std::remove(text.begin(), text.end(), ']'), text.end());
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = text.find('.', start);
    parts.push_back(text.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

bool IsIndex(const std::string& s) {
  return !s.empty() && s.size() < 9 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Metric names have dots of their own ("calibration.position_rms_after_mm.p95"):
// under `expect` (`tolerances`), {"expect", a, b, …} becomes {"expect", metric}
// or {"expect", metric, "min" | "max"} ({…, "rtol" | "atol"}), the metric
// being one the block has, or else everything after the block's name (but a
// final bound).
std::vector<std::string> MetricPath(const YAML::Node& root, const std::vector<std::string>& parts,
                                    const std::string& low, const std::string& high) {
  auto join = [&](size_t end) {
    std::string metric;
    for (size_t k = 1; k < end; ++k) metric += (k > 1 ? "." : "") + parts[k];
    return metric;
  };
  // A block an earlier override removed is absent: a lookup of a missing key
  // gives a node on which anything but a truth test throws.
  const YAML::Node block = root[parts[0]];
  auto has = [&](const std::string& metric) { return block && block.IsMap() && block[metric]; };
  const std::string whole = join(parts.size());
  const std::string& last = parts.back();
  if (!has(whole) && parts.size() > 2 && (last == low || last == high))
    return {parts[0], join(parts.size() - 1), last};
  return {parts[0], whole};
}

void ApplyOverride(ScenarioDocument* doc, const std::string& option, const std::string& kind) {
  const std::string label = kind + " " + option;
  const Source source{label, fs::current_path().string(), false};
  auto fail = [&](const std::string& path, const std::string& message) {
    throw ScenarioError({label, 0, 0}, path, message);
  };
  const size_t eq = option.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail("", "expected key.path=value (e.g. --set steps.calibration.poses=80)");
  }
  const std::string key_path = option.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(option.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail(key_path, "the value is not valid YAML: " + e.msg);
  }
  int values = 0;
  CheckDocument(value, label, &values);
  // A sweep point replaces a value with one of its kind: a list (a
  // position) with a list, a map with a map, never a whole block with a
  // scalar.
  auto check_scalar = [&](const YAML::Node& existing, const std::string& at) {
    if (kind != "sweep" || !existing) return;
    if ((existing.IsMap() && !value.IsMap()) || (existing.IsSequence() && !value.IsSequence())) {
      fail(at, std::string("a sweep value here replaces a ") +
                   (existing.IsMap() ? "map: it must be a map" : "list: it must be a list"));
    }
  };
  std::vector<std::string> parts = SplitPath(key_path);
  if (parts.size() > 1 && parts[0] == "expect") parts = MetricPath(doc->root, parts, "min", "max");
  if (parts.size() > 1 && parts[0] == "tolerances")
    parts = MetricPath(doc->root, parts, "rtol", "atol");
  // `--set KEY=null` removes the key, as `KEY: null` does under extends.
  const bool remove = kind == "--set" && value.IsNull();
  YAML::Node node = doc->root;
  std::string path;
  for (size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    if (part.empty()) fail(key_path, "empty key in the path '" + key_path + "'");
    if (node.IsSequence()) {
      int index = IsIndex(part) ? std::stoi(part) : FindNamed(node, part);
      if (index < 0 || index >= static_cast<int>(node.size())) {
        std::string names;
        if (IsNamedList(node)) {
          for (const YAML::Node& item : node)
            names += (names.empty() ? "" : ", ") + item["name"].Scalar();
        }
        fail(path, "no item '" + part + "' in this list (it has " + std::to_string(node.size()) +
                       " items" + (names.empty() ? "" : ": " + names) + ")");
      }
      path = ItemPath(path, static_cast<size_t>(index));
      if (last && remove) fail(path, "null removes a key of a map; a list item stays");
      if (last) {
        check_scalar(node[static_cast<size_t>(index)], path);
        node[static_cast<size_t>(index)] = value;
      } else {
        node.reset(node[static_cast<size_t>(index)]);
      }
    } else if (node.IsMap() || node.IsNull()) {
      path = ChildPath(path, part);
      if (last && remove) {
        if (!static_cast<const YAML::Node&>(node)[part])
          fail(path, "null removes a key, but there is no '" + part + "' here");
        node.remove(part);
        return;
      }
      if (last) {
        check_scalar(static_cast<const YAML::Node&>(node)[part], path);
        node[part] = value;
      } else {
        if (!static_cast<const YAML::Node&>(node)[part]) {
          node[part] = YAML::Node(YAML::NodeType::Map);
          doc->sources->Assign(path, source);  // a map the option made is the option's
        }
        node.reset(node[part]);
      }
    } else {
      fail(path, "'" + part + "' goes below a single value ('" + node.Scalar() + "')");
    }
  }
  doc->sources->Assign(path, source);
}

}  // namespace

ScenarioDocument LoadScenarioDocument(const std::string& file,
                                      const std::vector<std::string>& overrides,
                                      const std::vector<std::string>& point) {
  std::error_code canonical_error;
  std::string canonical = fs::weakly_canonical(file, canonical_error).string();
  if (canonical_error) canonical = file;
  std::vector<std::string> chain = {canonical};
  ScenarioDocument doc = LoadWithBases(file, &chain);
  if (!doc.root.IsMap()) {
    throw ScenarioError({file, 1, 1}, "", "expected a map of keys at the top of a scenario");
  }
  for (const std::string& option : overrides) ApplyOverride(&doc, option, "--set");
  for (const std::string& option : point) ApplyOverride(&doc, option, "sweep");
  return doc;
}

std::string DumpDocument(const YAML::Node& root) {
  // Each map keeps its insertion order: the file's keys, then the defaults
  // in the order the reader asked for them.
  YAML::Emitter out;
  out.SetIndent(2);
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace testbed::runner
