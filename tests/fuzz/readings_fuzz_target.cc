// libFuzzer target over the tracker readings parser (calib/tracker_readings.h,
// what `calibrate_geometry`'s `readings: FILE` reads): text in, readings or
// one std::runtime_error out. Anything else is a finding: a crash, a
// sanitizer report, an exception of another type, a message without the
// "input.csv:<line>:" location the CLI prints, or readings whose formatted
// text does not parse back to the same bytes (FormatTrackerReadings writes
// the shortest decimals that read back exactly).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/tracker_readings.h"

namespace {

// The bundled Panda readings' shape: seven joints, up to three reflectors.
constexpr int kJoints = 7;
constexpr int kReflectors = 3;
const char* const kSource = "input.csv";

[[noreturn]] void Finding(const std::string& what) {
  std::fprintf(stderr, "readings fuzzer: %s\n", what.c_str());
  std::abort();
}

// Parses `text`: true with `*out` set, false after a located error.
bool Parse(const std::string& text, std::vector<testbed::calib::PoseMeasurement>* out) {
  try {
    *out = testbed::calib::ParseTrackerReadings(text, kSource, kJoints, kReflectors);
    return true;
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    const std::string prefix = std::string(kSource) + ":";
    if (message.rfind(prefix, 0) != 0) Finding("an error without its file: " + message);
    return false;
  } catch (const std::exception& e) {
    Finding(std::string("an exception other than a located error: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) { return 0; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<testbed::calib::PoseMeasurement> readings;
  if (!Parse(text, &readings)) return 0;
  // Readings that parsed format to a file that parses to the same text.
  const std::string formatted = testbed::calib::FormatTrackerReadings(readings);
  std::vector<testbed::calib::PoseMeasurement> again;
  if (!Parse(formatted, &again)) Finding("formatted readings do not parse:\n" + formatted);
  if (testbed::calib::FormatTrackerReadings(again) != formatted) {
    Finding("formatted readings changed when read again:\n" + formatted);
  }
  return 0;
}
