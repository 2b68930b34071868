#pragma once
// Reads a small text file (a scenario, a robot description) whole, before
// any YAML parser sees it: a read error (EIO from a special file) thrown
// inside yaml-cpp's scanner leaks its buffer, and a huge file would be
// parsed whole before any check.

#include <cstdint>
#include <string>

namespace testbed::models {

/// At most this many bytes: the largest bundled file has ~10 KB.
constexpr std::uintmax_t kMaxTextFileBytes = 16u << 20;

/// Whether `path` names a regular file (following links). False, not an
/// exception, for a name the system refuses (too long, bad bytes), so that
/// the caller reports it at its key like a missing file.
bool IsRegularFile(const std::string& path);

/// The file's bytes into `*text`; false with `*why` ("cannot read the file",
/// "the file has N bytes; at most M") on failure.
bool ReadSmallTextFile(const std::string& path, std::string* text, std::string* why);

}  // namespace testbed::models
