#pragma once
// Where each part of a merged scenario document came from. A document built
// from `extends:` files and `--set` overrides mixes nodes of several sources;
// an error must still name the right file (or the command-line option).
// Sources are recorded per key path ("steps[0].sweeps[2].joint"): a path's
// source is that of its longest recorded prefix.

#include <map>
#include <string>

namespace testbed::runner {

struct Source {
  /// A file path, or a label such as "--set seed=3" for command-line values.
  std::string label;
  /// Relative paths inside this source resolve against this directory (the
  /// file's folder, or the working directory for the command line).
  std::string base_directory;
  /// Whether YAML marks (line, column) refer to this source.
  bool has_lines = true;
};

class SourceMap {
 public:
  explicit SourceMap(Source root) { sources_[""] = std::move(root); }

  /// `path` and everything below it now come from `source`.
  void Assign(const std::string& path, const Source& source);
  const Source& SourceOf(const std::string& path) const;
  /// Whether `path` itself (not an ancestor) has a recorded source.
  bool IsAssigned(const std::string& path) const { return sources_.count(path) > 0; }
  /// The source of every path not recorded otherwise.
  void SetRoot(const Source& source) { sources_[""] = source; }

 private:
  std::map<std::string, Source> sources_;
};

/// "a.b" for a map key, "a[3]" for a sequence item ("b" / "[3]" at the root).
std::string ChildPath(const std::string& parent, const std::string& key);
std::string ItemPath(const std::string& parent, size_t index);

}  // namespace testbed::runner
