#pragma once
// `type: calibrate_geometry`: geometric calibration of a robot with the
// virtual laser tracker (seed 001 on the Panda): candidate poses, design of
// experiments (D-optimal, test-pose criterion, random), measurement,
// identification of the irreducible model with Ceres, validation on fresh
// poses, and scoring of every parameter against the injected truth.

#include <optional>
#include <string>
#include <vector>

#include "calib/measurement.h"
#include "runner/scenario/scenario.h"
#include "runner/steps/calibration/reflector_reading.h"
#include "runner/steps/render_settings_parse.h"
#include "runner/steps/step.h"

namespace testbed::runner {

enum class PoseDesign { kDOptimal, kTestPose, kRandom };

struct CalibrateGeometryConfig {
  std::string robot;
  std::string tracker;  ///< name of a laser_tracker sensor
  int reflectors = 1;   ///< how many of the robot's reflector sites are used
  ReflectorReading reflector_reading = ReflectorReading::kAllVisible;
  /// Free parameters: empty = the whole irreducible set.
  std::vector<std::string> parameters;
  int candidates = 1000;
  int max_candidate_draws = 50000;
  int poses = 50;
  PoseDesign design = PoseDesign::kDOptimal;
  bool compare_designs = true;  ///< also identify from random and test-pose designs
  int test_poses = 50;          ///< for the test-pose criterion
  int validation_poses = 100;
  double joint_margin_rad = 0.05;
  double huber_threshold_sigma = 0.0;
  /// Rows of seed 001's result table: table entries (q<j> = joint offset,
  /// a<j>, d<j>) shown as "recovered vs actual".
  std::vector<std::string> seed_table;
  /// A readings file to calibrate from instead of measuring (absolute path;
  /// empty: measure), its readings as read (covariances not yet filled),
  /// and the folds of its cross-validation.
  std::string readings_path;
  std::vector<calib::PoseMeasurement> readings;
  int cross_validation_folds = 5;
  /// Stills of the measurement poses (the step poses the robot without
  /// stepping the physics): `frames` of them spread over every pose.
  std::optional<RenderSettings> render;
};

class CalibrateGeometryStep : public Step {
 public:
  explicit CalibrateGeometryStep(CalibrateGeometryConfig config) : config_(std::move(config)) {}
  void Run(const std::string& name, RunContext& context) const override;
  void CheckModel(const mjModel& model) const override {
    if (config_.render) CheckRenderCamera(*config_.render, model);
  }

 private:
  CalibrateGeometryConfig config_;
};

StepTypeInfo CalibrateGeometryStepType();

}  // namespace testbed::runner
