// Parsing of `type: circle_point_calibration` (circle_point_step.h).

#include <cmath>
#include <cstdio>

#include "calib/circle_point_readings.h"
#include "runner/scenario/scenario_fields.h"
#include "runner/steps/calibration/readings_file.h"
#include "runner/steps/circle_point_step.h"

namespace testbed::runner {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string F(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

Eigen::VectorXd ReadVectorDeg(const YamlValue& v, int n) { return v.AsVector(n) * kDeg; }

// One sweep per joint, in joint order; angles in the given convention
// (`angles`, mapped to the table's), checked against the joint limits.
std::vector<SweepSpec> ParseSweeps(const YamlValue& sweeps, const models::RobotDescription& d,
                                   const models::ControllerAngles& angles) {
  const int n = d.num_joints();
  std::vector<SweepSpec> out;
  const std::vector<YamlValue> items = sweeps.AsSequence();
  if (static_cast<int>(items.size()) != n) {
    sweeps.Fail("expected one sweep per joint (" + std::to_string(n) + "), in joint order");
  }
  for (int j = 0; j < n; ++j) {
    MapReader s(items[static_cast<size_t>(j)]);
    SweepSpec sw;
    sw.joint = j;
    const YamlValue joint = s.Required("joint");
    if (joint.AsInteger() != j + 1)
      joint.Fail("expected joint " + std::to_string(j + 1) + " (sweeps in joint order)");
    sw.start_rad =
        angles.sign[j] * (s.Required("start_deg").AsNumber() * kDeg) + angles.offset_rad[j];
    sw.end_rad = angles.sign[j] * (s.Required("end_deg").AsNumber() * kDeg) + angles.offset_rad[j];
    const YamlValue points = s.Required("points");
    sw.points = static_cast<int>(points.AsInteger(Range::Between(1, 10000)));
    if (sw.points > 1 && std::abs(sw.end_rad - sw.start_rad) < 1e-9) {
      s.self().Fail("joint " + std::to_string(j + 1) +
                    " sweeps from its start angle to the same angle: a sweep must turn the joint "
                    "(start_deg and end_deg differ)");
    }
    for (const double q : {sw.start_rad, sw.end_rad}) {
      if (q < d.q_min_rad[j] || q > d.q_max_rad[j]) {
        s.self().Fail("joint " + std::to_string(j + 1) + " angle " + F("%.2f", q / kDeg) +
                      " deg (table convention) is outside the limits [" +
                      F("%.1f", d.q_min_rad[j] / kDeg) + ", " + F("%.1f", d.q_max_rad[j] / kDeg) +
                      "]");
      }
    }
    sw.hold_rad = d.q_home_rad;
    if (auto hold = s.Optional("hold_deg")) {
      sw.hold_rad = angles.ToTable(ReadVectorDeg(*hold, n));
      for (int i = 0; i < j; ++i) {
        if (std::abs(sw.hold_rad[i] - d.q_home_rad[i]) > 1e-9) {
          hold->Fail("joint " + std::to_string(i + 1) +
                     " comes before the swept joint and must be held at home: every axis must be "
                     "measured in the "
                     "same configuration of the joints before it");
        }
      }
    }
    s.Finish();
    out.push_back(sw);
  }
  return out;
}

}  // namespace

std::unique_ptr<Step> ParseCirclePoint(MapReader& r, const Scenario& scenario) {
  CirclePointConfig c;
  c.robot = ReadScenarioRobot(r, scenario);
  const models::RobotDescription& d = scenario.Robot(c.robot);
  const int n = d.num_joints();
  c.tracker = ReadSensorName(r, scenario, "tracker");
  c.target_site =
      r.String("target_site", d.reflector_sites.empty() ? "" : d.reflector_sites.front());
  c.target_key = r.Optional("target_site");
  // Angle convention of the sweeps: the table's θ, or one of the robot's
  // controller conventions (its description's controller_angles, e.g. the
  // KR5's kuka_controller: θ2 = −A2, θ3 = −A3).
  models::ControllerAngles angles{Eigen::VectorXd::Ones(n), Eigen::VectorXd::Zero(n)};
  const std::string convention = r.String("angles", "table");
  if (convention != "table") {
    const auto it = d.controller_angles.find(convention);
    if (it == d.controller_angles.end()) {
      std::string choices = "'table'";
      for (const auto& [name, unused] : d.controller_angles) choices += ", '" + name + "'";
      r.Required("angles").Fail("expected one of the " + c.robot + "'s conventions (" + choices +
                                "), got '" + convention + "'");
    }
    angles = it->second;
  }
  // With a readings file the protocol is not driven: its sweeps are optional.
  const bool from_readings = r.Optional("readings").has_value();
  if (auto sweeps = r.Optional("sweeps")) {
    c.sweeps = ParseSweeps(*sweeps, d, angles);
  } else if (!from_readings) {
    r.Required("sweeps");
  }
  if (auto validation = r.Optional("validation_sweeps")) {
    c.validation_sweeps = ParseSweeps(*validation, d, angles);
  }
  c.runs = static_cast<int>(r.Integer("runs", 1, Range::Between(1, 100)));
  c.speed_fraction = r.Number("speed_percent", 3.0, Range::Between(0.01, 100)) / 100.0;
  c.transfer_speed_fraction =
      r.Number("transfer_speed_percent", 20.0, Range::Between(0.01, 100)) / 100.0;
  c.settle_s = r.Number("settle_s", c.settle_s, Range::Between(0, 10));
  if (auto nests = r.Optional("base_nests")) {
    MapReader b(*nests);
    c.nests_key = b.Required("sites");
    for (const YamlValue& s : b.Required("sites").AsSequence())
      c.nest_sites.push_back(s.AsString());
    for (const YamlValue& p : b.Required("nominal_m").AsSequence())
      c.nest_nominal_B.push_back(p.AsVector(3));
    if (c.nest_sites.size() != c.nest_nominal_B.size() || c.nest_sites.size() < 3) {
      nests->Fail("expected at least 3 sites with one nominal position each");
    }
    c.nest_readings = static_cast<int>(b.Integer("readings", 5, Range::Between(1, 1000)));
    b.Finish();
  } else {
    r.Required("base_nests");
  }
  c.fit.min_points =
      static_cast<int>(r.Integer("min_points", c.fit.min_points, Range::Between(3, 1000)));
  c.fit.min_arc_deg = r.Number("min_arc_deg", c.fit.min_arc_deg, Range::Between(0, 359));
  c.fit.max_center_sigma_m =
      r.Number("max_center_sigma_mm", c.fit.max_center_sigma_m * 1e3, Range::Positive()) * 1e-3;
  c.monte_carlo_trials =
      static_cast<int>(r.Integer("monte_carlo_trials", 0, Range::Between(0, 10000)));
  c.seed_test = static_cast<int>(r.Integer("seed_test", 0, Range::Between(0, 6)));
  c.workspace = ReadPoseSetSpec(r, "workspace_validation");
  c.identification = ReadPoseSetSpec(r, "identification_poses");
  if (auto render = r.Optional("render")) c.render = ParseRenderSettings(*render);
  if (auto readings = r.Optional("readings")) {
    const int nests = static_cast<int>(c.nest_nominal_B.size());
    c.readings = ReadReadingsFile(*readings, &c.readings_path,
                                  [&](const std::string& text, const std::string& path) {
                                    return calib::ParseCirclePointReadings(text, path, n, nests);
                                  });
  }
  return std::make_unique<CirclePointStep>(std::move(c));
}

}  // namespace testbed::runner
