#include "runner/steps/calibration/geometry_from_readings.h"

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <stdexcept>

#include "calib/tracker_readings.h"
#include "calib/identification.h"
#include "calib/registered_identification.h"
#include "runner/report/report.h"
#include "runner/steps/calibration/geometry_outputs.h"
#include "runner/steps/calibration/readings_file.h"
#include "runner/world/laser_tracker_sensor.h"

namespace testbed::runner {
namespace {

std::string Fixed(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", v);
  return text;
}

}  // namespace

GeometryPriors MakeGeometryPriors(const models::RobotDescription& robot, const NominalCell& cell,
                                  const std::vector<std::string>& parameters, int reflectors,
                                  const Eigen::Isometry3d& X_WS_declared) {
  std::vector<std::string> free = parameters;
  if (free.empty()) {
    for (const calib::ModelParameter& p : calib::IrreducibleParameters(robot.chain, reflectors)) {
      free.push_back(p.name);
    }
  }
  const Eigen::Isometry3d X_TB_declared = X_WS_declared.inverse() * cell.X_WB();
  calib::GeometricModel full(robot.chain, cell.reflectors_F(), free, X_TB_declared);
  std::vector<std::string> registration;
  for (const calib::ModelParameter& p : full.parameters()) {
    if (p.group == calib::ModelParameter::Group::kBase ||
        p.group == calib::ModelParameter::Group::kReflector) {
      registration.push_back(p.name);
    }
  }
  calib::GeometricModel nominal(robot.chain, cell.reflectors_F(), registration, X_TB_declared);
  return {std::move(full), std::move(nominal)};
}

void CalibrateGeometryFromReadings(const CalibrateGeometryConfig& c, const std::string& step,
                                   RunContext& context) {
  const models::RobotDescription& description = context.scenario().Robot(c.robot);
  const TrackerSensor& sensor = FindTrackerSensor(context, c.tracker);
  const sim::LaserTrackerOptions& spec = sensor.tracker->options();  // the datasheet only
  const std::vector<calib::PoseMeasurement> readings =
      calib::WithDatasheetCovariances(c.readings, spec);
  const NominalCell cell(context.scenario().world.model_path, context.scenario().world.objects,
                         description, c.reflectors, sensor.X_WS_declared, spec);
  const GeometryPriors priors =
      MakeGeometryPriors(description, cell, c.parameters, c.reflectors, sensor.X_WS_declared);
  calib::IdentificationOptions options;
  options.huber_threshold_sigma = c.huber_threshold_sigma;
  context.report_progress(0.0);
  const calib::RegisteredEstimate after =
      calib::IdentifyRegistered(priors.full, readings, options, "identification (readings file)");
  const calib::RegisteredEstimate before = calib::IdentifyRegistered(
      priors.registration, readings, options, "registration of the nominal model");
  context.report_progress(0.2);
  const calib::PositionErrorStats cv_after =
      calib::CrossValidatedPositionErrors(priors.full, readings, options, c.cross_validation_folds);
  const calib::PositionErrorStats cv_before = calib::CrossValidatedPositionErrors(
      priors.registration, readings, options, c.cross_validation_folds);
  context.report_progress(0.9);
  RecordReadings(context, step, "identification", description.num_joints(), before, after, readings,
                 nullptr);

  const Eigen::VectorXd sigma = after.result.covariance.diagonal().cwiseSqrt();
  Table params{"Parameters of " + description.name + " from " +
                   std::filesystem::path(c.readings_path).filename().string() + " (" +
                   std::to_string(priors.full.num_parameters()) + " irreducible; mm and mrad)",
               {"parameter", "estimated", "sigma"},
               {}};
  for (int i = 0; i < priors.full.num_parameters(); ++i) {
    params.rows.push_back({priors.full.parameters()[static_cast<size_t>(i)].name,
                           Fixed(1e3 * after.result.pi[i]), Fixed(1e3 * sigma[i])});
  }
  context.AddTable(params);

  auto mm = [](double m) { return 1e3 * m; };
  SetPositionMetrics(context, step, cv_before, cv_after, calib::ReadingNoiseRms(readings));
  context.SetMetric(step, "position_rms_after_predicted_mm",
                    mm(calib::PredictedPositionRms(after.model, after.result.pi,
                                                   after.result.covariance, readings)));
  context.SetMetric(step, "condition_number",
                    calib::ScaledConditionNumber(after.model, readings, after.result.pi));
  context.SetMetric(step, "parameters", priors.full.num_parameters());
  context.SetMetric(step, "measurements", static_cast<double>(readings.size()));
  context.SetMetric(step, "readings_per_pose", calib::ReadingsPerPose(readings));
  context.SetMetric(step, "cross_validation_folds", c.cross_validation_folds);
  PublishCalibratedGeometry(context, step, c.robot, after, sensor.X_WS_declared, cell.X_WB());
}

}  // namespace testbed::runner
