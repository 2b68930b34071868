// `type: circle_point_calibration` (circle_point_step.h): measure (or read
// the readings file), estimate (calib/circle_point_pipeline.h), score
// against the truth when there is one, report, export and publish.

#include "runner/steps/circle_point_step.h"

#include <chrono>
#include <random>
#include <stdexcept>

#include "calib/circle_point_pipeline.h"
#include "runner/run/run_context.h"
#include "runner/score/circle_point_scores.h"
#include "runner/steps/calibration/candidate_poses.h"
#include "runner/steps/calibration/circle_point_protocol.h"
#include "runner/steps/calibration/circle_point_report.h"
#include "runner/steps/calibration/model_export.h"
#include "runner/steps/calibration/readings_file.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_failure.h"
#include "runner/world/laser_tracker_sensor.h"
#include "sim/laser_tracker.h"

namespace testbed::runner {
namespace {

// The readings per joint sweep, as a failed analysis names them
// ("12/20, 0/20, …" when measured: kept / requested).
std::string ReadingsPerJoint(const CirclePointConfig& c, const calib::CirclePointReadings& r,
                             bool measured) {
  std::string out;
  for (size_t j = 0; j < r.sweeps.size(); ++j) {
    if (j) out += ", ";
    out += std::to_string(r.sweeps[j].p_M.size());
    if (measured && j < c.sweeps.size())
      out.append("/").append(std::to_string(c.runs * c.sweeps[j].points));
  }
  return out;
}

CirclePointArtifact MakeArtifact(const CirclePointConfig& c, const calib::CirclePointReadings& r,
                                 const calib::CirclePointSummary& s,
                                 const Eigen::Vector3d& reflector_nominal_F, bool measured) {
  CirclePointArtifact art;
  art.robot = c.robot;
  art.sweeps = r.sweeps;
  art.result = s.result;
  art.X_MB = s.X_MB;
  art.cp_average_m = s.in_sample.cp.average_m;
  art.cp_max_m = s.in_sample.cp.max_m;
  for (const calib::JointSweep& v : r.validation) {
    art.validation_q.insert(art.validation_q.end(), v.q.begin(), v.q.end());
    art.validation_p_M.insert(art.validation_p_M.end(), v.p_M.begin(), v.p_M.end());
  }
  art.workspace = r.workspace;
  art.identification = r.identification;
  art.nominal_reflector_F = reflector_nominal_F;
  art.measured = measured;
  return art;
}

}  // namespace

void CirclePointStep::CheckModel(const mjModel& model) const {
  if (mj_name2id(&model, mjOBJ_SITE, c_.target_site.c_str()) < 0) {
    const std::string message = "the model has no target site '" + c_.target_site + "'";
    if (c_.target_key) c_.target_key->Fail(message);
    throw std::runtime_error(message);
  }
  for (const std::string& site : c_.nest_sites) {
    if (!c_.readings && mj_name2id(&model, mjOBJ_SITE, site.c_str()) < 0 && c_.nests_key)
      c_.nests_key->Fail("the model has no base nest site '" + site + "'");
  }
  if (c_.render) CheckRenderCamera(*c_.render, model);
}

void CirclePointStep::Run(const std::string& name, RunContext& context) const {
  const models::RobotDescription& d = context.scenario().Robot(c_.robot);
  const TrackerSensor& sensor = FindTrackerSensor(context, c_.tracker);
  // The target's nominal place on the flange, from the nominal model (the
  // circle point model identifies the true one).
  calib::CirclePointOptions options;
  options.reflector_nominal_F =
      NominalCell(context.scenario().world.model_path, context.scenario().world.objects, d, 1,
                  sensor.X_WS_declared, sensor.tracker->options())
          .SiteInFlange(c_.target_site);
  std::optional<MeasuredCirclePoint> measured;
  if (!c_.readings) {
    measured = MeasureCirclePoint(c_, name, context, options.reflector_nominal_F);
    WriteStepReadingsFile(context, name, calib::FormatCirclePointReadings(measured->readings));
  }
  const calib::CirclePointReadings& readings = measured ? measured->readings : *c_.readings;

  // The estimator: readings, encoders, the nominal model and the tracker's
  // datasheet (the Monte Carlo's noise).
  options.fit = c_.fit;
  options.nest_nominal_B = c_.nest_nominal_B;
  options.monte_carlo_trials = c_.monte_carlo_trials;
  options.monte_carlo_nest_readings = c_.nest_readings;
  options.noise = calib::DatasheetNoise(sensor.tracker->options());
  const auto wall0 = std::chrono::steady_clock::now();
  calib::CirclePointSummary summary;
  try {
    summary = calib::CalibrateCirclePoint(readings, d.chain, options,
                                          context.Rng("steps." + name + ".monte_carlo"));
  } catch (const std::invalid_argument& e) {
    throw StepFailure(
        std::string("circle point analysis impossible: ") + e.what() +
        " (readings per joint: " + ReadingsPerJoint(c_, readings, measured.has_value()) + ")");
  }
  const double analysis_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();

  // Scoring against the injected truth, for measured readings only.
  std::optional<score::CirclePointTruthScore> truth;
  if (measured) {
    truth = score::ScoreCirclePoint(context.TruthForScoring(), c_.robot, c_.tracker, d.chain,
                                    c_.nest_nominal_B, c_.fit, *measured, summary);
  }
  ReportCirclePoint(context, name, c_,
                    {readings, summary, d.chain, options.reflector_nominal_F,
                     measured ? &*measured : nullptr, truth ? &*truth : nullptr, analysis_ms});
  if (truth && summary.workspace) {
    context.TruthRecorder().SetMeasuredPoints(WorkspaceTruthKey(name), truth->workspace_true_M);
  }
  // The identified table as a description file, based in the base body's
  // frame (X_MB, measured from the nests). Joint eccentricities
  // (identify_eccentricity) are not a kinematic table and are left out.
  ModelExport exported{name, "circle_point_calibration", c_.robot, summary.result.model.chain, {}};
  exported.chain.set_base(summary.X_MB.inverse() * summary.result.model.chain.X_WB());
  exported.notes.push_back("Joint eccentricities, if identified, are not part of this table.");
  ExportCalibratedModel(context, exported);
  context.Publish(
      name, MakeArtifact(c_, readings, summary, options.reflector_nominal_F, measured.has_value()));
}

StepTypeInfo CirclePointCalibrationStepType() {
  return {"circle_point_calibration",
          "seed 002: joint-by-joint tracker sweeps, circle point DH/Hayati table, pair-distance "
          "criterion",
          CirclePointCalibrationMetrics(),
          &ParseCirclePoint,
          {"", CirclePointCalibrationKeys()}};
}

}  // namespace testbed::runner
