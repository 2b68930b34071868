#include "runner/scenario/scenario_fields.h"
#include "runner/steps/calibrate_compliance_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calib/tracker_readings.h"
#include "calib/geometric_model.h"
#include "calib/identification.h"
#include "calib/pose_selection.h"
#include "calib/compliance_readings.h"
#include "calib/elastostatic_calibration.h"
#include "runner/report/series.h"
#include "runner/run/run_context.h"
#include "runner/steps/calibration/candidate_poses.h"
#include "runner/steps/calibration/measurement_frames.h"
#include "runner/steps/calibration/readings_file.h"
#include "runner/world/laser_tracker_sensor.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_failure.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "mujoco_adapter/mujoco_inertia.h"
#include "sim/robot_dynamics.h"

namespace testbed::runner {
namespace {

using calib::GeometricModel;
using calib::PoseMeasurement;
using Group = calib::ModelParameter::Group;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

// The estimator's load model from the nominal MJCF: the links' masses and
// centres of mass, and where the flange sits on the last link.
calib::LoadModel NominalLoadModel(const std::string& mjcf, const models::RobotDescription& robot) {
  const sim::MjModelPtr m = sim::LoadModel(mjcf);
  std::vector<models::BodyInertia> links;
  for (const std::string& joint : robot.joint_names) {
    const int link = m->jnt_bodyid[mj_name2id(m.get(), mjOBJ_JOINT, joint.c_str())];
    links.push_back(sim::ReadBodyInertia(m.get(), link));
  }
  const int site = mj_name2id(m.get(), mjOBJ_SITE, robot.flange_site.c_str());
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
  X_LF.translation() =
      Eigen::Vector3d(m->site_pos[3 * site], m->site_pos[3 * site + 1], m->site_pos[3 * site + 2]);
  const mjtNum* quat = m->site_quat + 4 * site;
  X_LF.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).toRotationMatrix();
  return calib::LoadModel(std::move(links), X_LF);
}

// One row per held-out reading: its residual under the rigid model and under
// the elastic one (the page's plot of what the compliances buy).
void RecordValidation(RunContext& context, const std::string& step, const GeometricModel& rigid,
                      const Eigen::VectorXd& rigid_pi, const GeometricModel& elastic,
                      const Eigen::VectorXd& elastic_pi, const std::vector<PoseMeasurement>& data) {
  Series& series = context.AddSeries(step, "validation",
                                     {"reading", "pose", "reflector", "load_torque_norm_Nm",
                                      "residual_rigid_mm", "residual_elastic_mm"});
  series.Plot({"Held-out payload: residual per reading, rigid vs elastic model (mm)",
               "reading",
               {"residual_rigid_mm", "residual_elastic_mm"},
               SeriesPlot::Kind::kScatter,
               /*log_y=*/true});
  if (!series.enabled()) return;
  Eigen::VectorXd p_rigid, p_elastic;
  for (size_t i = 0; i < data.size(); ++i) {
    const PoseMeasurement& m = data[i];
    rigid.Points(m.q, rigid_pi, &p_rigid);
    elastic.Points(m.q, elastic_pi, &p_elastic, &m.tau_Nm);
    for (size_t r = 0; r < m.reflectors.size(); ++r) {
      const int k = m.reflectors[r];
      series.Append({static_cast<double>(series.rows()), static_cast<double>(i),
                     static_cast<double>(k), m.tau_Nm.norm(),
                     1e3 * (p_rigid.segment<3>(3 * k) - m.p_T[r]).norm(),
                     1e3 * (p_elastic.segment<3>(3 * k) - m.p_T[r]).norm()});
    }
  }
}

// ---- simulation side: mounting loads and reading the tracker ----------------

// Mounts `payload` and reads the tracker at each of `poses[which]`; the
// readings go to `set` (with `payload_of` when given).
void MeasureUnder(sim::World& world, const sim::RobotBinding& robot,
                  const std::vector<models::BodyInertia>& links, sim::LaserTracker& tracker,
                  const std::vector<int>& sites, const std::vector<CandidatePose>& poses,
                  const std::vector<int>& which, const models::Payload& payload, int payload_index,
                  const FramedSet& shown, std::vector<PoseMeasurement>* set,
                  std::vector<int>* payload_of, int* missed) {
  // The operator mounts the load; the springs take it at every pose.
  sim::MountPayload(world, robot, links, payload);
  const sim::LaserTrackerOptions& spec = tracker.options();
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(robot.num_joints());
  int shown_index = 0;
  for (int index : which) {
    const CandidatePose& pose = poses[static_cast<size_t>(index)];
    world.SetJointState(robot, pose.q, rest);
    PoseMeasurement m;
    m.q = world.JointPositions(robot);  // the encoders: motor side
    std::vector<int> read_sites;
    for (int k : pose.visible_reflectors) {
      const sim::TrackerReading reading = tracker.Measure(world, sites[static_cast<size_t>(k)]);
      if (!reading.ok()) {
        ++*missed;
        continue;
      }
      m.reflectors.push_back(k);
      m.p_T.push_back(reading.Cartesian());
      m.covariance_T.push_back(sim::CartesianCovariance(spec, m.p_T.back()));
      read_sites.push_back(sites[static_cast<size_t>(k)]);
    }
    ShowPoseStill(shown, ++shown_index, static_cast<int>(which.size()), read_sites, m.p_T);
    if (m.reflectors.empty()) continue;
    set->push_back(std::move(m));
    if (payload_of) payload_of->push_back(payload_index);
  }
}

// ---- parsing ------------------------------------------------------------------

std::unique_ptr<Step> Parse(MapReader& r, const Scenario& scenario) {
  CalibrateComplianceConfig c;
  ReadTrackerMeasurement(r, scenario, &c.robot, &c.tracker, &c.reflectors);
  c.candidates =
      static_cast<int>(r.Integer("candidates", c.candidates, Range::Between(10, 100000)));
  c.max_candidate_draws = static_cast<int>(
      r.Integer("max_candidate_draws", c.max_candidate_draws, Range::Between(10, 10000000)));
  c.poses = static_cast<int>(r.Integer("poses", c.poses, Range::Between(1, 10000)));
  if (c.poses > c.candidates) r.Required("poses").Fail("more poses than candidates");
  c.validation_poses =
      static_cast<int>(r.Integer("validation_poses", c.validation_poses, Range::Between(1, 10000)));
  c.joint_margin_rad = r.Number("joint_margin_rad", c.joint_margin_rad, Range::Between(0, 0.5));
  const YamlValue payloads = r.Required("payloads");
  for (const YamlValue& p : payloads.AsSequence()) c.payloads.push_back(ReadPayload(p));
  if (c.payloads.size() < 2) {
    payloads.Fail(
        "expected two or more known payloads (a compliance is seen as the change of "
        "deflection with the load)");
  }
  c.validation_payload = ReadPayload(r.Required("validation_payload"));
  if (auto render = r.Optional("render")) c.render = ParseRenderSettings(*render);
  if (auto readings = r.Optional("readings")) {
    const int joints = scenario.Robot(c.robot).num_joints();
    const int payload_count = static_cast<int>(c.payloads.size());
    c.readings = ReadReadingsFile(
        *readings, &c.readings_path, [&](const std::string& text, const std::string& path) {
          return calib::ParseComplianceReadings(text, path, joints, c.reflectors, payload_count);
        });
  }
  return std::make_unique<CalibrateComplianceStep>(std::move(c));
}

}  // namespace

