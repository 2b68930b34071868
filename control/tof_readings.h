#pragma once
// The time-of-flight samples a head-following controller saw, as a file:
// follow_head writes every new sample of its seven sensors, in the order the
// controller received them, to DIR/readings/<step>.csv. One row per sample:
//
//   # testbed tof readings, format 1
//   received_s,sensor,stamp_s,range_m,status
//   0.004,0,0.0031,0.0612,ok
//
//  - received_s: the control tick that first saw the sample (s, step time);
//  - sensor: 0..6, the platform's sensor order (seed 004 Table 4.1);
//  - stamp_s: when the sample was taken (s, step time);
//  - range_m: the reported range (m); status: ok, no_target or disconnected.
// Numbers are the shortest decimals that read back as the same doubles.

#include <string>
#include <vector>

#include "control/safety_supervisor.h"

namespace testbed::control {

struct TofReadingRow {
  double received_s = 0.0;
  int sensor = 0;
  TofSample sample;
};

std::string FormatTofReadings(const std::vector<TofReadingRow>& rows);

/// Throws std::runtime_error "source:line: what was expected" for a missing
/// column, a number that does not parse, a sensor outside 0..num_sensors−1
/// or an unknown status.
std::vector<TofReadingRow> ParseTofReadings(const std::string& text, const std::string& source,
                                            int num_sensors);

}  // namespace testbed::control
