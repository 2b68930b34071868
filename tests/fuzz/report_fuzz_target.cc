// libFuzzer target over report.json as `testbed compare` reads it: JSON text
// in, a Comparison or one std::invalid_argument out. Each input is the
// report.json of a run folder, compared
//  - with itself, which must give no change at all (a report is always
//    unchanged against itself, whatever its metrics hold);
//  - both ways with a bundled-shaped run (a single run, a Monte Carlo run
//    and a two-key sweep, written by the seeds below), which may give changes
//    or refuse the pair (sweeps that do not match) but nothing else.
// Anything else is a finding: a crash, a sanitizer report, another exception
// type (e.g. a JSON library error that escaped), an empty message, a hang.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "runner/report/baseline_compare.h"
#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;

namespace {

fs::path g_input_dir;                    // holds the input as report.json
std::vector<fs::path> g_reference_dirs;  // the seeds' run folders

[[noreturn]] void Finding(const std::string& what) { testbed::fuzz::Finding("report", what); }

// Compares, true with *out set or false after a std::invalid_argument.
bool Compare(const fs::path& baseline, const fs::path& run, testbed::runner::Comparison* out) {
  try {
    *out = testbed::runner::CompareRunDirs(baseline.string(), run.string(), {});
    out->ToText();  // every change must format
    return true;
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) Finding("an empty message");
    return false;
  } catch (const std::exception& e) {
    Finding(std::string("an exception other than a refusal escaped compare: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const fs::path root = testbed::fuzz::PrivateWorkspace("report");
  g_input_dir = root / "input";
  fs::create_directories(g_input_dir);
  const fs::path seeds = fs::path(TESTBED_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "report";
  for (const char* name : {"single.json", "monte_carlo.json", "sweep.json"}) {
    const fs::path dir = root / fs::path(name).stem();
    fs::create_directories(dir);
    fs::copy_file(seeds / name, dir / "report.json");
    g_reference_dirs.push_back(dir);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  testbed::fuzz::WriteFile(g_input_dir / "report.json", reinterpret_cast<const char*>(data), size);
  testbed::runner::Comparison self;
  if (!Compare(g_input_dir, g_input_dir, &self)) return 0;
  if (self.regressed || !self.changes.empty()) {
    Finding("a report compared with itself changed:\n" + self.ToText());
  }
  for (const fs::path& reference : g_reference_dirs) {
    testbed::runner::Comparison ignored;
    Compare(g_input_dir, reference, &ignored);
    Compare(reference, g_input_dir, &ignored);
  }
  return 0;
}
