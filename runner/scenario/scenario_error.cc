#include "runner/scenario/scenario_error.h"

namespace testbed::runner {
namespace {

std::string Format(const SourceLocation& where, const std::string& key_path,
                   const std::string& message) {
  std::string out = where.ToString() + ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

}  // namespace

std::string SourceLocation::ToString() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ScenarioError::ScenarioError(const SourceLocation& where, const std::string& key_path,
                             const std::string& message)
    : std::runtime_error(Format(where, key_path, message)), where_(where), key_path_(key_path) {}

}  // namespace testbed::runner
