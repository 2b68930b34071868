#pragma once
// The one error type of scenario loading: "file:line:column: key.path: what
// was expected (and what was found)".

#include <stdexcept>
#include <string>

namespace testbed::runner {

/// A position in a scenario file, 1-based (0 when unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  std::string ToString() const;
};

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const SourceLocation& where, const std::string& key_path,
                const std::string& message);

  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }

 private:
  SourceLocation where_;
  std::string key_path_;
};

}  // namespace testbed::runner
