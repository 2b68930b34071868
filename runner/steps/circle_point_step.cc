#include "runner/scenario/scenario_fields.h"
#include "runner/steps/circle_point_step.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <optional>
#include <random>

#include "calib/circle_point_monte_carlo.h"
#include "control/joint_trajectory.h"
#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "runner/score/workspace_scores.h"
#include "runner/steps/calibration/circle_point_series.h"
#include "runner/steps/calibration/model_export.h"
#include "runner/steps/calibration/measurement_frames.h"
#include "runner/steps/calibration/pose_tour.h"
#include "runner/steps/render_settings_parse.h"
#include "runner/world/laser_tracker_sensor.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_failure.h"
#include "sim/actual_geometry.h"
#include "sim/laser_tracker.h"

namespace testbed::runner {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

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
};

// What a rendered run shows: the tracker's beam while the robot settles for
// a reading, and the reading's number and residual against the nominal
// model (once the base nests have registered it in the tracker frame).
struct ReadingFrames {
  MeasurementFrames* frames;
  std::optional<models::KinematicChain> nominal_M;
  Eigen::Vector3d target_nominal_F = Eigen::Vector3d::Zero();

  void Show(const std::string& what, int index, int total, const Eigen::VectorXd& q,
            const sim::TrackerReading* reading) const {
    if (!frames->on()) return;
    double residual_mm = -1.0;
    if (reading != nullptr && reading->ok() && nominal_M) {
      residual_mm = 1e3 * (calib::ModelPoints(*nominal_M, {q}, target_nominal_F).front() -
                           reading->Cartesian())
                              .norm();
    }
    frames->SetStatus(PoseStatus(what, index, total, residual_mm));
  }
};

// Seed 002 Table 3: "Avg. 2–6" and "σ 2–6" (mm, deg), rows as Table3Rows gives them for the KR5.
struct SeedRow {
  const char* name;
  double avg, sigma;
  double tests[6];
};
const SeedRow kSeedTable3[] = {
    {"d1", 335.2389, 0.0786, {332.8307, 335.2766, 335.3591, 335.1712, 335.1850, 335.2024}},
    {"d3", -0.3457, 0.0047, {-0.5332, -0.3389, -0.3440, -0.3455, -0.3495, -0.3506}},
    {"d4", 295.2779, 0.0312, {294.2804, 295.2578, 295.2325, 295.2997, 295.2996, 295.2997}},
    {"d5", 0.0063, 0.0199, {0.1751, 0.0290, 0.0271, -0.0092, -0.0082, -0.0071}},
    {"theta1", 0.0803, 0.0095, {0.1267, 0.0778, 0.0971, 0.0745, 0.0754, 0.0766}},
    {"theta2", -0.0288, 0.0055, {-0.1459, -0.0236, -0.0225, -0.0344, -0.0332, -0.0301}},
    {"theta3", 89.9488, 0.0054, {90.1702, 89.9429, 89.9436, 89.9552, 89.9525, 89.9498}},
    {"theta4", 0.2123, 0.0037, {0.2016, 0.2071, 0.2095, 0.2151, 0.2150, 0.2147}},
    {"theta5", 180.0611, 0.0009, {180.0416, 180.0626, 180.0611, 180.0604, 180.0609, 180.0605}},
    {"a1", 74.8367, 0.0292, {74.7028, 74.8693, 74.8659, 74.8040, 74.8200, 74.8241}},
    {"a2", 270.3405, 0.0142, {271.6223, 270.3284, 270.3301, 270.3621, 270.3476, 270.3344}},
    {"a3", 90.2756, 0.0239, {89.8065, 90.2592, 90.2418, 90.2867, 90.2930, 90.2970}},
    {"a4", -0.0318, 0.0056, {-0.2582, -0.0371, -0.0378, -0.0262, -0.0316, -0.0263}},
    {"a5", -0.0003, 0.0122, {0.5201, 0.0114, 0.0145, -0.0103, -0.0106, -0.0065}},
    {"alpha1", 90.0171, 0.0007, {90.0208, 90.0173, 90.0161, 90.0166, 90.0178, 90.0175}},
    {"alpha2", 0.0077, 0.0021, {0.0063, 0.0051, 0.0057, 0.0089, 0.0096, 0.0090}},
    {"alpha3", 89.9702, 0.0002, {89.9701, 89.9701, 89.9698, 89.9704, 89.9703, 89.9703}},
    {"alpha4", 90.0290, 0.0022, {90.0366, 90.0269, 90.0263, 90.0301, 90.0304, 90.0313}},
    {"alpha5", 90.0182, 0.0023, {90.0298, 90.0160, 90.0153, 90.0194, 90.0199, 90.0203}},
    {"beta2", 0.0541, 0.0022, {0.0533, 0.0509, 0.0531, 0.0554, 0.0565, 0.0547}},
};
// Seed 002 Table 4: nominal avg, max; circle point avg, max (mm); improvement (%).
const double kSeedTable4[6][5] = {
    {1.3444, 4.8369, 1.5587, 4.0045, -13.75}, {0.4619, 1.7168, 0.4031, 1.4906, 14.59},
    {0.4883, 1.7035, 0.4152, 1.4652, 17.61},  {0.4363, 1.5403, 0.2901, 1.3057, 50.40},
    {0.4406, 1.5653, 0.2946, 1.3151, 49.56},  {0.4399, 1.5716, 0.2907, 1.3083, 51.32}};

