#pragma once
// The measurement protocol of circle_point_calibration in the simulated
// world (seed 002 Table 2): the target seated in each base nest, then each
// joint rotated alone through its sweep while the tracker reads the target
// on the last link, then the hold-out sweeps and the multi-joint poses
// (identification, workspace). It returns what the estimator will see (the
// readings) and, apart, what only the scoring may: the target's true world
// position at each kept reading.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/circle_point_readings.h"
#include "runner/steps/circle_point_step.h"

namespace testbed::runner {

class RunContext;

struct MeasuredCirclePoint {
  calib::CirclePointReadings readings;
  /// Scoring only: the true world positions of each base nest, of the target
  /// at each kept protocol reading (per sweep) and at each workspace reading.
  std::vector<Eigen::Vector3d> nests_true_W;
  std::vector<std::vector<Eigen::Vector3d>> sweeps_true_W;
  std::vector<Eigen::Vector3d> workspace_true_W;
  /// Protocol readings taken, and those lost per joint (line of sight,
  /// acceptance angle, range: the tracker's counts over the whole step).
  int total = 0;
  std::vector<int> lost_per_joint;
  int blocked = 0, outside_acceptance = 0, out_of_range = 0;
  double simulated_s = 0.0;
  int lost() const;
};

/// Runs the protocol of `config` for step `step` (frames as configured).
/// `target_nominal_F` is the target's nominal place on the flange (for the
/// frames' residuals). Throws std::runtime_error when a nest gives no
/// reading, the hold-out sweeps give fewer than 2 or a pose set fewer than
/// max(10, half) of its readings.
MeasuredCirclePoint MeasureCirclePoint(const CirclePointConfig& config, const std::string& step,
                                       RunContext& context,
                                       const Eigen::Vector3d& target_nominal_F);

}  // namespace testbed::runner
