#pragma once
// Runs the built `testbed` CLI from a test and captures what it printed.

#include <sys/wait.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace testbed::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline CommandResult RunCli(const std::string& args) {
  const std::string command = std::string(TESTBED_CLI_PATH) + " " + args + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// A file of the runner tests' data folder.
inline std::string RunnerData(const std::string& name) {
  return std::string(TESTBED_TEST_DATA_DIR) + "/" + name;
}

/// A bundled scenario file (scenarios/NAME).
inline std::string BundledScenario(const std::string& name) {
  return std::string(TESTBED_SCENARIOS_DIR) + "/" + name;
}

/// A whole file's bytes ("" if it cannot be read).
inline std::string ReadTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// An empty-to-be folder under the temp directory, private to this process:
/// testbed_<name>_<pid> (removed if a previous run left it).
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("testbed_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace testbed::testing