const SeedRow* FindSeedRow(const std::string& name) {
  for (const SeedRow& r : kSeedTable3) {
    if (name == r.name) return &r;
  }
  return nullptr;
}

std::string F(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

// A protocol's tracker readings per joint sweep; lost readings are counted,
// not stored.
struct Readings {
  std::vector<calib::JointSweep> sweeps;
  std::vector<int> lost_per_joint;
  int total = 0;
  /// Scoring only: the target's true world position at each kept reading,
  /// per sweep (never handed to the estimator).
  std::vector<std::vector<Eigen::Vector3d>> true_W;
  int lost() const { return std::accumulate(lost_per_joint.begin(), lost_per_joint.end(), 0); }
};

class CirclePointStep : public Step {
 public:
  explicit CirclePointStep(CirclePointConfig config) : c_(std::move(config)) {}
  void Run(const std::string& name, RunContext& context) const override;
  void CheckModel(const mjModel& model) const override;

 private:
  // Moves the servo's reference to `q` in a quintic at `fraction` of the
  // robot's speed limits, then holds it for settle_s.
  // With `frames` on and `beam_sites` given, the tracker's beam follows
  // those sites while the robot settles (a reading is taken at the end).
  void MoveTo(RunContext& context, const Eigen::VectorXd& q, double fraction,
              MeasurementFrames* frames = nullptr, const std::vector<int>& beam_sites = {}) const;
  // Runs `sweeps` (`runs` times each), reporting progress from
  // `progress_from` to `progress_to`.
  Readings Measure(RunContext& context, const std::vector<SweepSpec>& sweeps, int runs,
                   int target_site, double progress_from, double progress_to,
                   const ReadingFrames& shown) const;
  // Draws and orders the poses of `spec` (stream steps.<name>.<stream>).
  PoseTour PlanTour(RunContext& context, const std::string& name, const PoseSetSpec& spec,
                    const std::string& stream, const std::string& what) const;
  // Visits the tour's poses and reads the target at each; the target's true
  // world positions go to `true_W` (scoring only).
  PoseReadings MeasurePoses(RunContext& context, const PoseTour& tour, double fraction,
                            int target_site, std::vector<Eigen::Vector3d>* true_W,
                            const ReadingFrames& shown, const std::string& what) const;
  CirclePointConfig c_;
};

// The testbed's policy for every estimator (calib/solver_summary.h): no
// estimate from a solver that did not converge is scored.
void RequireCirclesConverged(const calib::CirclePointResult& result) {
  for (size_t j = 0; j < result.circles.size(); ++j) {
    calib::RequireConverged(result.circles[j].solver,
                            "the circle fit of joint " + std::to_string(j + 1));
  }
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

std::unique_ptr<Step> Parse(MapReader& r, const Scenario& scenario) {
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
  c.sweeps = ParseSweeps(r.Required("sweeps"), d, angles);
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
  return std::make_unique<CirclePointStep>(std::move(c));
}

}  // namespace

void CirclePointStep::MoveTo(RunContext& context, const Eigen::VectorXd& q, double fraction,
                             MeasurementFrames* frames, const std::vector<int>& beam_sites) const {
  sim::World& world = context.world();
  RobotServo& servo = context.Servo(c_.robot);
  const models::RobotDescription& d = context.scenario().Robot(c_.robot);
  const Eigen::VectorXd q0 = servo.reference().q;
  double duration = 0.05;
  for (int i = 0; i < q.size(); ++i) {
    duration = std::max(duration, 1.875 * std::abs(q[i] - q0[i]) / (fraction * d.dq_max_rad_s[i]));
  }
  const control::QuinticWaypointTrajectory trajectory({q0, q}, {duration});
  const long steps = std::lround((duration + c_.settle_s) / world.timestep_s());
  const long settle_from = std::lround(duration / world.timestep_s());
  const bool beam = frames != nullptr && frames->on() && !beam_sites.empty();
  if (frames != nullptr) frames->HideBeams();
  const double t0 = world.time_s();
  for (long k = 0; k < steps; ++k) {
    trajectory.Sample(world.time_s() - t0, &servo.reference());
    if (beam && k >= settle_from) frames->AimAt(beam_sites);
    context.StepPhysics(true);
  }
  servo.reference().q = q;
  servo.reference().dq.setZero();
  servo.reference().ddq.setZero();
}

namespace {

// Draws a tracker reading's Cartesian noise for a point in the station frame.
Eigen::Vector3d Noisy(const sim::LaserTrackerOptions& noise, const Eigen::Vector3d& p_S,
                      std::mt19937_64& rng) {
  const Eigen::Matrix3d L = sim::CartesianCovariance(noise, p_S).llt().matrixL();
  std::normal_distribution<double> unit(0.0, 1.0);
  const double a = unit(rng), b = unit(rng), c = unit(rng);
  return p_S + L * Eigen::Vector3d(a, b, c);
}

}  // namespace

Readings CirclePointStep::Measure(RunContext& context, const std::vector<SweepSpec>& sweeps,
                                  int runs, int target_site, double progress_from,
                                  double progress_to, const ReadingFrames& shown) const {
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(c_.robot);
  const models::RobotDescription& d = context.scenario().Robot(c_.robot);
  sim::LaserTracker& tracker = *FindTrackerSensor(context, c_.tracker).tracker;
  const int n = robot.num_joints();
  Eigen::VectorXd q(n), dq(n);
  Readings out;
  out.lost_per_joint.assign(static_cast<size_t>(n), 0);
  for (const SweepSpec& sw : sweeps) {
    calib::JointSweep sweep;
    sweep.joint = sw.joint;
    std::vector<Eigen::Vector3d> true_W;
    Eigen::VectorXd target_q = sw.hold_rad;
    for (int run = 0; run < runs; ++run) {
      for (int k = 0; k < sw.points; ++k) {
        // Seed Table 2: angle step = range / points, starting at the start angle.
        target_q[sw.joint] = sw.start_rad + (sw.end_rad - sw.start_rad) * k / sw.points;
        MoveTo(context, target_q, k == 0 ? c_.transfer_speed_fraction : c_.speed_fraction,
               shown.frames, {target_site});
        world.Forward();
        ++out.total;
        const sim::TrackerReading reading = tracker.Measure(world, target_site);
        if (shown.frames->on()) {
          world.ReadJointState(robot, &q, &dq);
          shown.Show("joint " + std::to_string(sw.joint + 1) + " sweep: reading", k + 1, sw.points,
                     q, &reading);
        }
        if (!reading.ok()) {
          ++out.lost_per_joint[static_cast<size_t>(sw.joint)];
          continue;
        }
        world.ReadJointState(robot, &q, &dq);
        sweep.p_M.push_back(reading.Cartesian());
        sweep.q.push_back(q);
        true_W.push_back(
            Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * target_site));
      }
    }
    out.sweeps.push_back(std::move(sweep));
    out.true_W.push_back(std::move(true_W));
    MoveTo(context, d.q_home_rad, c_.transfer_speed_fraction, shown.frames);
    context.report_progress(progress_from + (progress_to - progress_from) *
                                                static_cast<double>(out.sweeps.size()) /
                                                static_cast<double>(sweeps.size()));
  }
  return out;
}

