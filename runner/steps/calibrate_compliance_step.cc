#include "runner/scenario/scenario_fields.h"
#include "runner/steps/calibrate_compliance_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calib/geometric_model.h"
#include "calib/identification.h"
#include "calib/pose_selection.h"
#include "calib/gravity_load.h"
#include "runner/report/series.h"
#include "runner/run/run_context.h"
#include "runner/steps/calibration/candidate_poses.h"
#include "runner/steps/calibration/measurement_frames.h"
#include "runner/world/laser_tracker_sensor.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_failure.h"
#include "mujoco_adapter/mujoco_handles.h"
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

// ---- estimator side: the load torques it expects ----------------------------

// The estimator's load model: the nominal links' masses and centres of mass
// (from the nominal MJCF) plus the payload the operator says is mounted, on
// a kinematic chain with gravity expressed in the chain's frame.
class LoadModel {
 public:
  LoadModel(const std::string& mjcf, const models::RobotDescription& robot) {
    const sim::MjModelPtr m = sim::LoadModel(mjcf);
    int last = -1;
    for (const std::string& joint : robot.joint_names) {
      last = m->jnt_bodyid[mj_name2id(m.get(), mjOBJ_JOINT, joint.c_str())];
      links_.push_back(sim::ReadBodyInertia(m.get(), last));
    }
    const int site = mj_name2id(m.get(), mjOBJ_SITE, robot.flange_site.c_str());
    X_LF_.translation() = Eigen::Vector3d(m->site_pos[3 * site], m->site_pos[3 * site + 1],
                                          m->site_pos[3 * site + 2]);
    const mjtNum* quat = m->site_quat + 4 * site;
    X_LF_.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).toRotationMatrix();
  }
  Eigen::VectorXd Torques(const models::KinematicChain& chain, const Eigen::Vector3d& g,
                          const sim::Payload& payload, const Eigen::VectorXd& q_link) const {
    std::vector<calib::LinkMass> masses;
    for (size_t i = 0; i < links_.size(); ++i) {
      const sim::BodyInertia b =
          i + 1 < links_.size() ? links_[i] : sim::CombineWithPayload(links_[i], payload, X_LF_);
      masses.push_back({b.mass_kg, b.com_m});
    }
    return calib::GravityLoadTorques(chain, masses, g, q_link);
  }

 private:
  std::vector<sim::BodyInertia> links_;
  Eigen::Isometry3d X_LF_ = Eigen::Isometry3d::Identity();
};

// A chain and gravity in its frame: the nominal robot in its base frame, or
// an identified one in the tracker frame. The identified base takes gravity
// along: the robot is mounted as the nominal cell says.
struct LoadFrame {
  models::KinematicChain chain;
  Eigen::Vector3d g;
};

Eigen::Matrix3d FirstAxisFrame(const models::KinematicChain& chain) {
  models::ChainData data = chain.MakeData();
  chain.ForwardKinematics(Eigen::VectorXd::Zero(chain.num_joints()), &data);
  return data.X_WJ.front().linear();
}

LoadFrame IdentifiedLoadFrame(const GeometricModel& model, const Eigen::VectorXd& pi,
                              const LoadFrame& nominal) {
  models::KinematicChain chain = model.ToChain(pi);
  const Eigen::Matrix3d R = FirstAxisFrame(chain) * FirstAxisFrame(nominal.chain).transpose();
  return {chain, R * nominal.g};
}

// Load torques of every measurement at the link angles the model predicts,
// q + c·τ (a fixed point: τ changes by ∂τ/∂q·c·τ, three orders below τ).
void RefreshTorques(const LoadModel& load, const LoadFrame& frame, const GeometricModel& model,
                    const Eigen::VectorXd& pi, const std::vector<sim::Payload>& payloads,
                    const std::vector<int>& payload_of, std::vector<PoseMeasurement>* data) {
  for (size_t i = 0; i < data->size(); ++i) {
    PoseMeasurement& m = (*data)[i];
    const sim::Payload& p = payloads[static_cast<size_t>(payload_of[i])];
    for (int pass = 0; pass < 3; ++pass) {
      const Eigen::VectorXd q_link = m.q + model.Deflections(pi, &m.tau_Nm);
      m.tau_Nm = load.Torques(frame.chain, frame.g, p, q_link);
    }
  }
}

