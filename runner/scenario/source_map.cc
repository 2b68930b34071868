#include "runner/scenario/source_map.h"

namespace testbed::runner {
namespace {

// Whether `prefix` is `path` or one of its ancestors ("a.b" of "a.b.c" or
// "a.b[1]", but not of "a.bc").
bool IsAncestorOrSelf(const std::string& prefix, const std::string& path) {
  if (prefix.empty()) return true;
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

}  // namespace

void SourceMap::Assign(const std::string& path, const Source& source) {
  for (auto it = sources_.lower_bound(path); it != sources_.end();) {
    if (it->first.compare(0, path.size(), path) != 0) break;
    if (!path.empty() && IsAncestorOrSelf(path, it->first)) {
      it = sources_.erase(it);
    } else {
      ++it;
    }
  }
  sources_[path] = source;
}

const Source& SourceMap::SourceOf(const std::string& path) const {
  const Source* best = &sources_.at("");
  size_t best_length = 0;
  // Few entries (one per overridden subtree): a linear scan is clearest.
  for (const auto& [prefix, source] : sources_) {
    if (prefix.size() >= best_length && IsAncestorOrSelf(prefix, path)) {
      best = &source;
      best_length = prefix.size();
    }
  }
  return *best;
}

std::string ChildPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string ItemPath(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

}  // namespace testbed::runner