void CirclePointStep::CheckModel(const mjModel& model) const {
  if (mj_name2id(&model, mjOBJ_SITE, c_.target_site.c_str()) < 0) {
    const std::string message = "the model has no target site '" + c_.target_site + "'";
    if (c_.target_key) c_.target_key->Fail(message);
    throw std::runtime_error(message);
  }
  for (const std::string& site : c_.nest_sites) {
    if (mj_name2id(&model, mjOBJ_SITE, site.c_str()) < 0 && c_.nests_key)
      c_.nests_key->Fail("the model has no base nest site '" + site + "'");
  }
  if (c_.render) CheckRenderCamera(*c_.render, model);
}

PoseTour CirclePointStep::PlanTour(RunContext& context, const std::string& name,
                                   const PoseSetSpec& spec, const std::string& stream,
                                   const std::string& what) const {
  const models::RobotDescription& d = context.scenario().Robot(c_.robot);
  const int n = d.num_joints();
  Eigen::VectorXd lo(n), hi(n);
  if (spec.ranges == PoseSetSpec::Ranges::kSwept) {
    for (const SweepSpec& sw : c_.sweeps) {
      lo[sw.joint] = std::min(sw.start_rad, sw.end_rad);
      hi[sw.joint] = std::max(sw.start_rad, sw.end_rad);
    }
  } else {
    lo = d.q_min_rad.array() + 2.0 * kDeg;
    hi = d.q_max_rad.array() - 2.0 * kDeg;
  }
  // The estimator's view of the cell: nominal model, declared tracker pose.
  const TrackerSensor& sensor = FindTrackerSensor(context, c_.tracker);
  NominalCell cell(context.scenario().world.model_path, context.scenario().world.objects, d, 1,
                   sensor.X_WS_declared, sensor.tracker->options());
  return PlanPoseTour(cell, spec.poses, lo, hi, context.Servo(c_.robot).reference().q, d.q_home_rad,
                      d.dq_max_rad_s, context.Rng("steps." + name + "." + stream),
                      "step '" + name + "': " + what);
}

