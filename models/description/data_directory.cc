#include "models/description/data_directory.h"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace testbed::models {
namespace {

namespace fs = std::filesystem;

bool IsDirectory(const fs::path& p) {
  std::error_code error;
  return fs::is_directory(p, error);
}

using Location = std::pair<std::string, std::string>;  // folder, origin

std::optional<Location>& Override() {
  static std::optional<Location> location;
  return location;
}

bool& ResolvedOnce() {
  static bool resolved = false;
  return resolved;
}

Location Resolve() {
  if (Override()) return *Override();
  if (const char* env = std::getenv("TESTBED_MODELS_DIR"); env != nullptr && IsDirectory(env)) {
    return {fs::path(env).lexically_normal().string(), "environment"};
  }
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "testbed" / "models";
    if (IsDirectory(installed / "robots"))
      return {installed.lexically_normal().string(), "installed"};
  }
  return {TESTBED_MODELS_DIR, "source tree"};
}

const Location& Resolved() {
  static const Location resolved = Resolve();
  ResolvedOnce() = true;
  return resolved;
}

}  // namespace

const std::string& ModelsDirectory() { return Resolved().first; }
const std::string& ModelsDirectoryOrigin() { return Resolved().second; }

void OverrideModelsDirectory(const std::string& dir) {
  if (!IsDirectory(dir)) throw std::invalid_argument("--models-dir " + dir + ": not a folder");
  if (ResolvedOnce()) {
    throw std::invalid_argument("--models-dir " + dir + ": the models folder is already in use");
  }
  Override() = Location{fs::path(dir).lexically_normal().string(), "option"};
}

std::string ModelsEnvironmentProblem() {
  const char* env = std::getenv("TESTBED_MODELS_DIR");
  if (env == nullptr || IsDirectory(env)) return "";
  return std::string("TESTBED_MODELS_DIR=") + env +
         ": not a folder (unset it to use the bundled data)";
}

}  // namespace testbed::models
