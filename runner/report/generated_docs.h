#pragma once
// The documentation generated from the key and metric tables: two blocks of
// README.md (between marker comments) and docs/scenario_keys.md beside it.
// `testbed describe --update-readme README.md` writes them; a unit test
// fails when the committed files differ.

#include <string>
#include <vector>

namespace testbed::runner {

struct GeneratedFile {
  std::string path;
  std::string text;
};

/// The command that regenerates the files (for messages).
inline constexpr const char* kRegenerateDocsCommand =
    "build/testbed describe --update-readme README.md";

/// `readme_text` with each generated block replaced by the current tables.
/// Throws std::runtime_error naming a block whose markers are missing.
std::string WithGeneratedBlocks(const std::string& readme_text);

/// The README at `readme_path` with its blocks regenerated, and
/// docs/scenario_keys.md in the README's folder. Throws std::runtime_error
/// when the README cannot be read.
std::vector<GeneratedFile> GeneratedDocs(const std::string& readme_path);

/// Writes (atomically) each of GeneratedDocs whose file on disk differs;
/// returns their paths.
std::vector<std::string> WriteGeneratedDocs(const std::string& readme_path);

/// The paths of GeneratedDocs whose files on disk differ (or are missing).
std::vector<std::string> StaleGeneratedDocs(const std::string& readme_path);

}  // namespace testbed::runner
