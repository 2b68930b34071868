#pragma once
// `type: calibrate_compliance`: elastostatic calibration (Klimchik et al.,
// the work behind seed 001) of a robot with elastic joints, with the laser
// tracker: D-optimal poses for the geometric parameters and the joint
// compliances together, each pose measured under two or more known
// payloads; the compliances identified with the geometry in one Ceres
// problem (the self-weight deflection is in every reading, so a geometry
// fitted first would absorb part of it), and scored on fresh poses under a
// payload not used in identification against the geometric-only model.

#include <optional>
#include <string>
#include <vector>

#include "runner/scenario/scenario.h"
#include "runner/steps/render_settings_parse.h"
#include "runner/steps/step.h"
#include "calib/elastostatic_calibration.h"
#include "models/dynamics/rigid_body.h"

namespace testbed::runner {

struct CalibrateComplianceConfig {
  std::string robot;
  std::string tracker;  ///< name of a laser_tracker sensor
  int reflectors = 3;
  int candidates = 500;
  int max_candidate_draws = 50000;
  int poses = 30;  ///< each measured under every payload
  int validation_poses = 50;
  double joint_margin_rad = 0.05;
  /// The known loads mounted for identification (mass 0: the bare flange).
  std::vector<models::Payload> payloads;
  /// The load of the validation poses, never used in identification.
  models::Payload validation_payload;
  /// Stills of the measurement poses (the step poses the robot without
  /// stepping the physics): `frames` of them spread over every pose.
  std::optional<RenderSettings> render;
  /// `readings: FILE`: the readings, read at load; nothing is designed or
  /// measured, and nothing is scored against a truth.
  std::string readings_path;
  std::optional<calib::ComplianceReadings> readings;
};

class CalibrateComplianceStep : public Step {
 public:
  explicit CalibrateComplianceStep(CalibrateComplianceConfig config) : config_(std::move(config)) {}
  void Run(const std::string& name, RunContext& context) const override;
  void CheckModel(const mjModel& model) const override {
    if (config_.render) CheckRenderCamera(*config_.render, model);
  }

 private:
  CalibrateComplianceConfig config_;
};

StepTypeInfo CalibrateComplianceStepType();

}  // namespace testbed::runner
