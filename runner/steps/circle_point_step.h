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

// With `readings: FILE` nothing is measured: the readings come from the file
// (calib/circle_point_readings.h) and nothing is scored against a truth.
//
// Parsing: circle_point_parse.cc; measuring: calibration/circle_point_protocol.h;
// the estimator: calib/circle_point_pipeline.h; reporting and truth scores:
// calibration/circle_point_report.h.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/circle_point.h"
#include "calib/circle_point_readings.h"
#include "runner/scenario/yaml_reader.h"
#include "runner/steps/calibration/pose_tour.h"
#include "runner/steps/render_settings_parse.h"
#include "runner/steps/step.h"

namespace testbed::runner {

/// One joint's sweep of the protocol (seed 002 Table 2).
struct SweepSpec {
  int joint = 0;  // 0-based
  double start_rad = 0.0, end_rad = 0.0;
  int points = 0;
  Eigen::VectorXd hold_rad;  // the pose of the other joints
};

struct CirclePointConfig {
  std::string robot, tracker, target_site;
  std::vector<SweepSpec> sweeps;
  std::vector<SweepSpec> validation_sweeps;  // hold-out readings, one run
  double speed_fraction = 0.03;
  double transfer_speed_fraction = 0.2;
  double settle_s = 0.3;
  std::vector<std::string> nest_sites;
  std::vector<Eigen::Vector3d> nest_nominal_B;
  int nest_readings = 5;
  calib::CircleFitOptions fit;
  int monte_carlo_trials = 0;
  int runs = 1;       // repetitions of each sweep (Table 2's measured points are 2 runs)
  int seed_test = 0;  // which of the seed's Table 3/4 columns to print beside ours
  std::optional<PoseSetSpec> workspace;       // fresh poses for scoring, never fitted
  std::optional<PoseSetSpec> identification;  // extra poses for identify_eccentricity
  // Where the sites were named, for CheckModel.
  std::optional<YamlValue> target_key, nests_key;
  std::optional<RenderSettings> render;  // frames at its fps while the robot moves
  /// `readings: FILE`: the readings, read at load; nothing is measured.
  std::string readings_path;
  std::optional<calib::CirclePointReadings> readings;
};

class CirclePointStep : public Step {
 public:
  explicit CirclePointStep(CirclePointConfig config) : c_(std::move(config)) {}
  void Run(const std::string& name, RunContext& context) const override;
  void CheckModel(const mjModel& model) const override;

 private:
  CirclePointConfig c_;
};

std::unique_ptr<Step> ParseCirclePoint(MapReader& r, const Scenario& scenario);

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
  /// true positions are in the run's Truth under WorkspaceTruthKey(step)
  /// when the readings were measured.
  calib::PosePoints workspace;
  /// `identification_poses`: multi-joint poses for identify_eccentricity,
  /// which single-joint sweeps leave unobservable.
  calib::PosePoints identification;
  /// The nominal reflector in the flange frame (the nominal model's target).
  Eigen::Vector3d nominal_reflector_F = Eigen::Vector3d::Zero();
  /// False for readings from a file: no truth to score against.
  bool measured = true;
};
/// The Truth key of a circle_point_calibration step's workspace positions.
inline std::string WorkspaceTruthKey(const std::string& step) { return step + ".workspace"; }

StepTypeInfo CirclePointCalibrationStepType();
StepTypeInfo IdentifyEccentricityStepType();

}  // namespace testbed::runner