PoseReadings CirclePointStep::MeasurePoses(RunContext& context, const PoseTour& tour,
                                           double fraction, int target_site,
                                           std::vector<Eigen::Vector3d>* true_W,
                                           const ReadingFrames& shown,
                                           const std::string& what) const {
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(c_.robot);
  const models::RobotDescription& d = context.scenario().Robot(c_.robot);
  sim::LaserTracker& tracker = *FindTrackerSensor(context, c_.tracker).tracker;
  Eigen::VectorXd q(robot.num_joints()), dq(robot.num_joints());
  PoseReadings out;
  for (size_t k = 0; k < tour.poses.size(); ++k) {
    if (tour.via_home[k]) MoveTo(context, d.q_home_rad, fraction, shown.frames);
    MoveTo(context, tour.poses[k], fraction, shown.frames, {target_site});
    world.Forward();
    ++out.requested;
    const sim::TrackerReading reading = tracker.Measure(world, target_site);
    if (shown.frames->on()) {
      world.ReadJointState(robot, &q, &dq);
      shown.Show(what + ": pose", static_cast<int>(k) + 1, static_cast<int>(tour.poses.size()), q,
                 &reading);
    }
    if (!reading.ok()) continue;
    world.ReadJointState(robot, &q, &dq);
    out.q.push_back(q);
    out.p_M.push_back(reading.Cartesian());
    true_W->push_back(Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * target_site));
  }
  MoveTo(context, d.q_home_rad, c_.transfer_speed_fraction, shown.frames);
  return out;
}

