#include "runner/scenario/key_docs.h"

#include <algorithm>

namespace testbed::runner {
namespace {

// "a.*" matches every key under a: the keys of such a map are the user's
// own names, which may hold any character.
bool Matches(const std::string& pattern, const std::string& path) {
  if (pattern == path) return true;
  if (pattern.size() < 2 || pattern.compare(pattern.size() - 2, 2, ".*") != 0) return false;
  const std::string prefix = pattern.substr(0, pattern.size() - 1);
  return path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

const KeyDoc* KeyTable::Find(const std::string& path) const {
  for (const KeyDoc& doc : keys) {
    if (Matches(doc.name, path)) return &doc;
  }
  return common != nullptr ? common->Find(path) : nullptr;
}

std::vector<std::string> KeyTable::KeysUnder(const std::string& scope) const {
  std::vector<std::string> names;
  const std::string prefix = scope.empty() ? "" : scope + ".";
  for (const KeyDoc& doc : keys) {
    if (doc.name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = doc.name.substr(prefix.size());
    if (rest.empty() || rest == "*" || rest.find_first_of(".[") != std::string::npos) continue;
    names.push_back(rest);
  }
  if (common != nullptr) {
    for (std::string& name : common->KeysUnder(scope)) names.push_back(std::move(name));
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

}  // namespace testbed::runner
