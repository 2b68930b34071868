#pragma once
// What the fuzz targets share: how a finding ends the run, how an input
// becomes a file, and a private workspace in which the bundled files resolve
// as they do in the repository.

#include <cstddef>
#include <exception>
#include <filesystem>
#include <string>

namespace testbed::fuzz {

/// Prints "<target> fuzzer: <what>" and aborts: libFuzzer saves the input.
[[noreturn]] void Finding(const char* target, const std::string& what);

/// Writes `size` bytes to `path`, replacing it (a write error aborts: it is
/// the machine's, not the input's).
void WriteFile(const std::filesystem::path& path, const char* data, std::size_t size);
void WriteFile(const std::filesystem::path& path, const std::string& text);

/// A folder of its own under the temporary directory, holding `scenarios/`
/// with the bundled `base` and `data` linked in, and `models` linked to the
/// bundled models (so a seed's `extends: base/…`, `../models/…` and a
/// description's `urdf:` resolve), removed when the process ends normally.
std::filesystem::path PrivateWorkspace(const char* target);

/// Runs `f`: false if it returned, true if it threw one of `Refusals` (the
/// errors the code under test promises) with a message. Any other exception,
/// or a refusal without a message, is a finding of `target` about `what`.
template <class... Refusals, class F>
bool Refused(const char* target, const char* what, const F& f) {
  try {
    f();
    return false;
  } catch (const std::exception& e) {
    if (!(dynamic_cast<const Refusals*>(&e) || ...)) {
      Finding(target, std::string(what) + ": an exception other than a refusal: " + e.what());
    }
    if (std::string(e.what()).empty()) Finding(target, std::string(what) + ": an empty message");
  }
  return true;
}

}  // namespace testbed::fuzz
