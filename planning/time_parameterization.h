#pragma once
// Time parameterization of a geometric joint path within per-joint velocity
// and acceleration limits, sampled at a fixed period (seed 001: dt = 0.01 s),
// and the seed's numerical differentiation of the samples.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planning/path_postprocessing.h"

namespace testbed::planning {

/// Joint positions sampled every dt_s from rest to rest.
struct SampledTrajectory {
  double dt_s = 0.01;
  std::vector<Eigen::VectorXd> q;

  double duration_s() const { return q.empty() ? 0.0 : dt_s * static_cast<double>(q.size() - 1); }
};

/// dq and ddq of samples by seed 001's numerical differentiation: central
/// differences inside, one-sided at the ends (numpy.gradient), applied to q
/// and then to dq.
void DifferentiateSamples(const std::vector<Eigen::VectorXd>& q, double dt_s,
                          std::vector<Eigen::VectorXd>* dq, std::vector<Eigen::VectorXd>* ddq);

struct TimeParameterizationOptions {
  double dt_s = 0.01;
  /// Arc-length grid of the path parameterization (rad).
  double grid_step_rad = 0.002;
  /// The profile is planned against these fractions of the limits, leaving
  /// room for the discretisation; the samples are then verified against the
  /// full limits (and slowed uniformly if needed).
  double planning_margin = 0.95;

  bool IsValid(std::string* why) const;
};

struct TimeParameterizationResult {
  SampledTrajectory trajectory;
  double max_velocity_ratio = 0.0;      ///< max_i,k |dq_i,k| / dq_max_i of the samples
  double max_acceleration_ratio = 0.0;  ///< max_i,k |ddq_i,k| / ddq_max_i
  int slowdowns = 0;                    ///< uniform time-scalings the verification applied
};

/// Path-velocity profile ṡ(s) on an arc-length grid by forward and backward
/// passes (the bang-bang structure of time-optimal parameterization, Bobrow
/// 1985): with q' = dq/ds and q'' = d²q/ds², the joint velocity is q' ṡ and
/// the acceleration q' s̈ + q'' ṡ², each bounded per joint; at each grid point
/// the largest ṡ² admitting a feasible s̈ is found by bisection. The
/// trajectory starts and ends at rest. Samples every dt_s are then
/// differentiated as the controller does (DifferentiateSamples) and, if any
/// exceeds a limit, the whole trajectory is slowed uniformly and resampled.
TimeParameterizationResult TimeParameterize(const JointPath& path, const Eigen::VectorXd& dq_max,
                                            const Eigen::VectorXd& ddq_max,
                                            const TimeParameterizationOptions& options = {});

}  // namespace testbed::planning
