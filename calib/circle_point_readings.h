#pragma once
// What the circle point method's estimators see, as data and as a file:
// the base nests' readings, the joint-by-joint sweeps, the hold-out sweeps
// and the multi-joint poses (identification, workspace), each reading a
// point in the tracker frame M with the joint encoder values. A simulated
// circle_point_calibration writes them (DIR/readings/<step>.csv) and
// `readings: FILE` reads a user's own. One reading per row:
//
//   # testbed circle point readings, format 1
//   set,index,q1_rad,...,qn_rad,x_m,y_m,z_m
//   nest,0,,...,,1.2345,-0.2,0.33
//   sweep,1,0.12,...,0.5,1.2345,-0.2,0.33
//
//  - set: nest (the target seated in a base nest; index: which nest,
//    0-based, the scenario's base_nests order; no joint values), sweep (the
//    protocol; index: the swept joint, 1-based), validation (hold-out
//    sweeps, never fitted; index: the joint), identification or workspace
//    (multi-joint poses; index: the pose);
//  - q<i>_rad: the joint encoder values (chain order);
//  - x_m, y_m, z_m: the point in the tracker frame (m).
// Sweep and validation rows come joint by joint in joint order (a joint's
// rows consecutive, its runs one after the other). Columns are found by
// name; others are ignored; '#' lines are comments. Numbers are the
// shortest decimals that read back as the same doubles, so a run's own
// readings give the same estimate when fed back.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/circle_point.h"

namespace testbed::calib {

/// Readings at multi-joint poses, one per pose (lost readings not stored).
struct PosePoints {
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> p_M;
};

struct CirclePointReadings {
  /// Per base nest (base_nests order), each of its readings.
  std::vector<std::vector<Eigen::Vector3d>> nests;
  /// The protocol: one sweep per joint, in joint order.
  std::vector<JointSweep> sweeps;
  /// Hold-out sweeps, in joint order (empty when none were taken).
  std::vector<JointSweep> validation;
  PosePoints identification;  ///< extra poses for identify_eccentricity
  PosePoints workspace;       ///< fresh poses for scoring, never fitted
};

/// The file's text for `readings`.
std::string FormatCirclePointReadings(const CirclePointReadings& readings);

/// Parses `text` (named `source` in messages). Throws std::runtime_error
/// with "source:line: what was expected" for a missing column, an unknown
/// set, a number that does not parse, an index out of range (nests
/// 0..num_nests−1, joints 1..num_joints), joint values on a nest row or
/// missing on another, a set's sweep rows out of joint order (so a joint's
/// rows are consecutive), multi-joint poses out of order, a nest without a
/// reading, or a protocol joint without a sweep. Hold-out joints without a
/// reading are empty sweeps.
CirclePointReadings ParseCirclePointReadings(const std::string& text, const std::string& source,
                                             int num_joints, int num_nests);

}  // namespace testbed::calib
