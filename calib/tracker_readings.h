#pragma once
// Laser tracker readings as a file: what calibrate_geometry's estimator sees,
// written by a simulated run (DIR/readings/<step>.csv) and read back from a
// user's own measurements (`readings: FILE`). Text, one reading per row:
//
//   # testbed tracker readings, format 1
//   # ... free comment lines (#) ...
//   pose,reflector,q1_rad,...,qn_rad,x_m,y_m,z_m
//   0,0,0.12,...,0.5,1.2345,-0.2,0.33
//
//  - pose: the robot pose the reading was taken at (any integer; the rows of
//    one pose are consecutive and carry the same joint values);
//  - reflector: which of the robot's reflector sites (0-based, the order of
//    the description's reflector_sites);
//  - q<i>_rad: the joint encoder values, chain order;
//  - x_m, y_m, z_m: the point in the tracker's frame (m); x_mm, y_mm, z_mm
//    (mm) are read as well, so the readings series a run writes
//    (series/<step>_identification_readings.csv) can be fed back.
// Columns are found by name; others are ignored. Numbers are written as the
// shortest decimals that read back as the same doubles, so a run's own
// readings give the same estimate when fed back. The covariance of each
// reading is not in the file: it comes from the tracker's datasheet
// (the scenario's laser_tracker sensor).

#include <string>
#include <vector>

#include "calib/measurement.h"
#include "models/instruments/laser_tracker_datasheet.h"

namespace testbed::calib {

/// The file's text for `readings` (q, reflectors, p_T; covariances are not
/// written).
std::string FormatTrackerReadings(const std::vector<PoseMeasurement>& readings);

/// Parses `text` (named `source` in messages) into one PoseMeasurement per
/// pose, in file order, covariances empty. Throws std::runtime_error with
/// "source:line: what was expected" for a missing column, a number that
/// does not parse, a joint count other than `num_joints`, a reflector
/// outside 0..num_reflectors−1, rows of one pose that are not consecutive or
/// disagree on q, a reflector read twice at one pose, or no readings.
std::vector<PoseMeasurement> ParseTrackerReadings(const std::string& text,
                                                  const std::string& source, int num_joints,
                                                  int num_reflectors);

/// The readings with the covariance the estimator assumes: the tracker's
/// datasheet at each measured point (a readings file holds none), as for a
/// measured run.
std::vector<PoseMeasurement> WithDatasheetCovariances(std::vector<PoseMeasurement> readings,
                                                      const models::LaserTrackerOptions& spec);

}  // namespace testbed::calib