calib::IdentificationResult IdentifyOrStop(const GeometricModel& model,
                                           const std::vector<PoseMeasurement>& data,
                                           const Eigen::VectorXd& start, const std::string& what) {
  calib::IdentificationResult r = calib::Identify(model, data, start, {});
  calib::RequireConverged(r.solver, what);
  return r;
}

double PositionRms(const GeometricModel& model, const Eigen::VectorXd& pi,
                   const std::vector<PoseMeasurement>& data, bool with_load) {
  double sq = 0.0;
  int n = 0;
  Eigen::VectorXd p;
  for (const PoseMeasurement& m : data) {
    model.Points(m.q, pi, &p, with_load ? &m.tau_Nm : nullptr);
    for (size_t r = 0; r < m.reflectors.size(); ++r) {
      sq += (p.segment<3>(3 * m.reflectors[r]) - m.p_T[r]).squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sq / n);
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

struct Measured {
  std::vector<PoseMeasurement> data;
  std::vector<int> payload_of;  ///< which payload each measurement was taken under
  int missed = 0;
};

void MeasureUnder(sim::World& world, const sim::RobotBinding& robot,
                  const std::vector<sim::BodyInertia>& links, sim::LaserTracker& tracker,
                  const std::vector<int>& sites, const std::vector<CandidatePose>& poses,
                  const std::vector<int>& which, const sim::Payload& payload, int payload_index,
                  const LoadModel& load, const LoadFrame& frame, const FramedSet& shown,
                  Measured* out) {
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
        ++out->missed;
        continue;
      }
      m.reflectors.push_back(k);
      m.p_T.push_back(reading.Cartesian());
      m.covariance_T.push_back(sim::CartesianCovariance(spec, m.p_T.back()));
      read_sites.push_back(sites[static_cast<size_t>(k)]);
    }
    ShowPoseStill(shown, ++shown_index, static_cast<int>(which.size()), read_sites, m.p_T);
    if (m.reflectors.empty()) continue;
    m.tau_Nm = load.Torques(frame.chain, frame.g, payload, m.q);
    out->data.push_back(std::move(m));
    out->payload_of.push_back(payload_index);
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

void CalibrateComplianceStep::Run(const std::string& name, RunContext& context) const {
  const CalibrateComplianceConfig& c = config_;
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(c.robot);
  const models::RobotDescription& description = context.scenario().Robot(c.robot);
  const int n = description.num_joints();
  const TrackerSensor& sensor = FindTrackerSensor(context, c.tracker);
  sim::LaserTracker& tracker = *sensor.tracker;
  tracker.Reseed(context.Rng("steps." + name + ".tracker." + c.tracker)());
  const sim::LaserTrackerOptions& spec = tracker.options();
  std::mt19937_64& rng = context.Rng("steps." + name);

  // ---- estimator: candidates, observable compliances, design ----
  NominalCell cell(context.scenario().world.model_path, context.scenario().world.objects,
                   description, c.reflectors, sensor.X_WS_declared, spec);
  const LoadModel load(context.scenario().world.model_path, description);
  const LoadFrame nominal_frame{description.chain,
                                cell.X_WB().linear().transpose() * Eigen::Vector3d(0, 0, -9.81)};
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
  // A joint whose axis no load ever turns about (the Panda's vertical
  // joint 1 under gravity) has no observable compliance.
  std::vector<std::vector<Eigen::VectorXd>> tau(candidates.size());
  Eigen::VectorXd tau_max = Eigen::VectorXd::Zero(n);
  for (size_t i = 0; i < candidates.size(); ++i) {
    for (const sim::Payload& p : c.payloads) {
      tau[i].push_back(load.Torques(nominal_frame.chain, nominal_frame.g, p, candidates[i].q));
      tau_max = tau_max.cwiseMax(tau[i].back().cwiseAbs());
    }
  }
  std::vector<std::string> geometric, free;
  for (const calib::ModelParameter& p :
       calib::IrreducibleParameters(description.chain, c.reflectors)) {
    geometric.push_back(p.name);
  }
  free = geometric;
  std::vector<int> compliant;
  for (int j = 0; j < n; ++j) {
    if (tau_max[j] > 1e-3 * tau_max.maxCoeff()) {
      compliant.push_back(j);
      std::string compliance = "c";
      compliance += std::to_string(j + 1);  // (not "c" + …: GCC 12's -Wrestrict false positive)
      free.push_back(compliance);
    }
  }
  const Eigen::Isometry3d X_TB_declared = sensor.X_WS_declared.inverse() * cell.X_WB();
  const GeometricModel prior(description.chain, cell.reflectors_F(), free, X_TB_declared);
  const GeometricModel geometric_prior(description.chain, cell.reflectors_F(), geometric,
                                       X_TB_declared);
  std::vector<Eigen::MatrixXd> J_candidates;
  for (size_t i = 0; i < candidates.size(); ++i) {
    std::vector<Eigen::MatrixXd> rows;
    Eigen::Index total = 0;
    for (const Eigen::VectorXd& t : tau[i]) {
      rows.push_back(CandidateJacobian(prior, candidates[i], spec, true, &t));
      total += rows.back().rows();
    }
    Eigen::MatrixXd J(total, prior.num_parameters());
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
  const calib::PoseSelection chosen = calib::SelectDOptimal(J_candidates, selection);
  context.report_progress(0.2);

  // ---- measure under every known payload ----
  std::vector<int> sites;
  for (int k = 0; k < c.reflectors; ++k) {
    sites.push_back(mj_name2id(world.model(), mjOBJ_SITE,
                               description.reflector_sites[static_cast<size_t>(k)].c_str()));
  }
  // The links as they are without a load (what the simulated arm carries
  // besides the payloads the operator mounts), and the load to put back.
  const sim::ActualDynamics* injected = context.TruthForScoring().Dynamics(c.robot);
  if (injected == nullptr || injected->stiffness_Nm_per_rad.size() == 0) {
    throw std::runtime_error("step '" + name +
                             "': scoring needs the injected joint stiffness (world.errors: "
                             "robot_dynamics on a model with elastic joints)");
  }
  const std::vector<sim::BodyInertia>& links = injected->links;
  // Frames: the poses under every payload, then the validation poses.
  MeasurementFrames frames(
      context, c.render, sensor.X_WS_declared.translation(),
      static_cast<int>(c.payloads.size() * chosen.selected.size() + validation.size()));
  auto payload_name = [](const char* what, const sim::Payload& p) {
    return std::string(what) + Fmt("%.2f", p.mass_kg) + " kg payload: pose";
  };
  Measured measured;
  for (size_t p = 0; p < c.payloads.size(); ++p) {
    const FramedSet shown{&frames, payload_name("", c.payloads[p])};
    MeasureUnder(world, robot, links, tracker, sites, candidates, chosen.selected, c.payloads[p],
                 static_cast<int>(p), load, nominal_frame, shown, &measured);
  }
  Measured held_out;
  std::vector<int> all(validation.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  MeasureUnder(world, robot, links, tracker, sites, validation, all, c.validation_payload, 0, load,
               nominal_frame, {&frames, payload_name("validation, ", c.validation_payload)},
               &held_out);
  sim::MountPayload(world, robot, links, injected->payload);
  context.report_progress(0.6);

  // ---- identify: geometry and compliances together ----
  GeometricModel model = prior;
  model.set_X_TB0(calib::RegisterBase(prior, measured.data));
  calib::IdentificationResult first =
      IdentifyOrStop(model, measured.data, Eigen::VectorXd::Zero(model.num_parameters()),
                     "elastostatic identification");
  // The loads again, on the geometry just identified and at the link angles
  // it predicts; then the final fit.
  RefreshTorques(load, IdentifiedLoadFrame(model, first.pi, nominal_frame), model, first.pi,
                 c.payloads, measured.payload_of, &measured.data);
  const calib::IdentificationResult fit =
      IdentifyOrStop(model, measured.data, first.pi, "elastostatic identification (refreshed)");
  // The geometric-only model on the same readings.
  GeometricModel rigid = geometric_prior;
  rigid.set_X_TB0(model.X_TB0());
  const calib::IdentificationResult rigid_fit =
      IdentifyOrStop(rigid, measured.data, Eigen::VectorXd::Zero(rigid.num_parameters()),
                     "geometric identification (no compliance)");

  // Validation under the held-out payload: the load the user declares.
  const std::vector<sim::Payload> validation_load = {c.validation_payload};
  RefreshTorques(load, IdentifiedLoadFrame(model, fit.pi, nominal_frame), model, fit.pi,
                 validation_load, held_out.payload_of, &held_out.data);
  const double rms_after = PositionRms(model, fit.pi, held_out.data, true);
  const double rms_before = PositionRms(rigid, rigid_fit.pi, held_out.data, false);
  RecordValidation(context, name, rigid, rigid_fit.pi, model, fit.pi, held_out.data);
  double noise_sq = 0.0;
  int noise_n = 0;
  for (const PoseMeasurement& m : held_out.data) {
    for (const Eigen::Matrix3d& cov : m.covariance_T) {
      noise_sq += cov.trace();
      ++noise_n;
    }
  }

  // ---- scoring: compliances against the injected stiffness ----
  const Eigen::VectorXd& k_true = injected->stiffness_Nm_per_rad;
  Table table{"Joint compliances of " + description.name + " (" +
                  std::to_string(model.num_parameters() - static_cast<int>(compliant.size())) +
                  " geometric parameters identified with them)",
              {"joint", "stiffness injected N·m/rad", "identified", "sigma", "|error|/sigma"},
              {}};
  double max_z = 0.0, max_pct = 0.0;
  for (int i = 0; i < model.num_parameters(); ++i) {
    const calib::ModelParameter& p = model.parameters()[static_cast<size_t>(i)];
    if (p.group != Group::kCompliance) continue;
    const double c_true = 1.0 / k_true[p.index];
    const double sigma = std::sqrt(fit.covariance(i, i));
    const double z = std::abs(fit.pi[i] - c_true) / sigma;
    max_z = std::max(max_z, z);
    max_pct = std::max(max_pct, 100.0 * std::abs(fit.pi[i] * k_true[p.index] - 1.0));
    table.rows.push_back({std::to_string(p.index + 1), Fmt("%.1f", k_true[p.index]),
                          Fmt("%.1f", 1.0 / fit.pi[i]),
                          Fmt("%.1f", sigma / (fit.pi[i] * fit.pi[i])), Fmt("%.2f", z)});
  }
  context.AddTable(std::move(table));
  const double mm = 1e3;
  context.SetMetric(name, "parameter_error_max_sigma", max_z);
  context.SetMetric(name, "stiffness_error_max_pct", max_pct);
  context.SetMetric(name, "position_rms_payload_before_mm", mm * rms_before);
  context.SetMetric(name, "position_rms_payload_after_mm", mm * rms_after);
  context.SetMetric(name, "position_rms_payload_ratio", rms_before / rms_after);
  context.SetMetric(name, "tracker_noise_rms_mm", mm * std::sqrt(noise_sq / noise_n));
  context.SetMetric(name, "position_rms_fit_mm",
                    mm * PositionRms(model, fit.pi, measured.data, true));
  context.SetMetric(name, "compliances", static_cast<double>(compliant.size()));
  context.SetMetric(name, "unobservable_joints", static_cast<double>(n - compliant.size()));
  context.SetMetric(name, "parameters", model.num_parameters());
  context.SetMetric(name, "measurements", static_cast<double>(measured.data.size()));
  context.SetMetric(name, "missed_readings", measured.missed + held_out.missed);
  context.SetMetric(name, "condition_number",
                    calib::ScaledConditionNumber(model, measured.data, fit.pi));
  world.SetJointState(robot, world.JointPositions(robot), Eigen::VectorXd::Zero(n));
  context.Servo(c.robot).HoldCurrent(world);
}

}  // namespace testbed::runner
