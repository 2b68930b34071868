// libFuzzer target over every readings parser: tracker readings
// (calib/tracker_readings.h, calibrate_geometry's `readings: FILE`), circle
// point readings (calib/circle_point_readings.h), readings under known
// payloads (calib/compliance_readings.h) and ToF samples
// (control/tof_readings.h). Each parser gets the same text and must return
// readings or throw one std::runtime_error. Anything else is a finding: a
// crash, a sanitizer report, an exception of another type, a message without
// the "input.csv:<line>:" location the CLI prints, or readings whose
// formatted text does not parse back to the same bytes (every format writes
// the shortest decimals that read back exactly).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/circle_point_readings.h"
#include "calib/compliance_readings.h"
#include "calib/tracker_readings.h"
#include "control/tof_readings.h"

namespace {

const char* const kSource = "input.csv";

[[noreturn]] void Finding(const std::string& what) {
  std::fprintf(stderr, "readings fuzzer: %s\n", what.c_str());
  std::abort();
}

// Parses `text` with `parse`: true with `*out` set, false after a located
// error.
template <class Readings, class ParseFn>
bool Parse(const std::string& text, const ParseFn& parse, Readings* out) {
  try {
    *out = parse(text);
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

// Readings that parsed format to a file that parses to the same text.
template <class Readings, class ParseFn, class FormatFn>
void RoundTrip(const std::string& text, const ParseFn& parse, const FormatFn& format,
               const char* what) {
  Readings readings;
  if (!Parse(text, parse, &readings)) return;
  const std::string formatted = format(readings);
  Readings again;
  if (!Parse(formatted, parse, &again)) {
    Finding(std::string(what) + ": formatted readings do not parse:\n" + formatted);
  }
  if (format(again) != formatted) {
    Finding(std::string(what) + ": formatted readings changed when read again:\n" + formatted);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) { return 0; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  namespace calib = testbed::calib;
  namespace control = testbed::control;
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The bundled files' shapes: the Panda (7 joints, 3 reflectors, 2
  // payloads), the KR5 (6 joints, 3 base nests), the YuMi's 7 ToF sensors.
  RoundTrip<std::vector<calib::PoseMeasurement>>(
      text, [](const std::string& t) { return calib::ParseTrackerReadings(t, kSource, 7, 3); },
      calib::FormatTrackerReadings, "tracker readings");
  RoundTrip<calib::CirclePointReadings>(
      text, [](const std::string& t) { return calib::ParseCirclePointReadings(t, kSource, 6, 3); },
      calib::FormatCirclePointReadings, "circle point readings");
  RoundTrip<calib::ComplianceReadings>(
      text,
      [](const std::string& t) { return calib::ParseComplianceReadings(t, kSource, 7, 3, 2); },
      calib::FormatComplianceReadings, "compliance readings");
  RoundTrip<std::vector<control::TofReadingRow>>(
      text, [](const std::string& t) { return control::ParseTofReadings(t, kSource, 7); },
      control::FormatTofReadings, "tof readings");
  return 0;
}
