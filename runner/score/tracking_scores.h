#pragma once
// Scores of a tracking run from its sampled error and motion traces (one
// sample per control tick of period h): how late the follower is, how much
// of its error is fast (jabs, oscillation), how hard it accelerates and how
// often it swings. Pure functions of the traces, so each is tested on
// signals whose answer is known.

#include <vector>

#include <Eigen/Core>

namespace testbed::runner::score {

/// The shift τ = s·h, s ∈ [0, max_lag_s / h] (and at most half the samples),
/// that minimises the mean squared distance between target[i] and
/// actual[i + s]: the time by which `actual` follows `target`.
double EstimateLag(const std::vector<Eigen::Vector3d>& target,
                   const std::vector<Eigen::Vector3d>& actual, double h, double max_lag_s);

/// The fast part of an error trace: each sample minus the centred moving
/// average over ±half_window_s, over the samples that have a full window.
struct FastErrorStats {
  double max_position = 0.0;     ///< largest fast position error (a "jab")
  double rms_position = 0.0;     ///< RMS of the fast position error
  double rms_orientation = 0.0;  ///< RMS of the fast rotation-vector error
};
FastErrorStats FastErrors(const std::vector<Eigen::Vector3d>& e_position,
                          const std::vector<Eigen::Vector3d>& e_rotation, double h,
                          double half_window_s);

/// Largest |v[i] − v[i − k]| / (k·h) with k = round(difference_s / h) ≥ 1:
/// the peak acceleration of a velocity trace, differenced over difference_s
/// so that single-tick noise does not dominate.
double PeakAcceleration(const std::vector<Eigen::Vector3d>& velocity, double h,
                        double difference_s);

/// Sign changes of x with hysteresis ±band: a noise-proof count of swings.
int Reversals(const std::vector<double>& x, double band);

}  // namespace testbed::runner::score
