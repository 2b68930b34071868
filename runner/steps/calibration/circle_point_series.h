#pragma once
// The series of a circle_point_calibration step: every tracker reading with
// its joint angles and its position residual against the nominal and the
// circle point model (the fitted readings and the hold-out ones), each
// workspace pose with both models' error against the reading and the truth,
// and the histogram of the seed-002 pair distance errors (Table 4's
// criterion) under both models.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/circle_point.h"

namespace testbed::runner {

class RunContext;

/// Series `<step>_<what>`: reading, joint (the swept one, 1-based), q<i>_rad,
/// x/y/z_mm (tracker frame), residual_nominal_mm, residual_cp_mm.
/// `nominal_M` and `cp_M` are the models' points at the readings, in order;
/// `label` names a row in the plot's title ("reading", "hold-out reading").
void RecordCirclePointReadings(RunContext& context, const std::string& step,
                               const std::string& what, const std::string& label,
                               const std::vector<calib::JointSweep>& sweeps,
                               const std::vector<Eigen::Vector3d>& nominal_M,
                               const std::vector<Eigen::Vector3d>& cp_M);

/// Series `<step>_workspace`, one row per workspace pose the tracker saw:
/// pose, q<i>_rad, x/y/z_mm (the reading), residual_nominal_mm and
/// residual_cp_mm (model vs the reading), error_nominal_mm and error_cp_mm
/// (model vs `true_M`, the target's true position: scoring only; absent when
/// `true_M` is empty, readings from a file). All lists index the same poses.
void RecordWorkspacePoses(RunContext& context, const std::string& step,
                          const std::vector<Eigen::VectorXd>& q,
                          const std::vector<Eigen::Vector3d>& measured,
                          const std::vector<Eigen::Vector3d>& true_M,
                          const std::vector<Eigen::Vector3d>& nominal_M,
                          const std::vector<Eigen::Vector3d>& cp_M);

/// Series `<step>_pair_errors`: over every pair i < j of `measured`,
/// | |p_i − p_j| − |m_i − m_j| | counted in bins ten per decade from 1 µm
/// (bin_low_mm, bin_high_mm, pairs_nominal, pairs_cp; the first bin also
/// holds everything below 1 µm).
void RecordPairErrorHistogram(RunContext& context, const std::string& step,
                              const std::vector<Eigen::Vector3d>& measured,
                              const std::vector<Eigen::Vector3d>& nominal_M,
                              const std::vector<Eigen::Vector3d>& cp_M);

}  // namespace testbed::runner
