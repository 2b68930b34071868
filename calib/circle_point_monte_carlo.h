#pragma once
// The uncertainty of a circle-point table by parametric Monte Carlo: the
// identified circle-point model is "measured" again at the recorded joint
// angles with the tracker's noise, and the whole analysis (circles, axes,
// table, base frame from the nests) is re-run. The spread of each Table 3
// row over the trials is its σ (seed 002 reports the spread over its tests;
// this is the part of it due to the tracker alone).

#include <functional>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "calib/circle_point.h"
#include "models/instruments/laser_tracker_datasheet.h"

namespace testbed::calib {

/// One noisy reading of a point given in the measurement (tracker) frame.
using ReadingNoise =
    std::function<Eigen::Vector3d(const Eigen::Vector3d& p_M, std::mt19937_64& rng)>;

/// A reading's noise as the tracker's datasheet gives it: the Cartesian
/// covariance at the point, drawn through its Cholesky factor.
ReadingNoise DatasheetNoise(const models::LaserTrackerOptions& spec);

struct TableMonteCarloOptions {
  int trials = 50;
  /// Each base nest is read this many times and averaged (its noise σ/√n).
  int nest_readings = 5;
  CircleFitOptions fit;
};

/// σ of each row of Table3Rows(result.model.chain), in that order: the sample
/// standard deviation over `options.trials` re-analyses of synthetic readings
/// of `result`'s model at the angles of `sweeps`, with the base frame fitted
/// from the nests `nest_nominal_B` read at X_MB. Throws std::runtime_error if
/// a trial's circle fit does not converge (calib/solver_summary.h).
std::vector<double> TableRowSigmas(const CirclePointResult& result,
                                   const std::vector<JointSweep>& sweeps,
                                   const std::vector<Eigen::Vector3d>& nest_nominal_B,
                                   const Eigen::Isometry3d& X_MB,
                                   const models::KinematicChain& nominal, const ReadingNoise& noise,
                                   const TableMonteCarloOptions& options, std::mt19937_64& rng);

}  // namespace testbed::calib
