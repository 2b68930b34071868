// The series of plan_joint_path, circle_point_calibration's hold-out and
// workspace poses and identify_eccentricity, end to end: each file has the
// README's header, one row per documented sample, and agrees with the
// metric it is the per-sample form of.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/runner/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing::FreshTempDir;
using testbed::testing::ReadTextFile;
using testbed::testing::RunCli;

struct Csv {
  std::string header;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // an empty field is NaN

  size_t Column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(it, columns.end()) << name << " not in " << header;
    return static_cast<size_t>(it - columns.begin());
  }
};

Csv ReadCsv(const fs::path& path) {
  Csv csv;
  std::istringstream in(ReadTextFile(path));
  std::string line;
  std::getline(in, csv.header);
  std::istringstream header(csv.header);
  for (std::string c; std::getline(header, c, ',');) csv.columns.push_back(c);
  while (std::getline(in, line)) {
    std::vector<double> row;
    size_t start = 0;
    while (true) {
      const size_t end = line.find(',', start);
      const std::string field = line.substr(start, end - start);
      row.push_back(field.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(field));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    EXPECT_EQ(row.size(), csv.columns.size()) << path << ": " << line;
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

// A metric's value in report.json (`"name": value`); NaN if absent.
double Metric(const std::string& report, const std::string& name) {
  const std::string key = "\"" + name + "\": ";
  const size_t at = report.find(key);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(report.substr(at + key.size()));
}

std::string Joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ",") + p;
  return out;
}

std::vector<std::string> Numbered(const std::string& prefix, int n, const std::string& unit) {
  std::vector<std::string> out;
  for (int i = 1; i <= n; ++i) out.push_back(prefix + std::to_string(i) + "_" + unit);
  return out;
}

TEST(StepSeriesTest, PlanJointPathRecordsItsPathsAndTheClearanceOfItsMinimum) {
  const fs::path dir = FreshTempDir("plan_series");
  const auto r = RunCli("run --no-render --out " + dir.string() + " " +
                        std::string(TESTBED_SCENARIOS_DIR) + "/panda_planning.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string report = ReadTextFile(dir / "report.json");
  const std::vector<std::string> q = Numbered("q", 7, "rad");

  std::vector<std::string> waypoint = {"waypoint"};
  waypoint.insert(waypoint.end(), q.begin(), q.end());
  const Csv raw = ReadCsv(dir / "series" / "plan_raw_path.csv");
  EXPECT_EQ(raw.header, Joined(waypoint));
  EXPECT_EQ(static_cast<double>(raw.rows.size()), Metric(report, "plan.raw_waypoints"));
  const Csv shortcut = ReadCsv(dir / "series" / "plan_shortcut_path.csv");
  EXPECT_EQ(shortcut.header, Joined(waypoint));
  ASSERT_GE(shortcut.rows.size(), 2u);
  // Both paths join the same IK solutions.
  for (size_t j = 1; j <= 7; ++j) {
    EXPECT_EQ(raw.rows.front()[j], shortcut.rows.front()[j]);
    EXPECT_EQ(raw.rows.back()[j], shortcut.rows.back()[j]);
  }

  std::vector<std::string> timed = {"time_s"};
  timed.insert(timed.end(), q.begin(), q.end());
  timed.push_back("clearance_mm");
  const Csv trajectory = ReadCsv(dir / "series" / "plan_trajectory.csv");
  EXPECT_EQ(trajectory.header, Joined(timed));
  const double duration_s = Metric(report, "plan.duration_s");
  ASSERT_GT(duration_s, 0.0);
  ASSERT_EQ(trajectory.rows.size(), static_cast<size_t>(std::lround(duration_s / 0.01)) + 1);
  EXPECT_NEAR(trajectory.rows.back()[0], duration_s, 1e-9);
  double min_clearance = std::numeric_limits<double>::infinity();
  for (const auto& row : trajectory.rows) min_clearance = std::min(min_clearance, row.back());
  EXPECT_NEAR(min_clearance, Metric(report, "plan.min_clearance_mm"), 1e-6 * min_clearance);
  // The trajectory ends where the shortcut path does.
  for (size_t j = 1; j <= 7; ++j)
    EXPECT_NEAR(trajectory.rows.back()[j], shortcut.rows.back()[j], 1e-6);
  fs::remove_all(dir);
}

// calibrate_compliance's held-out payload readings, one row each: their RMS
// is the step's before/after metrics (the rigid and the elastic model), so
// the page's plot shows what the reported numbers are made of.
TEST(StepSeriesTest, CalibrateComplianceRecordsEveryHeldOutReading) {
  const fs::path dir = FreshTempDir("compliance_series");
  const auto r = RunCli("run --no-render --out " + dir.string() + " " +
                        std::string(TESTBED_SCENARIOS_DIR) + "/panda_elastostatic.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string report = ReadTextFile(dir / "report.json");
  const Csv v = ReadCsv(dir / "series" / "compliance_validation.csv");
  EXPECT_EQ(v.header,
            "reading,pose,reflector,load_torque_norm_Nm,residual_rigid_mm,residual_elastic_mm");
  ASSERT_FALSE(v.rows.empty());
  double rigid = 0.0, elastic = 0.0;
  for (const auto& row : v.rows) {
    rigid += row[v.Column("residual_rigid_mm")] * row[v.Column("residual_rigid_mm")];
    elastic += row[v.Column("residual_elastic_mm")] * row[v.Column("residual_elastic_mm")];
  }
  const double n = static_cast<double>(v.rows.size());
  const double before = Metric(report, "compliance.position_rms_payload_before_mm");
  const double after = Metric(report, "compliance.position_rms_payload_after_mm");
  EXPECT_NEAR(std::sqrt(rigid / n), before, 1e-6 * before);
  EXPECT_NEAR(std::sqrt(elastic / n), after, 1e-6 * after);
  fs::remove_all(dir);
}

TEST(StepSeriesTest, CirclePointAndEccentricityRecordEveryPoseAndTheirFunctions) {
  const fs::path dir = FreshTempDir("kr5_series");
  // Test 2's protocol, one run of each sweep and 20 workspace poses.
  const auto r =
      RunCli("run --no-render --out " + dir.string() + " " + std::string(TESTBED_SCENARIOS_DIR) +
             "/kr5_circle_point_test2.yaml --set steps.circle_point.runs=1"
             " --set steps.circle_point.monte_carlo_trials=0"
             " --set 'steps.circle_point.workspace_validation={poses: 20, ranges: "
             "swept}'");
  ASSERT_LE(r.exit_code, 1) << r.output;  // a bound may be missed on this thin sample
  const std::string report = ReadTextFile(dir / "report.json");
  ASSERT_FALSE(report.empty()) << r.output;
  const std::vector<std::string> q = Numbered("q", 6, "rad");

  std::vector<std::string> pose = {"pose"};
  pose.insert(pose.end(), q.begin(), q.end());
  for (const char* c : {"x_mm", "y_mm", "z_mm", "residual_nominal_mm", "residual_cp_mm",
                        "error_nominal_mm", "error_cp_mm"})
    pose.push_back(c);
  const Csv workspace = ReadCsv(dir / "series" / "circle_point_workspace.csv");
  EXPECT_EQ(workspace.header, Joined(pose));
  EXPECT_EQ(static_cast<double>(workspace.rows.size()),
            Metric(report, "circle_point.workspace_points"));
  // The per-pose errors are the terms of the position RMS metric.
  double s2 = 0.0;
  for (const auto& row : workspace.rows) s2 += std::pow(row[workspace.Column("error_cp_mm")], 2);
  const double rms = std::sqrt(s2 / static_cast<double>(workspace.rows.size()));
  EXPECT_NEAR(rms, Metric(report, "circle_point.workspace_position_rms_mm"), 1e-6 * rms);

  std::vector<std::string> reading = {"reading", "joint"};
  reading.insert(reading.end(), q.begin(), q.end());
  for (const char* c : {"x_mm", "y_mm", "z_mm", "residual_nominal_mm", "residual_cp_mm"})
    reading.push_back(c);
  const Csv validation = ReadCsv(dir / "series" / "circle_point_validation_readings.csv");
  EXPECT_EQ(validation.header, Joined(reading));
  EXPECT_EQ(static_cast<double>(validation.rows.size()),
            Metric(report, "circle_point.validation_points"));

  const Csv residuals = ReadCsv(dir / "series" / "eccentricity_residuals.csv");
  EXPECT_EQ(residuals.header, "reading,joint,residual_cp_mm,residual_eccentric_mm");
  EXPECT_EQ(static_cast<double>(residuals.rows.size()), Metric(report, "circle_point.points"));
  double before = 0.0, after = 0.0;
  for (const auto& row : residuals.rows) {
    before += row[2];
    after += row[3];
  }
  EXPECT_LT(after, before);  // the fit reduces the residuals it minimises

  const std::vector<std::string> errors = {"dx_um", "dy_um", "dz_um", "ex_urad", "ey_urad"};
  std::vector<std::string> functions = {"q_rad"};
  for (const std::string& e : errors) {
    functions.push_back("identified_" + e);
    functions.push_back("injected_" + e);
  }
  size_t sweep_rows = 0;
  for (int j = 1; j <= 6; ++j) {
    const std::string stem = "eccentricity_error_functions_j" + std::to_string(j);
    const Csv f = ReadCsv(dir / "series" / (stem + ".csv"));
    EXPECT_EQ(f.header, Joined(functions)) << stem;
    ASSERT_FALSE(f.rows.empty()) << stem;
    sweep_rows += f.rows.size();
    // Each function_error_rms metric is the RMS of the difference of a pair.
    for (size_t k = 0; k < errors.size(); ++k) {
      double e2 = 0.0;
      for (const auto& row : f.rows) e2 += std::pow(row[1 + 2 * k] - row[2 + 2 * k], 2);
      const double e_rms = std::sqrt(e2 / static_cast<double>(f.rows.size()));
      const double metric =
          Metric(report, "eccentricity.function_error_rms_j" + std::to_string(j) + "_" + errors[k]);
      EXPECT_NEAR(e_rms, metric, 1e-6 * std::max(1.0, metric)) << stem << " " << errors[k];
    }
  }
  EXPECT_EQ(sweep_rows, residuals.rows.size());  // no identification poses here
  fs::remove_all(dir);
}

}  // namespace