void CirclePointStep::Run(const std::string& name, RunContext& context) const {
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(c_.robot);
  const models::RobotDescription& d = context.scenario().Robot(c_.robot);
  const int n = robot.num_joints();
  const TrackerSensor& sensor = FindTrackerSensor(context, c_.tracker);
  sim::LaserTracker& tracker = *sensor.tracker;
  tracker.Reseed(context.Rng("steps." + name + ".tracker." + c_.tracker)());
  const int target = mj_name2id(world.model(), mjOBJ_SITE, c_.target_site.c_str());
  if (target < 0) throw std::runtime_error("the model has no target site '" + c_.target_site + "'");
  RobotServo& servo = context.Servo(c_.robot);
  servo.Configure(Eigen::VectorXd(), Eigen::VectorXd(), Feedforward::kGravity);
  servo.HoldCurrent(world);
  const double t_start = world.time_s();
  const int blocked0 = tracker.blocked_count(), outside0 = tracker.outside_acceptance_count(),
            range0 = tracker.out_of_range_count();

  // Frames at the render fps while the robot moves through the protocol.
  MeasurementFrames frames(context, c_.render, sensor.X_WS_declared.translation(), 0);
  // The target's nominal place on the flange, from the nominal model (the
  // circle point model identifies the true one).
  const Eigen::Vector3d target_nominal_F =
      NominalCell(context.scenario().world.model_path, context.scenario().world.objects, d, 1,
                  sensor.X_WS_declared, sensor.tracker->options())
          .SiteInFlange(c_.target_site);
  ReadingFrames shown{&frames, std::nullopt, target_nominal_F};

  // 1. Base frame: the target seated in each base nest, averaged readings
  // (the beam shown on every nest while the robot settles at home).
  std::vector<int> nest_ids;
  for (const std::string& site_name : c_.nest_sites) {
    const int id = mj_name2id(world.model(), mjOBJ_SITE, site_name.c_str());
    if (id >= 0) nest_ids.push_back(id);  // a missing one is reported below
  }
  frames.SetStatus(PoseStatus("base nests:", static_cast<int>(nest_ids.size()),
                              static_cast<int>(c_.nest_sites.size()), -1.0));
  MoveTo(context, d.q_home_rad, c_.transfer_speed_fraction, &frames, nest_ids);
  frames.HideBeams();
  std::vector<Eigen::Vector3d> nests_M, nests_true_W;
  for (const std::string& site_name : c_.nest_sites) {
    const int site = mj_name2id(world.model(), mjOBJ_SITE, site_name.c_str());
    if (site < 0) throw std::runtime_error("the model has no base nest site '" + site_name + "'");
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int ok = 0;
    world.Forward();
    for (int k = 0; k < c_.nest_readings; ++k) {
      const sim::TrackerReading reading = tracker.Measure(world, site);
      if (!reading.ok()) continue;
      sum += reading.Cartesian();
      ++ok;
    }
    if (ok == 0) {
      throw std::runtime_error(
          "base nest '" + site_name +
          "' gave no tracker reading (line of sight blocked or out of range): move the tracker");
    }
    nests_M.push_back(sum / ok);
    nests_true_W.push_back(Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * site));
  }
  const Eigen::Isometry3d X_MB = calib::FitFrameFromPoints(c_.nest_nominal_B, nests_M);
  if (frames.on()) {
    shown.nominal_M = d.chain;
    shown.nominal_M->set_base(X_MB);
  }

  // 2. The protocol: each joint alone, the others held.
  CirclePointArtifact art;
  art.robot = c_.robot;
  art.X_MB = X_MB;
  // Progress: the protocol's sweeps, then the hold-out ones.
  const double share = static_cast<double>(c_.sweeps.size() * static_cast<size_t>(c_.runs)) /
                       static_cast<double>(c_.sweeps.size() * static_cast<size_t>(c_.runs) +
                                           c_.validation_sweeps.size());
  Readings readings = Measure(context, c_.sweeps, c_.runs, target, 0.0, share, shown);
  art.sweeps = readings.sweeps;
  const int total = readings.total, lost = readings.lost();
  const std::vector<int>& lost_per_joint = readings.lost_per_joint;
  std::vector<calib::JointSweep> validation_sweeps;  // for the series
  if (!c_.validation_sweeps.empty()) {
    const Readings validation =
        Measure(context, c_.validation_sweeps, 1, target, share, 1.0, shown);
    validation_sweeps = validation.sweeps;
    for (const calib::JointSweep& s : validation.sweeps) {
      art.validation_q.insert(art.validation_q.end(), s.q.begin(), s.q.end());
      art.validation_p_M.insert(art.validation_p_M.end(), s.p_M.begin(), s.p_M.end());
    }
    if (art.validation_p_M.size() < 2) {
      throw std::runtime_error("validation_sweeps gave " +
                               std::to_string(art.validation_p_M.size()) + " of " +
                               std::to_string(validation.total) +
                               " readings, too few for a pair distance: move the tracker");
    }
  }
  // Multi-joint poses: extra identification readings, then fresh workspace
  // poses for scoring. A set the tracker mostly cannot see is an error, not
  // a silently thin score.
  auto measure_set = [&](const std::optional<PoseSetSpec>& spec, const std::string& key,
                         const std::string& stream, std::vector<Eigen::Vector3d>* true_W) {
    if (!spec) return PoseReadings{};
    const PoseTour tour = PlanTour(context, name, *spec, stream, key);
    PoseReadings set =
        MeasurePoses(context, tour, spec->speed_fraction, target, true_W, shown, stream);
    const int needed = std::max(10, set.requested / 2);
    if (static_cast<int>(set.p_M.size()) < needed) {
      throw std::runtime_error("step '" + name + "': " + key + ": the tracker '" + c_.tracker +
                               "' saw " + std::to_string(set.p_M.size()) + " of " +
                               std::to_string(set.requested) + " poses (at least " +
                               std::to_string(needed) +
                               " needed): move the tracker or narrow the ranges");
    }
    return set;
  };
  std::vector<Eigen::Vector3d> identification_W, workspace_W;
  art.identification =
      measure_set(c_.identification, "identification_poses", "identification", &identification_W);
  art.workspace = measure_set(c_.workspace, "workspace_validation", "workspace", &workspace_W);
  const double simulated = world.time_s() - t_start;

  // 3. Circle point analysis (estimator side: readings, encoders, nominal model).
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    art.result = calib::AnalyseCirclePoint(art.sweeps, X_MB, d.chain, c_.fit);
  } catch (const std::invalid_argument& e) {
    std::string gaps;
    for (int j = 0; j < n; ++j) {
      gaps += (j ? ", " : "") + std::to_string(art.sweeps[static_cast<size_t>(j)].p_M.size()) +
              "/" + std::to_string(c_.runs * c_.sweeps[static_cast<size_t>(j)].points);
    }
    throw StepFailure(std::string("circle point analysis impossible: ") + e.what() +
                      " (readings per joint: " + gaps + ")");
  }
  RequireCirclesConverged(art.result);
  const double analysis_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
  std::vector<Eigen::VectorXd> all_q;
  std::vector<Eigen::Vector3d> all_p;
  for (const calib::JointSweep& s : art.sweeps) {
    all_q.insert(all_q.end(), s.q.begin(), s.q.end());
    all_p.insert(all_p.end(), s.p_M.begin(), s.p_M.end());
  }
  // Table 4: nominal model (nominal target offset) vs circle-point model.
  models::KinematicChain nominal = d.chain;
  nominal.set_base(X_MB);
  art.nominal_reflector_F = target_nominal_F;
  const std::vector<Eigen::Vector3d> nominal_M =
      calib::ModelPoints(nominal, all_q, target_nominal_F);
  const std::vector<Eigen::Vector3d> cp_M =
      calib::ModelPoints(art.result.model.chain, all_q, art.result.reflector_F);
  const calib::DistanceErrors nom = calib::PairwiseDistanceErrors(all_p, nominal_M);
  const calib::DistanceErrors cp = calib::PairwiseDistanceErrors(all_p, cp_M);
  RecordCirclePointReadings(context, name, "readings", "reading", art.sweeps, nominal_M, cp_M);
  RecordPairErrorHistogram(context, name, all_p, nominal_M, cp_M);
  art.cp_average_m = cp.average_m;
  art.cp_max_m = cp.max_m;
  // The same criterion on the hold-out readings.
  calib::DistanceErrors nom_validation, cp_validation;
  const bool validated = !art.validation_p_M.empty();
  if (validated) {
    const std::vector<Eigen::Vector3d> nominal_validation_M =
        calib::ModelPoints(nominal, art.validation_q, target_nominal_F);
    const std::vector<Eigen::Vector3d> cp_validation_M =
        calib::ModelPoints(art.result.model.chain, art.validation_q, art.result.reflector_F);
    nom_validation = calib::PairwiseDistanceErrors(art.validation_p_M, nominal_validation_M);
    cp_validation = calib::PairwiseDistanceErrors(art.validation_p_M, cp_validation_M);
    RecordCirclePointReadings(context, name, "validation_readings", "hold-out reading",
                              validation_sweeps, nominal_validation_M, cp_validation_M);
  }

  // 4. Optional parametric Monte Carlo of the table's σ: synthetic readings
  // of the circle-point model at the recorded angles with the tracker's
  // datasheet noise, re-analysed.
  const std::vector<calib::TableRow> rows = calib::Table3Rows(art.result.model.chain);
  std::vector<double> sigma(rows.size(), 0.0);
  if (c_.monte_carlo_trials > 0) {
    const sim::LaserTrackerOptions& spec = tracker.options();
    calib::TableMonteCarloOptions mc;
    mc.trials = c_.monte_carlo_trials;
    mc.nest_readings = c_.nest_readings;
    mc.fit = c_.fit;
    sigma = calib::TableRowSigmas(
        art.result, art.sweeps, c_.nest_nominal_B, X_MB, d.chain,
        [&spec](const Eigen::Vector3d& p_M, std::mt19937_64& rng) { return Noisy(spec, p_M, rng); },
        mc, context.Rng("steps." + name + ".monte_carlo"));
  }

  // 5. Scoring against the injected geometry (truth).
  const sim::ActualGeometry* geometry = context.TruthForScoring().Geometry(c_.robot);
  const models::KinematicChain& truth = geometry ? geometry->chain : d.chain;
  const std::vector<calib::TableRow> truth_rows = calib::Table3Rows(truth);
  const std::vector<calib::TableRow> nominal_rows = calib::Table3Rows(d.chain);
  // The protocol's limit: the same analysis of the target's true positions
  // at the kept readings (no tracker noise). It differs from the injected
  // table by what the table absorbs of motion that is not a fixed geometry
  // (the eccentricities' constant parts and harmonics, the rest scatter);
  // the identified table differs from it by tracker noise alone, which is
  // what the Monte Carlo σ measures.
  std::vector<calib::TableRow> limit_rows;
  {
    const Eigen::Isometry3d X_SW = context.TruthForScoring().TrackerStation(c_.tracker).inverse();
    std::vector<calib::JointSweep> true_sweeps = readings.sweeps;
    for (size_t j = 0; j < true_sweeps.size(); ++j) {
      for (size_t k = 0; k < true_sweeps[j].p_M.size(); ++k)
        true_sweeps[j].p_M[k] = X_SW * readings.true_W[j][k];
    }
    std::vector<Eigen::Vector3d> nests_true_M;
    for (const Eigen::Vector3d& p : nests_true_W) nests_true_M.push_back(X_SW * p);
    const Eigen::Isometry3d X_MB_true = calib::FitFrameFromPoints(c_.nest_nominal_B, nests_true_M);
    limit_rows = calib::Table3Rows(
        calib::AnalyseCirclePoint(true_sweeps, X_MB_true, d.chain, c_.fit).model.chain);
  }

  // Tables on stdout.
  if (context.verbose()) {
    std::printf(
        "\n[%s] circle point method, %d/%d readings (%d lost: blocked %d, outside acceptance %d, "
        "out "
        "of range %d),"
        " %.1f s simulated, analysis %.1f ms\n",
        name.c_str(), total - lost, total, lost, tracker.blocked_count() - blocked0,
        tracker.outside_acceptance_count() - outside0, tracker.out_of_range_count() - range0,
        simulated, analysis_ms);
    std::printf("lost readings per joint sweep:");
    for (int j = 0; j < n; ++j) std::printf(" %d", lost_per_joint[static_cast<size_t>(j)]);
    std::printf("\n%s", art.result.FullReport().c_str());
    std::printf("reflector in flange frame: (%.4f, %.4f, %.4f) mm (nominal 100, 0, 30)\n",
                art.result.reflector_F.x() * 1e3, art.result.reflector_F.y() * 1e3,
                art.result.reflector_F.z() * 1e3);
  }
  // Table 3 layout, as data (report.json) and text (printed once per run).
  Table table3{"Table 3 layout. Circle point kinematic parameters (mm, deg)",
               {"parameter", "nominal", "seed avg", "injected", "protocol limit", "this test",
                "error", "seed sigma 2-6"},
               {}};
  if (c_.monte_carlo_trials > 0) {
    table3.columns.push_back("MC sigma");
    table3.columns.push_back("|error|/sigma");
    table3.columns.push_back("|this - limit|/sigma");
  }
  if (c_.seed_test > 0) table3.columns.push_back("seed test " + std::to_string(c_.seed_test));
  double max_mm = 0.0, max_deg = 0.0, max_z = 0.0, max_noise_z = 0.0;
  for (size_t k = 0; k < rows.size(); ++k) {
    const double err = rows[k].value - truth_rows[k].value;
    const SeedRow* seed = FindSeedRow(rows[k].name);
    std::vector<std::string> row = {rows[k].name,
                                    F("%.4f", nominal_rows[k].value),
                                    seed ? F("%.4f", seed->avg) : "",
                                    F("%.4f", truth_rows[k].value),
                                    F("%.4f", limit_rows[k].value),
                                    F("%.4f", rows[k].value),
                                    F("%.4f", err),
                                    seed ? F("%.4f", seed->sigma) : ""};
    if (c_.monte_carlo_trials > 0) {
      const double z = sigma[k] > 0 ? std::abs(err) / sigma[k] : 0.0;
      max_z = std::max(max_z, z);
      row.push_back(F("%.4f", sigma[k]));
      row.push_back(F("%.2f", z));
      const double noise_z =
          sigma[k] > 0 ? std::abs(rows[k].value - limit_rows[k].value) / sigma[k] : 0.0;
      max_noise_z = std::max(max_noise_z, noise_z);
      row.push_back(F("%.2f", noise_z));
      context.SetMetric(name, "dh_sigma_" + rows[k].name + "_" + rows[k].unit, sigma[k]);
    }
    if (c_.seed_test > 0) row.push_back(seed ? F("%.4f", seed->tests[c_.seed_test - 1]) : "");
    table3.rows.push_back(std::move(row));
    context.SetMetric(name, "dh_error_" + rows[k].name + "_" + rows[k].unit, err);
    context.SetMetric(name, "dh_absorbed_" + rows[k].name + "_" + rows[k].unit,
                      limit_rows[k].value - truth_rows[k].value);
    if (rows[k].unit == "mm")
      max_mm = std::max(max_mm, std::abs(err));
    else
      max_deg = std::max(max_deg, std::abs(err));
  }
  context.AddTable(std::move(table3));
  const double improvement = 100.0 * (nom.average_m - cp.average_m) / cp.average_m;
  // Table 4 layout: the criterion in-sample (the fitted readings), on the
  // hold-out sweeps and at fresh workspace poses.
  Table table4{
      "Table 4 layout. Pair distance error, nominal vs circle point parameters (mm)",
      {"readings", "pairs", "nominal avg", "nominal max", "CP avg", "CP max", "improvement %"},
      {}};
  auto table4_row = [&table4](const std::string& label, const calib::DistanceErrors& nominal_e,
                              const calib::DistanceErrors& cp_e) {
    table4.rows.push_back(
        {label, std::to_string(cp_e.pairs), F("%.4f", nominal_e.average_m * 1e3),
         F("%.4f", nominal_e.max_m * 1e3), F("%.4f", cp_e.average_m * 1e3),
         F("%.4f", cp_e.max_m * 1e3),
         F("%.2f", 100.0 * (nominal_e.average_m - cp_e.average_m) / cp_e.average_m)});
  };
  table4_row("in-sample (fitted)", nom, cp);
  if (validated) table4_row("hold-out sweeps", nom_validation, cp_validation);
  // Where the model is used: fresh multi-joint poses (truth: the target's
  // true position in the tracker's true frame).
  std::optional<score::WorkspaceScore> ws_nominal, ws_cp;
  if (!art.workspace.q.empty()) {
    const Eigen::Isometry3d X_SW = context.TruthForScoring().TrackerStation(c_.tracker).inverse();
    std::vector<Eigen::Vector3d> true_M;
    for (const Eigen::Vector3d& p_W : workspace_W) true_M.push_back(X_SW * p_W);
    const std::vector<Eigen::Vector3d> nominal_ws_M =
        calib::ModelPoints(nominal, art.workspace.q, target_nominal_F);
    const std::vector<Eigen::Vector3d> cp_ws_M =
        calib::ModelPoints(art.result.model.chain, art.workspace.q, art.result.reflector_F);
    ws_nominal = score::ScoreWorkspace(art.workspace.p_M, true_M, nominal_ws_M);
    ws_cp = score::ScoreWorkspace(art.workspace.p_M, true_M, cp_ws_M);
    RecordWorkspacePoses(context, name, art.workspace.q, art.workspace.p_M, true_M, nominal_ws_M,
                         cp_ws_M);
    context.TruthRecorder().SetMeasuredPoints(WorkspaceTruthKey(name), std::move(true_M));
    table4_row("workspace poses", ws_nominal->pairs, ws_cp->pairs);
  }
  if (c_.seed_test > 0) {
    const double* s = kSeedTable4[c_.seed_test - 1];
    table4.rows.push_back({"seed test " + std::to_string(c_.seed_test), "", F("%.4f", s[0]),
                           F("%.4f", s[1]), F("%.4f", s[2]), F("%.4f", s[3]), F("%.2f", s[4])});
  }
  context.AddTable(std::move(table4));
  std::fflush(stdout);

  int ill = 0;
  for (const calib::CircleFit& f : art.result.circles)
    ill += f.status != calib::CircleFit::Status::kOk;
  context.SetMetric(name, "points", total - lost);
  context.SetMetric(name, "lost_readings", lost);
  context.SetMetric(name, "ill_conditioned_circles", ill);
  context.SetMetric(name, "distance_error_avg_nominal_mm", nom.average_m * 1e3);
  context.SetMetric(name, "distance_error_max_nominal_mm", nom.max_m * 1e3);
  context.SetMetric(name, "distance_error_avg_cp_mm", cp.average_m * 1e3);
  context.SetMetric(name, "distance_error_max_cp_mm", cp.max_m * 1e3);
  context.SetMetric(name, "improvement_pct", improvement);
  if (validated) {
    context.SetMetric(name, "validation_points", static_cast<double>(art.validation_p_M.size()));
    context.SetMetric(name, "validation_distance_error_avg_nominal_mm",
                      nom_validation.average_m * 1e3);
    context.SetMetric(name, "validation_distance_error_avg_cp_mm", cp_validation.average_m * 1e3);
    context.SetMetric(name, "validation_distance_error_max_cp_mm", cp_validation.max_m * 1e3);
  }
  if (ws_cp) {
    context.SetMetric(name, "workspace_points", static_cast<double>(art.workspace.q.size()));
    score::RecordWorkspaceScore(context, name, "", *ws_cp);
    score::RecordWorkspaceScore(context, name, "_nominal", *ws_nominal);
  }
  if (c_.identification) {
    context.SetMetric(name, "identification_points",
                      static_cast<double>(art.identification.q.size()));
  }
  context.SetMetric(name, "dh_max_abs_error_mm", max_mm);
  context.SetMetric(name, "dh_max_abs_error_deg", max_deg);
  if (c_.monte_carlo_trials > 0) {
    context.SetMetric(name, "dh_max_error_over_sigma", max_z);
    context.SetMetric(name, "dh_max_noise_error_over_sigma", max_noise_z);
  }
  context.SetMetric(name, "simulated_time_s", simulated);
  // The identified table as a description file, based in the base body's
  // frame (X_MB, measured from the nests). Joint eccentricities
  // (identify_eccentricity) are not a kinematic table and are left out.
  ModelExport exported{name, "circle_point_calibration", c_.robot, art.result.model.chain, {}};
  exported.chain.set_base(X_MB.inverse() * art.result.model.chain.X_WB());
  exported.notes.push_back("Joint eccentricities, if identified, are not part of this table.");
  ExportCalibratedModel(context, exported);
  context.Publish(name, std::move(art));
}

StepTypeInfo CirclePointCalibrationStepType() {
  return {"circle_point_calibration",
          "seed 002: joint-by-joint tracker sweeps, circle point DH/Hayati table, pair-distance "
          "criterion",
          CirclePointCalibrationMetrics(),
          &Parse,
          {"", CirclePointCalibrationKeys()}};
}

}  // namespace testbed::runner
