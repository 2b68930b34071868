#include "runner/steps/calibration/circle_point_report.h"

#include <cmath>
#include <cstdio>

#include "runner/run/run_context.h"
#include "runner/steps/calibration/circle_point_series.h"
#include "runner/steps/calibration/seed_002_tables.h"

namespace testbed::runner {
namespace {

std::string F(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

void RecordSeries(RunContext& context, const std::string& step, const CirclePointOutcome& o) {
  const calib::CirclePointSummary& s = o.summary;
  RecordCirclePointReadings(context, step, "readings", "reading", o.readings.sweeps,
                            s.in_sample.nominal_M, s.in_sample.cp_M);
  std::vector<Eigen::Vector3d> all_p;
  for (const calib::JointSweep& sweep : o.readings.sweeps)
    all_p.insert(all_p.end(), sweep.p_M.begin(), sweep.p_M.end());
  RecordPairErrorHistogram(context, step, all_p, s.in_sample.nominal_M, s.in_sample.cp_M);
  if (s.validation) {
    RecordCirclePointReadings(context, step, "validation_readings", "hold-out reading",
                              o.readings.validation, s.validation->nominal_M, s.validation->cp_M);
  }
}

void PrintSummary(const std::string& step, const CirclePointOutcome& o) {
  const calib::CirclePointSummary& s = o.summary;
  int points = 0;
  for (const calib::JointSweep& sweep : o.readings.sweeps)
    points += static_cast<int>(sweep.q.size());
  if (o.measured) {
    const MeasuredCirclePoint& m = *o.measured;
    std::printf(
        "\n[%s] circle point method, %d/%d readings (%d lost: blocked %d, outside acceptance %d, "
        "out of range %d), %.1f s simulated, analysis %.1f ms\n",
        step.c_str(), m.total - m.lost(), m.total, m.lost(), m.blocked, m.outside_acceptance,
        m.out_of_range, m.simulated_s, o.analysis_ms);
    std::printf("lost readings per joint sweep:");
    for (const int lost : m.lost_per_joint) std::printf(" %d", lost);
    std::printf("\n");
  } else {
    std::printf("\n[%s] circle point method, %d readings from a file, analysis %.1f ms\n",
                step.c_str(), points, o.analysis_ms);
  }
  std::printf("%s", s.result.FullReport().c_str());
  const Eigen::Vector3d r = 1e3 * s.result.reflector_F, r0 = 1e3 * o.reflector_nominal_F;
  std::printf("reflector in flange frame: (%.4f, %.4f, %.4f) mm (nominal %.4f, %.4f, %.4f)\n",
              r.x(), r.y(), r.z(), r0.x(), r0.y(), r0.z());
}

// Table 3 layout, as data (report.json) and text (printed once per run),
// with the dh_* metrics.
void ReportTable3(RunContext& context, const std::string& step, const CirclePointConfig& c,
                  const CirclePointOutcome& o) {
  const calib::CirclePointSummary& s = o.summary;
  const score::CirclePointTruthScore* truth = o.truth;
  const bool mc = !s.row_sigma.empty();
  const std::vector<calib::TableRow> nominal_rows = calib::Table3Rows(o.nominal);
  Table table{"Table 3 layout. Circle point kinematic parameters (mm, deg)",
              {"parameter", "nominal", "seed avg"},
              {}};
  if (truth) {
    for (const char* column : {"injected", "protocol limit"}) table.columns.push_back(column);
  }
  table.columns.push_back("this test");
  if (truth) table.columns.push_back("error");
  table.columns.push_back("seed sigma 2-6");
  if (mc) {
    table.columns.push_back("MC sigma");
    if (truth) {
      table.columns.push_back("|error|/sigma");
      table.columns.push_back("|this - limit|/sigma");
    }
  }
  if (c.seed_test > 0) table.columns.push_back("seed test " + std::to_string(c.seed_test));
  double max_mm = 0.0, max_deg = 0.0, max_z = 0.0, max_noise_z = 0.0;
  for (size_t k = 0; k < s.rows.size(); ++k) {
    const calib::TableRow& row_k = s.rows[k];
    const SeedTable3Row* seed = FindSeedTable3Row(row_k.name.c_str());
    const std::string metric_suffix = row_k.name + "_" + row_k.unit;
    std::vector<std::string> row = {row_k.name, F("%.4f", nominal_rows[k].value),
                                    seed ? F("%.4f", seed->avg) : ""};
    double err = 0.0;
    if (truth) {
      row.push_back(F("%.4f", truth->injected_rows[k].value));
      row.push_back(F("%.4f", truth->limit_rows[k].value));
      err = row_k.value - truth->injected_rows[k].value;
    }
    row.push_back(F("%.4f", row_k.value));
    if (truth) row.push_back(F("%.4f", err));
    row.push_back(seed ? F("%.4f", seed->sigma) : "");
    if (mc) {
      const double sigma = s.row_sigma[k];
      row.push_back(F("%.4f", sigma));
      if (truth) {
        const double z = sigma > 0 ? std::abs(err) / sigma : 0.0;
        max_z = std::max(max_z, z);
        row.push_back(F("%.2f", z));
        const double noise_z =
            sigma > 0 ? std::abs(row_k.value - truth->limit_rows[k].value) / sigma : 0.0;
        max_noise_z = std::max(max_noise_z, noise_z);
        row.push_back(F("%.2f", noise_z));
      }
      context.SetMetric(step, "dh_sigma_" + metric_suffix, sigma);
    }
    if (c.seed_test > 0) row.push_back(seed ? F("%.4f", seed->tests[c.seed_test - 1]) : "");
    table.rows.push_back(std::move(row));
    if (!truth) continue;
    context.SetMetric(step, "dh_error_" + metric_suffix, err);
    context.SetMetric(step, "dh_absorbed_" + metric_suffix,
                      truth->limit_rows[k].value - truth->injected_rows[k].value);
    if (row_k.unit == "mm")
      max_mm = std::max(max_mm, std::abs(err));
    else
      max_deg = std::max(max_deg, std::abs(err));
  }
  context.AddTable(std::move(table));
  if (!truth) return;
  context.SetMetric(step, "dh_max_abs_error_mm", max_mm);
  context.SetMetric(step, "dh_max_abs_error_deg", max_deg);
  if (mc) {
    context.SetMetric(step, "dh_max_error_over_sigma", max_z);
    context.SetMetric(step, "dh_max_noise_error_over_sigma", max_noise_z);
  }
}

// Table 4 layout: the criterion in-sample (the fitted readings), on the
// hold-out sweeps and at fresh workspace poses, with their metrics.
void ReportTable4(RunContext& context, const std::string& step, const CirclePointConfig& c,
                  const CirclePointOutcome& o) {
  const calib::CirclePointSummary& s = o.summary;
  Table table{
      "Table 4 layout. Pair distance error, nominal vs circle point parameters (mm)",
      {"readings", "pairs", "nominal avg", "nominal max", "CP avg", "CP max", "improvement %"},
      {}};
  auto add = [&table](const std::string& label, const calib::CirclePointCriterion& e) {
    table.rows.push_back({label, std::to_string(e.cp.pairs), F("%.4f", e.nominal.average_m * 1e3),
                          F("%.4f", e.nominal.max_m * 1e3), F("%.4f", e.cp.average_m * 1e3),
                          F("%.4f", e.cp.max_m * 1e3), F("%.2f", e.improvement_pct())});
  };
  add("in-sample (fitted)", s.in_sample);
  if (s.validation) add("hold-out sweeps", *s.validation);
  if (s.workspace) {
    const calib::PosePoints& ws = o.readings.workspace;
    static const std::vector<Eigen::Vector3d> kNoTruth;
    RecordWorkspacePoses(context, step, ws.q, ws.p_M,
                         o.truth ? o.truth->workspace_true_M : kNoTruth, s.workspace->nominal_M,
                         s.workspace->cp_M);
    add("workspace poses", *s.workspace);
    context.SetMetric(step, "workspace_points", static_cast<double>(ws.q.size()));
    if (o.truth) {
      score::RecordWorkspaceScore(context, step, "", *o.truth->workspace_cp);
      score::RecordWorkspaceScore(context, step, "_nominal", *o.truth->workspace_nominal);
    } else {
      score::RecordWorkspacePairErrors(context, step, "", s.workspace->cp);
      score::RecordWorkspacePairErrors(context, step, "_nominal", s.workspace->nominal);
    }
  }
  if (c.seed_test > 0) {
    const double* seed = SeedTable4(c.seed_test);
    table.rows.push_back({"seed test " + std::to_string(c.seed_test), "", F("%.4f", seed[0]),
                          F("%.4f", seed[1]), F("%.4f", seed[2]), F("%.4f", seed[3]),
                          F("%.2f", seed[4])});
  }
  context.AddTable(std::move(table));
  context.SetMetric(step, "distance_error_avg_nominal_mm", s.in_sample.nominal.average_m * 1e3);
  context.SetMetric(step, "distance_error_max_nominal_mm", s.in_sample.nominal.max_m * 1e3);
  context.SetMetric(step, "distance_error_avg_cp_mm", s.in_sample.cp.average_m * 1e3);
  context.SetMetric(step, "distance_error_max_cp_mm", s.in_sample.cp.max_m * 1e3);
  context.SetMetric(step, "improvement_pct", s.in_sample.improvement_pct());
  if (s.validation) {
    size_t points = 0;
    for (const calib::JointSweep& sweep : o.readings.validation) points += sweep.p_M.size();
    context.SetMetric(step, "validation_points", static_cast<double>(points));
    context.SetMetric(step, "validation_distance_error_avg_nominal_mm",
                      s.validation->nominal.average_m * 1e3);
    context.SetMetric(step, "validation_distance_error_avg_cp_mm",
                      s.validation->cp.average_m * 1e3);
    context.SetMetric(step, "validation_distance_error_max_cp_mm", s.validation->cp.max_m * 1e3);
  }
}

}  // namespace

void ReportCirclePoint(RunContext& context, const std::string& step,
                       const CirclePointConfig& config, const CirclePointOutcome& o) {
  RecordSeries(context, step, o);
  if (context.verbose()) PrintSummary(step, o);
  ReportTable3(context, step, config, o);
  ReportTable4(context, step, config, o);
  std::fflush(stdout);
  int points = 0;
  for (const calib::JointSweep& sweep : o.readings.sweeps)
    points += static_cast<int>(sweep.q.size());
  context.SetMetric(step, "points", points);
  context.SetMetric(step, "ill_conditioned_circles", o.summary.ill_conditioned_circles);
  if (config.identification || !o.readings.identification.q.empty()) {
    context.SetMetric(step, "identification_points",
                      static_cast<double>(o.readings.identification.q.size()));
  }
  if (o.measured) {
    context.SetMetric(step, "lost_readings", o.measured->lost());
    context.SetMetric(step, "simulated_time_s", o.measured->simulated_s);
  }
}

}  // namespace testbed::runner
