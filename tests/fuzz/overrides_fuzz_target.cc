// libFuzzer target over the command line's scenario values: `--set
// KEY=VALUE` and `--sweep KEY=V1,V2,…` (or `KEY=[…]`) on a bundled scenario,
// through PlanStudy as `testbed run` calls it (every grid point loaded).
// Input: one option per line,
//   set KEY=VALUE | sweep KEY=VALUES | file NAME | seed N | trials N
// where `file` picks a bundled scenario by name (default smoke_panda.yaml;
// names that are not bundled are ignored) and seed/trials take what the
// CLI's own checks let through (0 … 2^64 − 1, 1 … 100000). Out: a study, or
// one ScenarioError / std::invalid_argument with a message. A study's first
// point, dumped, must load back to the same bytes. Anything else is a
// finding: a crash, a sanitizer report, another exception type, an empty
// message, a hang or 2 GB. Inputs whose --sweep values give more than 4
// points (a 2 x 2 grid) are skipped: every point is loaded, so a larger grid
// costs loads without reaching other code;
// the grid's bound itself is a unit test's (tests/runner/study_test.cc).

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include "models/description/robot_file_error.h"
#include "runner/run/study.h"
#include "runner/scenario/scenario_error.h"
#include "runner/scenario/scenario_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;
namespace runner = testbed::runner;

namespace {

fs::path g_scenarios;  // the private folder's scenarios/
fs::path g_dump;       // the first point's dump

[[noreturn]] void Finding(const std::string& what) { testbed::fuzz::Finding("overrides", what); }

// Runs `f`: true if it returned, false after a refusal (the loader's and
// the sweep parser's errors).
template <class F>
bool Accepted(const F& f, const char* what) {
  return !testbed::fuzz::Refused<runner::ScenarioError, testbed::models::RobotFileError,
                                 std::invalid_argument>("overrides", what, f);
}

// The request the input's lines make; false if the input is skipped.
bool ReadRequest(const std::string& text, runner::StudyRequest* request) {
  request->file = (g_scenarios / "smoke_panda.yaml").string();
  std::istringstream lines(text);
  std::string line;
  size_t grid = 1;
  while (std::getline(lines, line)) {
    const size_t space = line.find(' ');
    if (space == std::string::npos) continue;
    const std::string verb = line.substr(0, space), value = line.substr(space + 1);
    if (verb == "set") {
      request->overrides.push_back(value);
    } else if (verb == "sweep") {
      request->sweeps.push_back(value);
      try {
        grid *= runner::ParseSweepOption(value).values.size();
      } catch (const std::invalid_argument&) {
      }
      if (grid > 4) return false;
    } else if (verb == "file") {
      // The error_code overload: a name longer than the system allows is no
      // bundled file (the throwing one ended the campaign at 308,646).
      const fs::path bundled = fs::path(TESTBED_SOURCE_DIR) / "scenarios" / value;
      std::error_code no_such_file;
      if (value.find('/') == std::string::npos && bundled.extension() == ".yaml" &&
          fs::is_regular_file(bundled, no_such_file)) {
        request->file = (g_scenarios / value).string();
      }
    } else if (verb == "seed" || verb == "trials") {
      if (value.empty() || value.size() > 19 ||
          value.find_first_not_of("0123456789") != std::string::npos) {
        continue;
      }
      const std::uint64_t n = std::stoull(value);
      if (verb == "seed") request->seed = n;
      if (verb == "trials" && n >= 1 && n <= 100000) request->trials = static_cast<int>(n);
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const fs::path root = testbed::fuzz::PrivateWorkspace("overrides");
  g_scenarios = root / "scenarios";
  const fs::path bundled = fs::path(TESTBED_SOURCE_DIR) / "scenarios";
  for (const auto& entry : fs::directory_iterator(bundled)) {
    if (entry.path().extension() == ".yaml") {
      fs::create_symlink(entry.path(), g_scenarios / entry.path().filename());
    }
  }
  g_dump = g_scenarios / "dump.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  runner::StudyRequest request;
  if (!ReadRequest(std::string(reinterpret_cast<const char*>(data), size), &request)) return 0;
  runner::Study study;
  if (!Accepted([&] { study = runner::PlanStudy(request); }, "plan")) return 0;
  if (study.points.empty()) Finding("a study without points");
  const std::string dump = study.points.front().scenario.resolved_document;
  testbed::fuzz::WriteFile(g_dump, dump);
  std::string again;
  if (!Accepted([&] { again = runner::LoadScenario(g_dump.string()).resolved_document; },
                "load the dump")) {
    Finding("the dump of a study's point does not load:\n" + dump);
  }
  if (again != dump) Finding("the dump changed when loaded again:\n" + dump + "\n---\n" + again);
  return 0;
}
