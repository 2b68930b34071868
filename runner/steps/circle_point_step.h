#pragma once
// Seed 002 on the simulated KUKA KR5 sixx R650:
// `type: circle_point_calibration` runs the measurement protocol of Table 2
// (each joint rotated alone from its start to its end angle in the given
// number of points, the others held, a laser tracker reading the active
// target on the last link; the base frame from three nests), the circle
// point analysis (calib/circle_point.h: Table 3) and the accuracy criterion
// (Table 4), also on hold-out readings (`validation_sweeps`) that are never
// fitted; optionally a parametric Monte Carlo of the table's σ; and the
// scores where the model is used: fresh multi-joint workspace poses
// (`workspace_validation`), against the readings and the noise-free truth.
// `type: identify_eccentricity` identifies the eccentricity parameters the
// readings can see by Levenberg–Marquardt on eq. 18 (calib/eccentricity.h:
// Tables 5–7) and scores them on the same workspace poses.
// Only the scoring blocks read the injected truth.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/circle_point.h"
#include "runner/steps/step.h"

namespace testbed::runner {

/// Tracker readings at multi-joint poses (encoder angles, tracker frame M).
struct PoseReadings {
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> p_M;
  int requested = 0;  ///< poses visited (lost readings are not stored)
};

/// What circle_point_calibration publishes under its step name.
struct CirclePointArtifact {
  std::string robot;
  std::vector<calib::JointSweep> sweeps;  ///< tracker frame M
  calib::CirclePointResult result;
  Eigen::Isometry3d X_MB = Eigen::Isometry3d::Identity();  ///< base frame from the nests
  double cp_average_m = 0.0;  ///< circle-point distance error (Table 4)
  double cp_max_m = 0.0;
  /// Hold-out readings (`validation_sweeps`), never used for fitting: the
  /// seed's criterion on them compares tests with different samples fairly.
  std::vector<Eigen::VectorXd> validation_q;
  std::vector<Eigen::Vector3d> validation_p_M;
  /// `workspace_validation`: fresh multi-joint poses, never fitted; their
  /// true positions are in the run's Truth under WorkspaceTruthKey(step).
  PoseReadings workspace;
  /// `identification_poses`: multi-joint poses for identify_eccentricity,
  /// which single-joint sweeps leave unobservable.
  PoseReadings identification;
  /// The nominal reflector in the flange frame (the nominal model's target).
  Eigen::Vector3d nominal_reflector_F = Eigen::Vector3d::Zero();
};

/// The Truth key of a circle_point_calibration step's workspace positions.
inline std::string WorkspaceTruthKey(const std::string& step) { return step + ".workspace"; }

StepTypeInfo CirclePointCalibrationStepType();
StepTypeInfo IdentifyEccentricityStepType();

}  // namespace testbed::runner
