// libFuzzer target over the scenario loader and validator: YAML text in,
// a Scenario or one ScenarioError out. Anything else is a finding:
// a crash, a sanitizer report, an exception of another type, a hang (the
// fuzzer's -timeout) or a scenario whose `testbed dump` does not load back
// to the same bytes (the README promises that it does).
//
// Each input is written as scenarios/input.yaml of a private folder whose
// `base`, `data` and `../models` point at the bundled ones, so a seed's
// `extends: base/…` and relative paths resolve as they do in the repository.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "models/description/robot_file_error.h"
#include "runner/scenario/scenario_error.h"
#include "runner/scenario/scenario_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;

namespace {

fs::path g_input;  // the folder's scenarios/input.yaml
fs::path g_dump;   // a loaded input's dump, loaded again

[[noreturn]] void Finding(const std::string& what) { testbed::fuzz::Finding("scenario", what); }

// Loads `path`: true with `*dump` set, or false after a ScenarioError (or a
// RobotFileError for a loaded robot description). Bad input must end in one
// of them: one located message (file:line:column:
// key) that the CLI prints before exit 2. Any other exception means the
// loader trusted its input somewhere (an unlocated message, an out_of_range
// from a container, a bad_alloc from a size it did not bound).
bool Load(const fs::path& path, std::string* dump) {
  try {
    *dump = testbed::runner::LoadScenario(path.string()).resolved_document;
    return true;
  } catch (const testbed::runner::ScenarioError&) {
    return false;
  } catch (const testbed::models::RobotFileError&) {  // located in the robot's own file
    return false;
  } catch (const std::exception& e) {
    Finding(std::string("an error without a location escaped the loader: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const fs::path root = testbed::fuzz::PrivateWorkspace("scenario");
  g_input = root / "scenarios" / "input.yaml";
  g_dump = root / "scenarios" / "dump.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  testbed::fuzz::WriteFile(g_input, reinterpret_cast<const char*>(data), size);
  std::string dump;
  if (!Load(g_input, &dump)) return 0;

  // The dump of a valid scenario is a valid scenario with the same dump.
  testbed::fuzz::WriteFile(g_dump, dump);
  std::string again;
  if (!Load(g_dump, &again)) Finding("the dump of a valid scenario does not load:\n" + dump);
  if (again != dump) Finding("the dump changed when loaded again:\n" + dump + "\n---\n" + again);
  return 0;
}
