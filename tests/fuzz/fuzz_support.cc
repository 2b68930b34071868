#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace fs = std::filesystem;

namespace testbed::fuzz {

void Finding(const char* target, const std::string& what) {
  std::fprintf(stderr, "%s fuzzer: %s\n", target, what.c_str());
  std::abort();
}

void WriteFile(const fs::path& path, const char* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzzer: cannot write %s\n", path.c_str());
    std::abort();
  }
}

void WriteFile(const fs::path& path, const std::string& text) {
  WriteFile(path, text.data(), text.size());
}

fs::path PrivateWorkspace(const char* target) {
  const fs::path source(TESTBED_SOURCE_DIR);
  const fs::path root = fs::temp_directory_path() /
                        (std::string("testbed_fuzz_") + target + "." + std::to_string(getpid()));
  fs::create_directories(root / "scenarios");
  for (const char* dir : {"base", "data"}) {
    fs::create_directory_symlink(source / "scenarios" / dir, root / "scenarios" / dir);
  }
  fs::create_directory_symlink(source / "models", root / "models");
  // The folder goes when the process ends normally (libFuzzer's -runs or
  // -max_total_time, or the replay driver).
  static const struct Cleanup {
    fs::path root;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(root, ignored);
    }
  } cleanup{root};
  return root;
}

}  // namespace testbed::fuzz
