#include "models/description/data_directory.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <utility>

namespace testbed::models {
namespace {

namespace fs = std::filesystem;

bool IsDirectory(const fs::path& p) {
  std::error_code error;
  return fs::is_directory(p, error);
}

std::pair<std::string, std::string> Resolve() {
  if (const char* env = std::getenv("TESTBED_MODELS_DIR"); env != nullptr && IsDirectory(env)) {
    return {fs::path(env).lexically_normal().string(), "environment"};
  }
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "testbed" / "models";
    if (IsDirectory(installed / "robots")) return {installed.lexically_normal().string(), "installed"};
  }
  return {TESTBED_MODELS_DIR, "source tree"};
}

const std::pair<std::string, std::string>& Resolved() {
  static const std::pair<std::string, std::string> resolved = Resolve();
  return resolved;
}

}  // namespace

const std::string& ModelsDirectory() { return Resolved().first; }
const std::string& ModelsDirectoryOrigin() { return Resolved().second; }

}  // namespace testbed::models
