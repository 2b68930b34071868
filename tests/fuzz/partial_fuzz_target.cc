// libFuzzer target over partial.json as `testbed merge` reads it: JSON text
// in, a Partial (then a merged study) or one std::invalid_argument /
// ScenarioError out. Each input is the partial.json of a shard folder; once
// read, it is merged alone and given twice (which must be refused), and a
// merge that succeeds must write a partial that reads back to the same
// bytes. A relative `request.file` resolves against the repository and a
// fingerprint of "*" is the study's own, so the seeds (shards of
// smoke_panda) reach the merge itself. Anything else is a
// finding: a crash, a sanitizer report, another exception type (a JSON
// library error, a length_error from a size taken from the file), an empty
// message, a hang or 2 GB.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "runner/run/partial_result.h"
#include "runner/scenario/scenario_error.h"
#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;
using testbed::runner::Partial;

namespace {

fs::path g_shard_dir;  // holds the input as partial.json
fs::path g_again_dir;  // holds a merged study's partial, read again

[[noreturn]] void Finding(const std::string& what) { testbed::fuzz::Finding("partial", what); }

// Runs `f`: true after a refusal (the reader's and the merge's errors).
template <class F>
bool Refused(const F& f, const char* what) {
  return testbed::fuzz::Refused<std::invalid_argument, testbed::runner::ScenarioError>("partial",
                                                                                       what, f);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const fs::path root = testbed::fuzz::PrivateWorkspace("partial");
  g_shard_dir = root / "shard";
  g_again_dir = root / "again";
  fs::create_directories(g_shard_dir);
  fs::create_directories(g_again_dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  testbed::fuzz::WriteFile(g_shard_dir / "partial.json", reinterpret_cast<const char*>(data), size);
  Partial partial;
  if (Refused([&] { partial = testbed::runner::ReadPartial(g_shard_dir.string()); }, "read")) {
    return 0;
  }
  if (fs::path(partial.request.file).is_relative()) {
    partial.request.file = (fs::path(TESTBED_SOURCE_DIR) / partial.request.file).string();
  }
  // "*" stands for the study's own fingerprint, which holds the scenario's
  // resolved document (absolute paths, the bundled file's current text): so
  // that the seed reaches the merge wherever the repository is.
  if (partial.fingerprint == "*") {
    testbed::runner::Study planned;
    if (Refused([&] { planned = testbed::runner::PlanStudy(partial.request); }, "plan")) return 0;
    partial.fingerprint = testbed::runner::StudyFingerprint(planned);
  }
  testbed::runner::Study study;
  if (!Refused(
          [&] {
            testbed::runner::MergePartials({partial, partial}, &study);
          },
          "merge twice")) {
    Finding("the same partial given twice was merged");
  }
  std::vector<testbed::runner::TrialResult> results;
  if (Refused([&] { results = testbed::runner::MergePartials({partial}, &study); }, "merge")) {
    return 0;
  }
  // A merged study's partial reads back to the same text.
  const std::string text = testbed::runner::PartialJson(study, partial.shard, partial.results);
  testbed::fuzz::WriteFile(g_again_dir / "partial.json", text);
  Partial again;
  if (Refused([&] { again = testbed::runner::ReadPartial(g_again_dir.string()); }, "read again")) {
    Finding("a merged study's partial does not read back:\n" + text);
  }
  if (testbed::runner::PartialJson(study, again.shard, again.results) != text) {
    Finding("a merged study's partial changed when read again:\n" + text);
  }
  return 0;
}
