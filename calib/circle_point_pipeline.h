#pragma once
// The circle point method of seed 002 as one call, from readings to the
// identified table and its criterion: the base frame from the nests'
// averaged readings (Kabsch on their nominal positions), the circle point
// analysis of the sweeps (calib/circle_point.h), the seed's pair-distance
// criterion (Table 4) for the nominal and the identified model on the fitted
// readings, the hold-out sweeps and the workspace poses, and optionally the
// Monte Carlo σ of each Table 3 row (calib/circle_point_monte_carlo.h).
// Readings and the nominal model in; nothing of a simulated world.

#include <optional>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "calib/circle_point.h"
#include "calib/circle_point_monte_carlo.h"
#include "calib/circle_point_readings.h"

namespace testbed::calib {

struct CirclePointOptions {
  CircleFitOptions fit;
  /// Each base nest's nominal position in the base frame, in the readings'
  /// nest order (at least 3).
  std::vector<Eigen::Vector3d> nest_nominal_B;
  /// The reflector's nominal place in the flange frame (the nominal model's).
  Eigen::Vector3d reflector_nominal_F = Eigen::Vector3d::Zero();
  /// Monte Carlo σ of the table: trials (0: none), the nest readings each
  /// synthetic nest averages, and the tracker's noise.
  int monte_carlo_trials = 0;
  int monte_carlo_nest_readings = 5;
  ReadingNoise noise;
};

/// The criterion on one set of readings, with each model's points at them.
struct CirclePointCriterion {
  DistanceErrors nominal, cp;
  std::vector<Eigen::Vector3d> nominal_M, cp_M;
  double improvement_pct() const {
    return 100.0 * (nominal.average_m - cp.average_m) / cp.average_m;
  }
};

struct CirclePointSummary {
  Eigen::Isometry3d X_MB = Eigen::Isometry3d::Identity();  ///< base frame from the nests
  CirclePointResult result;
  std::vector<TableRow> rows;     ///< Table3Rows of the identified chain
  std::vector<double> row_sigma;  ///< Monte Carlo σ per row (empty without it)
  CirclePointCriterion in_sample;
  std::optional<CirclePointCriterion> validation;  ///< with hold-out sweeps
  std::optional<CirclePointCriterion> workspace;   ///< with workspace poses (≥ 2)
  int ill_conditioned_circles = 0;
};

/// Runs the method on `readings` for the nominal chain. Throws
/// std::invalid_argument when the analysis is impossible (too few nests or
/// readings, collinear points: see AnalyseCirclePoint) and
/// calib::NotConverged when a circle fit does not converge. `rng` draws the
/// Monte Carlo's synthetic readings.
CirclePointSummary CalibrateCirclePoint(const CirclePointReadings& readings,
                                        const models::KinematicChain& nominal,
                                        const CirclePointOptions& options, std::mt19937_64& rng);

}  // namespace testbed::calib
