#pragma once
// Laser tracker readings under known loads as a file: what
// calibrate_compliance's estimator sees, written by a simulated run
// (DIR/readings/<step>.csv) and read back from a user's own measurements
// (`readings: FILE`). The tracker readings format (calib/tracker_readings.h)
// with two columns in front:
//
//   # testbed compliance readings, format 1
//   set,payload,pose,reflector,q1_rad,...,qn_rad,x_m,y_m,z_m
//   identification,1,0,2,0.12,...,0.5,1.2345,-0.2,0.33
//   validation,0,40,0,...
//
//  - set: identification (fitted) or validation (under the held-out
//    payload, never fitted);
//  - payload: which of the step's `payloads` was mounted (0-based; 0 for
//    validation rows), the same on every row of a pose.
// Pose numbers run over the whole file. The load torques are not in the
// file: the estimator computes them from its nominal link masses and the
// payloads the scenario declares.

#include <string>

#include "calib/elastostatic_calibration.h"

namespace testbed::calib {

std::string FormatComplianceReadings(const ComplianceReadings& readings);

/// Throws std::runtime_error "source:line: what was expected" for anything
/// ParseTrackerReadings refuses, an unknown set, a payload outside
/// 0..num_payloads−1 (0 on validation rows), a pose whose rows disagree on
/// set or payload, or a set without readings.
ComplianceReadings ParseComplianceReadings(const std::string& text, const std::string& source,
                                           int num_joints, int num_reflectors, int num_payloads);

}  // namespace testbed::calib