StepTypeInfo CalibrateComplianceStepType() {
  return {"calibrate_compliance",
          "elastostatic calibration with the laser tracker: joint compliances with the geometry, "
          "known payloads, validation under a held-out payload",
          CalibrateComplianceMetrics(),
          &Parse,
          {"", CalibrateComplianceKeys()}};
}

namespace {

// The estimator's view of the step: its nominal cell, load model, the
// observable compliances and the two priors.
struct CompliancePriors {
  calib::LoadFrame nominal_frame;
  std::vector<int> compliant;
  GeometricModel prior, geometric_prior;
};

CompliancePriors MakePriors(const CalibrateComplianceConfig& c, const models::RobotDescription& d,
                            const NominalCell& cell, const Eigen::Isometry3d& X_WS_declared,
                            const calib::LoadModel& load,
                            const std::vector<Eigen::VectorXd>& poses) {
  const calib::LoadFrame nominal_frame{
      d.chain, cell.X_WB().linear().transpose() * Eigen::Vector3d(0, 0, -9.81)};
  std::vector<std::string> geometric;
  for (const calib::ModelParameter& p : calib::IrreducibleParameters(d.chain, c.reflectors))
    geometric.push_back(p.name);
  std::vector<std::string> free = geometric;
  const std::vector<int> compliant =
      calib::ObservableCompliantJoints(load, nominal_frame, c.payloads, poses);
  for (const int j : compliant) {
    std::string compliance = "c";
    compliance += std::to_string(j + 1);  // (not "c" + …: GCC 12's -Wrestrict false positive)
    free.push_back(compliance);
  }
  const Eigen::Isometry3d X_TB_declared = X_WS_declared.inverse() * cell.X_WB();
  return {nominal_frame, compliant,
          GeometricModel(d.chain, cell.reflectors_F(), free, X_TB_declared),
          GeometricModel(d.chain, cell.reflectors_F(), geometric, X_TB_declared)};
}

// The D-optimal identification poses among `candidates`, every payload's
// load in each one's Jacobian.
std::vector<int> DesignPoses(const CalibrateComplianceConfig& c, const CompliancePriors& priors,
                             const calib::LoadModel& load,
                             const std::vector<CandidatePose>& candidates,
                             const sim::LaserTrackerOptions& spec, std::mt19937_64& rng) {
  std::vector<Eigen::MatrixXd> J_candidates;
  for (const CandidatePose& candidate : candidates) {
    std::vector<Eigen::MatrixXd> rows;
    Eigen::Index total = 0;
    for (const models::Payload& p : c.payloads) {
      const Eigen::VectorXd t =
          load.Torques(priors.nominal_frame.chain, priors.nominal_frame.g, p, candidate.q);
      rows.push_back(CandidateJacobian(priors.prior, candidate, spec, true, &t));
      total += rows.back().rows();
    }
    Eigen::MatrixXd J(total, priors.prior.num_parameters());
    Eigen::Index row = 0;
    for (const Eigen::MatrixXd& r : rows) {
      J.middleRows(row, r.rows()) = r;
      row += r.rows();
    }
    J_candidates.push_back(J);
  }
  calib::PoseSelectionOptions selection;
  selection.num_poses = c.poses;
  selection.seed = rng();
  return calib::SelectDOptimal(J_candidates, selection).selected;
}

std::vector<Eigen::VectorXd> PosesOf(const std::vector<CandidatePose>& poses) {
  std::vector<Eigen::VectorXd> out;
  for (const CandidatePose& p : poses) out.push_back(p.q);
  return out;
}

// Designs and measures: D-optimal poses under every known payload, then the
// validation poses under the held-out one.
calib::ComplianceReadings Measure(const CalibrateComplianceConfig& c, const std::string& name,
                                  RunContext& context, NominalCell& cell,
                                  const calib::LoadModel& load,
                                  std::optional<CompliancePriors>* priors, int* missed) {
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(c.robot);
  const models::RobotDescription& d = context.scenario().Robot(c.robot);
  const TrackerSensor& sensor = FindTrackerSensor(context, c.tracker);
  sim::LaserTracker& tracker = *sensor.tracker;
  tracker.Reseed(context.Rng("steps." + name + ".tracker." + c.tracker)());
  std::mt19937_64& rng = context.Rng("steps." + name);
  CandidateStats stats;
  const std::vector<CandidatePose> candidates =
      cell.Draw(c.candidates, c.max_candidate_draws, c.joint_margin_rad, rng, &stats);
  const std::vector<CandidatePose> validation =
      cell.Draw(c.validation_poses, c.max_candidate_draws, c.joint_margin_rad, rng, &stats);
  if (static_cast<int>(candidates.size()) < c.poses ||
      static_cast<int>(validation.size()) < c.validation_poses) {
    throw StepFailure("step '" + name + "': too few usable candidate or validation poses (" +
                      std::to_string(stats.colliding) + " colliding, " +
                      std::to_string(stats.invisible) + " invisible)");
  }
  priors->emplace(MakePriors(c, d, cell, sensor.X_WS_declared, load, PosesOf(candidates)));
  const std::vector<int> chosen =
      DesignPoses(c, **priors, load, candidates, tracker.options(), rng);
  context.report_progress(0.2);

  std::vector<int> sites;
  for (int k = 0; k < c.reflectors; ++k) {
    sites.push_back(
        mj_name2id(world.model(), mjOBJ_SITE, d.reflector_sites[static_cast<size_t>(k)].c_str()));
  }
  // The links as they are without a load (what the simulated arm carries
  // besides the payloads the operator mounts), and the load to put back.
  const sim::ActualDynamics* injected = context.TruthForScoring().Dynamics(c.robot);
  const std::vector<models::BodyInertia>& links = injected->links;
  // Frames: the poses under every payload, then the validation poses.
  MeasurementFrames frames(context, c.render, sensor.X_WS_declared.translation(),
                           static_cast<int>(c.payloads.size() * chosen.size() + validation.size()));
  auto payload_name = [](const char* what, const models::Payload& p) {
    return std::string(what) + Fmt("%.2f", p.mass_kg) + " kg payload: pose";
  };
  calib::ComplianceReadings out;
  for (size_t p = 0; p < c.payloads.size(); ++p) {
    MeasureUnder(world, robot, links, tracker, sites, candidates, chosen, c.payloads[p],
                 static_cast<int>(p), {&frames, payload_name("", c.payloads[p])},
                 &out.identification, &out.payload_of, missed);
  }
  std::vector<int> all(validation.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  MeasureUnder(world, robot, links, tracker, sites, validation, all, c.validation_payload, 0,
               {&frames, payload_name("validation, ", c.validation_payload)}, &out.validation,
               nullptr, missed);
  sim::MountPayload(world, robot, links, injected->payload);
  context.report_progress(0.6);
  return out;
}

// Compliances against the injected stiffness (with `k_true`), or as
// identified with their σ (readings from a file).
void ReportCompliances(RunContext& context, const std::string& name,
                       const models::RobotDescription& d, const CompliancePriors& priors,
                       const calib::ElastostaticSummary& s, const Eigen::VectorXd* k_true) {
  const GeometricModel& model = s.model;
  std::vector<std::string> columns = {"joint"};
  if (k_true) columns.push_back("stiffness injected N·m/rad");
  for (const char* column : {"identified", "sigma"}) columns.push_back(column);
  if (k_true) columns.push_back("|error|/sigma");
  Table table{
      "Joint compliances of " + d.name + " (" +
          std::to_string(model.num_parameters() - static_cast<int>(priors.compliant.size())) +
          " geometric parameters identified with them)",
      columns,
      {}};
  double max_z = 0.0, max_pct = 0.0;
  for (int i = 0; i < model.num_parameters(); ++i) {
    const calib::ModelParameter& p = model.parameters()[static_cast<size_t>(i)];
    if (p.group != Group::kCompliance) continue;
    const double sigma = std::sqrt(s.fit.covariance(i, i));
    const double c = s.fit.pi[i];
    std::vector<std::string> row = {std::to_string(p.index + 1)};
    if (k_true) row.push_back(Fmt("%.1f", (*k_true)[p.index]));
    row.push_back(Fmt("%.1f", 1.0 / c));
    row.push_back(Fmt("%.1f", sigma / (c * c)));
    if (k_true) {
      const double z = std::abs(c - 1.0 / (*k_true)[p.index]) / sigma;
      max_z = std::max(max_z, z);
      max_pct = std::max(max_pct, 100.0 * std::abs(c * (*k_true)[p.index] - 1.0));
      row.push_back(Fmt("%.2f", z));
    }
    table.rows.push_back(std::move(row));
  }
  context.AddTable(std::move(table));
  if (k_true) {
    context.SetMetric(name, "parameter_error_max_sigma", max_z);
    context.SetMetric(name, "stiffness_error_max_pct", max_pct);
  }
}

}  // namespace

void CalibrateComplianceStep::Run(const std::string& name, RunContext& context) const {
  const CalibrateComplianceConfig& c = config_;
  const models::RobotDescription& d = context.scenario().Robot(c.robot);
  const TrackerSensor& sensor = FindTrackerSensor(context, c.tracker);
  const sim::LaserTrackerOptions& spec = sensor.tracker->options();
  const sim::ActualDynamics* injected = context.TruthForScoring().Dynamics(c.robot);
  if (!c.readings && (injected == nullptr || injected->stiffness_Nm_per_rad.size() == 0)) {
    throw std::runtime_error("step '" + name +
                             "': scoring needs the injected joint stiffness (world.errors: "
                             "robot_dynamics on a model with elastic joints)");
  }
  NominalCell cell(context.scenario().world.model_path, context.scenario().world.objects, d,
                   c.reflectors, sensor.X_WS_declared, spec);
  const calib::LoadModel load = NominalLoadModel(context.scenario().world.model_path, d);
  std::optional<CompliancePriors> priors;
  calib::ComplianceReadings readings;
  int missed = 0;
  if (c.readings) {
    readings = *c.readings;
    readings.identification = calib::WithDatasheetCovariances(readings.identification, spec);
    readings.validation = calib::WithDatasheetCovariances(readings.validation, spec);
    std::vector<Eigen::VectorXd> poses;
    for (const PoseMeasurement& m : readings.identification) poses.push_back(m.q);
    priors.emplace(MakePriors(c, d, cell, sensor.X_WS_declared, load, poses));
  } else {
    readings = Measure(c, name, context, cell, load, &priors, &missed);
    WriteStepReadingsFile(context, name, calib::FormatComplianceReadings(readings));
  }
  const calib::ElastostaticSummary s =
      calib::CalibrateElastostatic(readings, priors->prior, priors->geometric_prior, load,
                                   priors->nominal_frame, {c.payloads, c.validation_payload});
  RecordValidation(context, name, s.rigid, s.rigid_fit.pi, s.model, s.fit.pi,
                   s.readings.validation);
  ReportCompliances(context, name, d, *priors, s,
                    c.readings ? nullptr : &injected->stiffness_Nm_per_rad);
  const double mm = 1e3;
  context.SetMetric(name, "position_rms_payload_before_mm", mm * s.position_rms_before_m);
  context.SetMetric(name, "position_rms_payload_after_mm", mm * s.position_rms_after_m);
  context.SetMetric(name, "position_rms_payload_ratio",
                    s.position_rms_before_m / s.position_rms_after_m);
  context.SetMetric(name, "tracker_noise_rms_mm", mm * s.tracker_noise_rms_m);
  context.SetMetric(name, "position_rms_fit_mm", mm * s.position_rms_fit_m);
  context.SetMetric(name, "compliances", static_cast<double>(priors->compliant.size()));
  context.SetMetric(
      name, "unobservable_joints",
      static_cast<double>(d.num_joints() - static_cast<int>(priors->compliant.size())));
  context.SetMetric(name, "parameters", s.model.num_parameters());
  context.SetMetric(name, "measurements", static_cast<double>(readings.identification.size()));
  if (!c.readings) {
    context.SetMetric(name, "missed_readings", missed);
    sim::World& world = context.world();
    const sim::RobotBinding& robot = world.Robot(c.robot);
    world.SetJointState(robot, world.JointPositions(robot), Eigen::VectorXd::Zero(d.num_joints()));
    context.Servo(c.robot).HoldCurrent(world);
  }
  context.SetMetric(name, "condition_number", s.condition_number);
}

}  // namespace testbed::runner
