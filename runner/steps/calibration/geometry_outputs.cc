#include "runner/steps/calibration/geometry_outputs.h"

#include <cstdio>
#include <filesystem>

#include "calib/tracker_readings.h"
#include "runner/report/report.h"
#include "runner/report/series.h"
#include "runner/steps/calibration/model_export.h"
#include "runner/steps/calibration/readings_file.h"

namespace testbed::runner {

void RecordReadings(RunContext& context, const std::string& step, const std::string& set,
                    int joints, const calib::RegisteredEstimate& before,
                    const calib::RegisteredEstimate& after,
                    const std::vector<calib::PoseMeasurement>& readings,
                    const std::vector<calib::PoseMeasurement>* truth) {
  std::vector<std::string> columns = {"reading", "pose", "reflector"};
  for (const std::string& q : NumberedColumns("q", joints, "rad")) columns.push_back(q);
  for (const char* c : {"x_mm", "y_mm", "z_mm", "residual_before_mm", "residual_after_mm"})
    columns.push_back(c);
  if (truth) columns.push_back("error_after_true_mm");
  Series& series = context.AddSeries(step, set + "_readings", columns);
  std::vector<std::string> plotted = {"residual_before_mm", "residual_after_mm"};
  if (truth) plotted.push_back("error_after_true_mm");
  series.Plot({"Residual per " + set + " reading, before and after calibration (mm)", "reading",
               plotted, SeriesPlot::Kind::kScatter, /*log_y=*/true});
  if (!series.enabled()) return;
  Eigen::VectorXd p_before, p_after;
  std::vector<double> row;
  for (size_t i = 0; i < readings.size(); ++i) {
    const calib::PoseMeasurement& m = readings[i];
    before.model.Points(m.q, before.result.pi, &p_before);
    after.model.Points(m.q, after.result.pi, &p_after);
    for (size_t r = 0; r < m.reflectors.size(); ++r) {
      const int k = m.reflectors[r];
      row = {static_cast<double>(series.rows()), static_cast<double>(i), static_cast<double>(k)};
      row.insert(row.end(), m.q.data(), m.q.data() + m.q.size());
      for (int a = 0; a < 3; ++a) row.push_back(1e3 * m.p_T[r][a]);
      row.push_back(1e3 * (p_before.segment<3>(3 * k) - m.p_T[r]).norm());
      row.push_back(1e3 * (p_after.segment<3>(3 * k) - m.p_T[r]).norm());
      if (truth) {
        row.push_back(1e3 *
                      (p_after.segment<3>(3 * k) - (*truth)[i].p_T[static_cast<size_t>(k)]).norm());
      }
      series.Append(row);
    }
  }
}

void SetPositionMetrics(RunContext& context, const std::string& step,
                        const calib::PositionErrorStats& before,
                        const calib::PositionErrorStats& after, double noise_rms_m) {
  auto mm = [](double m) { return 1e3 * m; };
  context.SetMetric(step, "position_mean_before_mm", mm(before.mean));
  context.SetMetric(step, "position_rms_before_mm", mm(before.rms));
  context.SetMetric(step, "position_max_before_mm", mm(before.max));
  context.SetMetric(step, "position_mean_after_mm", mm(after.mean));
  context.SetMetric(step, "position_rms_after_mm", mm(after.rms));
  context.SetMetric(step, "position_max_after_mm", mm(after.max));
  context.SetMetric(step, "tracker_noise_rms_mm", mm(noise_rms_m));
}

std::string WriteTrackerReadingsFile(RunContext& context, const std::string& step,
                                     const std::vector<calib::PoseMeasurement>& readings) {
  return WriteStepReadingsFile(context, step, calib::FormatTrackerReadings(readings));
}

void PublishCalibratedGeometry(RunContext& context, const std::string& step,
                               const std::string& robot, const calib::RegisteredEstimate& after,
                               const Eigen::Isometry3d& X_WS_declared,
                               const Eigen::Isometry3d& X_WB_nominal) {
  models::KinematicChain calibrated = after.model.ToChain(after.result.pi);
  calibrated.set_base(X_WS_declared * calibrated.X_WB());
  context.Publish(step, calibrated);
  ModelExport exported{step, "calibrate_geometry", robot, calibrated, {}};
  exported.chain.set_base(X_WB_nominal.inverse() * calibrated.X_WB());
  ExportCalibratedModel(context, exported);
}

}  // namespace testbed::runner
