#include "runner/scenario/scenario_fields.h"
#include "runner/steps/calibrate_geometry_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "calib/geometric_model.h"
#include "calib/identification.h"
#include "calib/pose_selection.h"
#include "calib/registered_identification.h"
#include "calib/tracker_readings.h"
#include "models/description/text_file.h"
#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "runner/steps/calibration/candidate_poses.h"
#include "runner/steps/calibration/geometry_from_readings.h"
#include "runner/steps/calibration/geometry_outputs.h"
#include "runner/steps/calibration/measurement_frames.h"
#include "runner/steps/calibration/readings_file.h"
#include "runner/steps/calibration/model_export.h"
#include "runner/world/laser_tracker_sensor.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_failure.h"

namespace testbed::runner {
namespace {

using calib::GeometricModel;
using calib::PoseMeasurement;
using Estimate = calib::RegisteredEstimate;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

// ---- measuring (simulation side: the tracker reads the true robot) --------

struct MeasuredSet {
  std::vector<PoseMeasurement> poses;
  int missed = 0;  // readings the tracker could not take
};

MeasuredSet Measure(sim::World& world, const sim::RobotBinding& robot, sim::LaserTracker& tracker,
                    const std::vector<int>& sites, const std::vector<CandidatePose>& poses,
                    const std::vector<int>& which, const FramedSet& shown) {
  MeasuredSet out;
  const sim::LaserTrackerOptions& spec = tracker.options();
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(robot.num_joints());
  int shown_index = 0;
  for (int index : which) {
    const CandidatePose& pose = poses[static_cast<size_t>(index)];
    world.SetJointState(robot, pose.q, rest);
    PoseMeasurement m;
    m.q = world.JointPositions(robot);  // the encoders
    // Only the reflectors the plan expects to see are shot at; a planned
    // reading the tracker cannot take is a gap, counted.
    std::vector<int> read_sites;
    for (int k : pose.visible_reflectors) {
      const sim::TrackerReading reading = tracker.Measure(world, sites[static_cast<size_t>(k)]);
      if (!reading.ok()) {
        ++out.missed;
        continue;
      }
      m.reflectors.push_back(k);
      m.p_T.push_back(reading.Cartesian());
      // The covariance the estimator assumes: the tracker's specification at
      // the measured point.
      m.covariance_T.push_back(sim::CartesianCovariance(spec, m.p_T.back()));
      read_sites.push_back(sites[static_cast<size_t>(k)]);
    }
    ShowPoseStill(shown, ++shown_index, static_cast<int>(which.size()), read_sites, m.p_T);
    if (!m.reflectors.empty()) out.poses.push_back(std::move(m));
  }
  return out;
}

std::vector<int> All(int n) {
  std::vector<int> v(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<size_t>(i)] = i;
  return v;
}

// ---- scoring side (reads the truth) -----------------------------------------

// The true reflector positions in the true tracker frame at the same poses
// and encoder values as `measured`.
std::vector<PoseMeasurement> TruePoints(sim::World& world, const sim::RobotBinding& robot,
                                        const Eigen::Isometry3d& X_WS_true,
                                        const std::vector<int>& sites,
                                        const std::vector<PoseMeasurement>& measured) {
  std::vector<PoseMeasurement> out = measured;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(robot.num_joints());
  for (PoseMeasurement& m : out) {
    world.SetJointState(robot, m.q, rest);
    m.reflectors.clear();
    m.p_T.clear();
    m.covariance_T.clear();
    for (size_t k = 0; k < sites.size(); ++k) {
      const Eigen::Vector3d p_W(
          Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * sites[k]));
      m.reflectors.push_back(static_cast<int>(k));
      m.p_T.push_back(X_WS_true.inverse() * p_W);
      m.covariance_T.push_back(1e-12 * Eigen::Matrix3d::Identity());
    }
  }
  return out;
}

// The truth expressed in the estimator's own parameters: the noiseless fit of
// the same model (same X_TB0) to the true points. Zero residual proves the
// injected errors lie in the model.
Eigen::VectorXd TruthEquivalent(const GeometricModel& model,
                                const std::vector<PoseMeasurement>& truth,
                                const Eigen::VectorXd& start) {
  calib::IdentificationOptions options;
  options.max_iterations = 200;
  const calib::IdentificationResult r = calib::Identify(model, truth, start, options);
  const double rms = std::sqrt(2.0 * r.final_cost / r.num_residuals) * 1e-6;  // σ = 1 µm
  if (rms > 1e-9) {
    throw std::runtime_error(
        "the injected errors are not representable by the model (noiseless fit "
        "residual " +
        Fmt("%.3g", rms) + " m)");
  }
  return r.pi;
}

// Which irreducible parameter (and sign) a table entry maps onto, found by a
// noiseless fit of a unit perturbation of the nominal table.
std::pair<int, double> MapTableEntry(const models::RobotDescription& robot,
                                     const GeometricModel& model,
                                     const std::vector<CandidatePose>& poses,
                                     const std::string& entry) {
  std::vector<models::JointGeometry> joints = robot.chain.joints();
  const size_t digit = entry.find_first_of("0123456789");
  const std::string field = entry.substr(0, digit);
  const int j = std::stoi(entry.substr(digit)) - 1;
  const double h = 1e-5;
  if (field == "q")
    joints[static_cast<size_t>(j)].theta_offset_rad += h;
  else if (field == "a")
    joints[static_cast<size_t>(j)].a_m += h;
  else if (field == "d")
    joints[static_cast<size_t>(j)].d_m += h;
  else if (field == "alpha")
    joints[static_cast<size_t>(j)].alpha_rad += h;
  const models::KinematicChain perturbed(joints, model.X_TB0(), robot.chain.X_NT());
  std::vector<PoseMeasurement> truth;
  const std::vector<Eigen::Vector3d> refl =
      model.Reflectors(Eigen::VectorXd::Zero(model.num_parameters()));
  for (size_t i = 0; i < poses.size() && i < 60; ++i) {
    PoseMeasurement m;
    m.q = poses[i].q;
    const Eigen::Isometry3d X = perturbed.ToolPose(m.q);
    for (size_t k = 0; k < refl.size(); ++k) {
      m.reflectors.push_back(static_cast<int>(k));
      m.p_T.push_back(X * refl[k]);
      m.covariance_T.push_back(1e-12 * Eigen::Matrix3d::Identity());
    }
    truth.push_back(m);
  }
  const Eigen::VectorXd pi =
      TruthEquivalent(model, truth, Eigen::VectorXd::Zero(model.num_parameters()));
  Eigen::Index best = 0;
  pi.cwiseAbs().maxCoeff(&best);
  return {static_cast<int>(best), pi[best] / h};
}

// ---- parsing ------------------------------------------------------------------

std::unique_ptr<Step> Parse(MapReader& r, const Scenario& scenario) {
  CalibrateGeometryConfig c;
  ReadTrackerMeasurement(r, scenario, &c.robot, &c.tracker, &c.reflectors);
  const models::RobotDescription& d = scenario.Robot(c.robot);
  if (auto params = r.Optional("parameters")) {
    const std::vector<calib::ModelParameter> irreducible =
        calib::IrreducibleParameters(d.chain, c.reflectors);
    for (const YamlValue& p : params->AsSequence()) {
      const std::string name = p.AsString();
      try {
        std::vector<std::string> one = {name};
        GeometricModel(d.chain,
                       std::vector<Eigen::Vector3d>(static_cast<size_t>(c.reflectors),
                                                    Eigen::Vector3d::Zero()),
                       one, Eigen::Isometry3d::Identity());
      } catch (const std::invalid_argument& e) {
        p.Fail(e.what());
      }
      c.parameters.push_back(name);
    }
  }
  c.candidates =
      static_cast<int>(r.Integer("candidates", c.candidates, Range::Between(10, 100000)));
  c.max_candidate_draws = static_cast<int>(
      r.Integer("max_candidate_draws", c.max_candidate_draws, Range::Between(10, 10000000)));
  c.poses = static_cast<int>(r.Integer("poses", c.poses, Range::Between(1, 10000)));
  if (c.poses > c.candidates) r.Required("poses").Fail("more poses than candidates");
  if (auto design = r.Optional("design")) {
    const std::string text = design->AsString();
    if (text == "d_optimal")
      c.design = PoseDesign::kDOptimal;
    else if (text == "test_pose")
      c.design = PoseDesign::kTestPose;
    else if (text == "random")
      c.design = PoseDesign::kRandom;
    else
      design->Fail("expected one of: d_optimal, test_pose, random; got '" + text + "'");
  }
  if (auto reading = r.Optional("reflector_reading")) {
    const std::string text = reading->AsString();
    if (text == "all_visible")
      c.reflector_reading = ReflectorReading::kAllVisible;
    else if (text == "best")
      c.reflector_reading = ReflectorReading::kBest;
    else
      reading->Fail("expected one of: all_visible, best; got '" + text + "'");
  }
  c.compare_designs = r.Bool("compare_designs", c.compare_designs);
  c.test_poses = static_cast<int>(r.Integer("test_poses", c.test_poses, Range::Between(1, 10000)));
  c.validation_poses =
      static_cast<int>(r.Integer("validation_poses", c.validation_poses, Range::Between(1, 10000)));
  c.joint_margin_rad = r.Number("joint_margin_rad", c.joint_margin_rad, Range::Between(0, 0.5));
  c.huber_threshold_sigma =
      r.Number("huber_threshold_sigma", c.huber_threshold_sigma, Range::Between(0, 100));
  if (auto table = r.Optional("seed_table")) {
    for (const YamlValue& e : table->AsSequence()) {
      const std::string entry = e.AsString();
      const size_t digit = entry.find_first_of("0123456789");
      const std::string field = digit == std::string::npos ? entry : entry.substr(0, digit);
      const int j = digit == std::string::npos ? 0 : std::atoi(entry.c_str() + digit);
      if ((field != "q" && field != "a" && field != "d" && field != "alpha") || j < 1 ||
          j > d.num_joints()) {
        e.Fail("expected a table entry q<j>, a<j>, d<j> or alpha<j> with j in 1.." +
               std::to_string(d.num_joints()) + ", got '" + entry + "'");
      }
      c.seed_table.push_back(entry);
    }
  }
  if (auto readings = r.Optional("readings")) {
    c.readings = ReadReadingsFile(
        *readings, &c.readings_path, [&](const std::string& text, const std::string& path) {
          return calib::ParseTrackerReadings(text, path, d.num_joints(), c.reflectors);
        });
  }
  c.cross_validation_folds = static_cast<int>(
      r.Integer("cross_validation_folds", c.cross_validation_folds, Range::Between(2, 100)));
  if (!c.readings.empty() && c.cross_validation_folds > static_cast<int>(c.readings.size())) {
    r.Required("cross_validation_folds")
        .Fail("more folds than the readings file's " + std::to_string(c.readings.size()) +
              " poses (each fold needs one)");
  }
  if (auto render = r.Optional("render")) c.render = ParseRenderSettings(*render);
  return std::make_unique<CalibrateGeometryStep>(std::move(c));
}

const char* DesignName(PoseDesign d) {
  switch (d) {
    case PoseDesign::kDOptimal:
      return "d_optimal";
    case PoseDesign::kTestPose:
      return "test_pose";
    case PoseDesign::kRandom:
      return "random";
  }
  return "?";
}

}  // namespace

StepTypeInfo CalibrateGeometryStepType() {
  return {"calibrate_geometry",
          "geometric calibration with the laser tracker: design of experiments, identification, "
          "validation, scoring",
          CalibrateGeometryMetrics(),
          &Parse,
          {"", CalibrateGeometryKeys()}};
}

namespace {

// The estimator's plan on the nominal cell: candidate, test and validation
// poses drawn (in that order from the step's stream), and the identification
// Jacobians the designs select from.
struct DesignPlan {
  std::vector<CandidatePose> candidates, test, validation;
  CandidateStats stats;  ///< of the candidates' draws
  std::vector<Eigen::MatrixXd> J_candidates, J_test;
  calib::PoseSelectionOptions selection;
  std::vector<PoseDesign> designs;  ///< the step's design first

  calib::PoseSelection Select(PoseDesign d) const {
    switch (d) {
      case PoseDesign::kDOptimal:
        return calib::SelectDOptimal(J_candidates, selection);
      case PoseDesign::kTestPose:
        return calib::SelectTestPoseOptimal(J_candidates, J_test, selection);
      case PoseDesign::kRandom:
        break;
    }
    return calib::SelectRandom(static_cast<int>(candidates.size()), selection);
  }
};

DesignPlan PlanDesigns(const CalibrateGeometryConfig& c, NominalCell& cell,
                       const GeometricModel& prior, const sim::LaserTrackerOptions& spec,
                       std::mt19937_64& rng) {
  DesignPlan plan;
  plan.candidates =
      cell.Draw(c.candidates, c.max_candidate_draws, c.joint_margin_rad, rng, &plan.stats);
  if (static_cast<int>(plan.candidates.size()) < c.poses) {
    throw StepFailure("only " + std::to_string(plan.candidates.size()) +
                      " usable candidate poses (" + std::to_string(plan.stats.colliding) +
                      " colliding, " + std::to_string(plan.stats.invisible) +
                      " invisible to the tracker, of " + std::to_string(plan.stats.drawn) +
                      " drawn); need " + std::to_string(c.poses));
  }
  CandidateStats other_stats;
  plan.test = cell.Draw(c.test_poses, c.max_candidate_draws, c.joint_margin_rad, rng, &other_stats);
  plan.validation =
      cell.Draw(c.validation_poses, c.max_candidate_draws, c.joint_margin_rad, rng, &other_stats);
  if (static_cast<int>(plan.validation.size()) < c.validation_poses) {
    throw StepFailure("could not draw " + std::to_string(c.validation_poses) +
                      " visible validation poses");
  }
  for (const CandidatePose& p : plan.candidates)
    plan.J_candidates.push_back(CandidateJacobian(prior, p, spec, true));
  for (const CandidatePose& p : plan.test)
    plan.J_test.push_back(CandidateJacobian(prior, p, spec, false));
  plan.selection.num_poses = c.poses;
  plan.selection.seed = rng();
  plan.designs = {c.design};
  if (c.compare_designs) {
    for (PoseDesign d : {PoseDesign::kDOptimal, PoseDesign::kRandom, PoseDesign::kTestPose}) {
      if (d != c.design) plan.designs.push_back(d);
    }
  }
  return plan;
}

// What the truth says of the calibrated model: its true error at the
// validation poses (every design's), the truth in the estimator's own
// parameters, and the Cramér–Rao bound there.
struct GeometryTruthScore {
  std::vector<PoseMeasurement> validation;  ///< true points at the validation poses
  std::vector<double> true_rms;             ///< per design
  calib::PositionErrorStats after;
  Eigen::VectorXd pi_true, error, sigma, crlb_sigma;
};

GeometryTruthScore ScoreGeometry(RunContext& context, const std::string& name,
                                 const CalibrateGeometryConfig& c, const std::vector<int>& sites,
                                 const std::vector<Estimate>& estimates,
                                 const std::vector<PoseMeasurement>& data,
                                 const std::vector<PoseMeasurement>& validation) {
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(c.robot);
  const Estimate& after = estimates.front();
  const Eigen::Isometry3d& X_WS_true = context.TruthForScoring().TrackerStation(c.tracker);
  GeometryTruthScore s;
  s.validation = TruePoints(world, robot, X_WS_true, sites, validation);
  for (const Estimate& e : estimates)
    s.true_rms.push_back(calib::PositionErrors(e, s.validation).rms);
  s.after = calib::PositionErrors(after, s.validation);
  std::vector<PoseMeasurement> truth_fit_set = TruePoints(world, robot, X_WS_true, sites, data);
  truth_fit_set.insert(truth_fit_set.end(), s.validation.begin(), s.validation.end());
  s.pi_true = TruthEquivalent(after.model, truth_fit_set, after.result.pi);
  s.error = after.result.pi - s.pi_true;
  s.sigma = after.result.covariance.diagonal().cwiseSqrt();
  const Eigen::MatrixXd crlb = calib::FisherInformation(after.model, data, s.pi_true).inverse();
  s.crlb_sigma = crlb.diagonal().cwiseSqrt();
  context.RecordEstimation(name, {s.error, crlb.diagonal()});
  return s;
}

// The parameter table (injected, estimated, σ, CRLB, |error|/σ) and its
// parameter_error_* and sigma_over_crlb_max metrics.
void ReportParameters(RunContext& context, const std::string& name,
                      const models::RobotDescription& description, PoseDesign design,
                      const Estimate& after, const GeometryTruthScore& t) {
  const GeometricModel& model = after.model;
  Table params{"Parameters of " + description.name + " (" + std::to_string(model.num_parameters()) +
                   " irreducible, " + DesignName(design) + " poses; mm and mrad)",
               {"parameter", "injected", "estimated", "sigma", "crlb", "|error|/sigma"},
               {}};
  double max_z = 0.0, sum_z2 = 0.0, max_ratio = 0.0;
  for (int i = 0; i < model.num_parameters(); ++i) {
    const double z = std::abs(t.error[i]) / t.sigma[i];
    max_z = std::max(max_z, z);
    sum_z2 += z * z;
    max_ratio = std::max(max_ratio, t.sigma[i] / t.crlb_sigma[i]);
    params.rows.push_back({model.parameters()[static_cast<size_t>(i)].name,
                           Fmt("%+.4f", 1e3 * t.pi_true[i]), Fmt("%+.4f", 1e3 * after.result.pi[i]),
                           Fmt("%.4f", 1e3 * t.sigma[i]), Fmt("%.4f", 1e3 * t.crlb_sigma[i]),
                           Fmt("%.2f", z)});
  }
  context.AddTable(params);
  context.SetMetric(name, "parameter_error_max_sigma", max_z);
  context.SetMetric(name, "parameter_error_rms_sigma", std::sqrt(sum_z2 / model.num_parameters()));
  context.SetMetric(name, "sigma_over_crlb_max", max_ratio);
}

// Seed 001's table of recovered vs actual errors, with its sign errors.
void ReportSeedTable(RunContext& context, const std::string& name, const CalibrateGeometryConfig& c,
                     const models::RobotDescription& description,
                     const std::vector<CandidatePose>& candidates, const Estimate& after,
                     const GeometryTruthScore& t) {
  if (c.seed_table.empty()) return;
  Table seed{"Seed 001 table: recovered vs actual errors (m, rad)",
             {"parameter", "recovered", "actual", "sigma", "sign"},
             {}};
  double sign_errors = 0, max_z = 0;
  for (const std::string& entry : c.seed_table) {
    const auto [index, sign] = MapTableEntry(description, after.model, candidates, entry);
    const double recovered = after.result.pi[index] * sign;
    const double actual = t.pi_true[index] * sign;
    const bool injected = std::abs(actual) > 1e-9;
    const bool sign_ok = !injected || (recovered > 0) == (actual > 0);
    if (!sign_ok && std::abs(actual) > 3 * t.sigma[index]) ++sign_errors;
    max_z = std::max(max_z, std::abs(recovered - actual) / t.sigma[index]);
    seed.rows.push_back(
        {entry + " (" + after.model.parameters()[static_cast<size_t>(index)].name + ")",
         Fmt("%+.7f", recovered), Fmt("%+.7f", actual), Fmt("%.1e", t.sigma[index]),
         !injected ? "(none)"
         : sign_ok ? "right"
                   : "WRONG"});
  }
  context.AddTable(seed);
  context.SetMetric(name, "seed_table_sign_errors", sign_errors);
  context.SetMetric(name, "seed_table_error_max_sigma", max_z);
}

// The other designs against the step's: one draw's ratio of true RMS, and
// the ratio the covariances predict (only the second is fit for an
// expectation).
void ReportDesignComparison(RunContext& context, const std::string& name,
                            const std::vector<PoseDesign>& designs,
                            const std::vector<double>& true_rms,
                            const std::vector<double>& predicted_rms) {
  for (size_t i = 1; i < designs.size(); ++i) {
    if (designs[i] == PoseDesign::kDOptimal) continue;
    const std::string which = designs[i] == PoseDesign::kRandom ? "random" : "test_pose";
    context.SetMetric(name, "rms_ratio_" + which + "_vs_optimal", true_rms[i] / true_rms[0]);
    context.RecordRatio(name, "rms_ratio_" + which + "_vs_optimal",
                        {true_rms[i] * true_rms[i], true_rms[0] * true_rms[0]});
    context.SetMetric(name, "predicted_rms_ratio_" + which + "_vs_optimal",
                      predicted_rms[i] / predicted_rms[0]);
  }
}

// The step's scalar figures besides the position errors and the tables.
void RecordCounts(RunContext& context, const std::string& name, const DesignPlan& plan,
                  const GeometryTruthScore& truth, const Estimate& after,
                  const std::vector<PoseMeasurement>& data, int missed, double predicted_rms_mm) {
  context.SetMetric(name, "position_rms_after_true_mm", 1e3 * truth.after.rms);
  context.SetMetric(name, "position_max_after_true_mm", 1e3 * truth.after.max);
  context.SetMetric(name, "condition_number",
                    calib::ScaledConditionNumber(after.model, data, after.result.pi));
  context.SetMetric(name, "parameters", after.model.num_parameters());
  context.SetMetric(name, "measurements", static_cast<double>(data.size()));
  context.SetMetric(name, "readings_per_pose", calib::ReadingsPerPose(data));
  context.SetMetric(name, "missed_readings", missed);
  context.SetMetric(name, "skipped_colliding", plan.stats.colliding);
  context.SetMetric(name, "skipped_invisible", plan.stats.invisible);
  context.SetMetric(name, "position_rms_after_predicted_mm", predicted_rms_mm);
}

}  // namespace

void CalibrateGeometryStep::Run(const std::string& name, RunContext& context) const {
  const CalibrateGeometryConfig& c = config_;
  if (!c.readings_path.empty()) {
    CalibrateGeometryFromReadings(c, name, context);
    return;
  }
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot(c.robot);
  const models::RobotDescription& description = context.scenario().Robot(c.robot);
  const TrackerSensor& sensor = FindTrackerSensor(context, c.tracker);
  sim::LaserTracker& tracker = *sensor.tracker;
  tracker.Reseed(context.Rng("steps." + name + ".tracker." + c.tracker)());
  const sim::LaserTrackerOptions& spec = tracker.options();  // noise and reflector type only

  // ---- estimator: candidates and design on the nominal model ----
  NominalCell cell(context.scenario().world.model_path, context.scenario().world.objects,
                   description, c.reflectors, sensor.X_WS_declared, spec);
  cell.set_reflector_reading(c.reflector_reading);
  const GeometryPriors priors =
      MakeGeometryPriors(description, cell, c.parameters, c.reflectors, sensor.X_WS_declared);
  context.report_progress(0.0);
  const DesignPlan plan = PlanDesigns(c, cell, priors.full, spec, context.Rng("steps." + name));
  context.report_progress(0.1);

  // ---- measure and identify, per design ----
  std::vector<int> sites;
  for (int k = 0; k < c.reflectors; ++k) {
    sites.push_back(mj_name2id(world.model(), mjOBJ_SITE,
                               description.reflector_sites[static_cast<size_t>(k)].c_str()));
  }
  calib::IdentificationOptions options;
  options.huber_threshold_sigma = c.huber_threshold_sigma;
  std::vector<Estimate> estimates;
  std::vector<MeasuredSet> measured;
  // Frames: every design's poses, then the validation poses.
  MeasurementFrames frames(
      context, c.render, sensor.X_WS_declared.translation(),
      static_cast<int>(plan.designs.size()) * c.poses + static_cast<int>(plan.validation.size()));
  for (size_t i = 0; i < plan.designs.size(); ++i) {
    const calib::PoseSelection chosen = plan.Select(plan.designs[i]);
    const FramedSet shown{&frames, std::string(DesignName(plan.designs[i])) + " design: pose"};
    measured.push_back(
        Measure(world, robot, tracker, sites, plan.candidates, chosen.selected, shown));
    estimates.push_back(calib::IdentifyRegistered(
        priors.full, measured.back().poses, options,
        std::string("identification (") + DesignName(plan.designs[i]) + " poses)"));
    context.report_progress(0.2 + 0.6 * static_cast<double>(i + 1) /
                                      static_cast<double>(plan.designs.size()));
  }
  const Estimate& after = estimates.front();
  const std::vector<PoseMeasurement>& data = measured.front().poses;
  // "Before": the nominal geometry with the base and reflectors registered.
  const Estimate before = calib::IdentifyRegistered(priors.registration, data, options,
                                                    "registration of the nominal model");
  // Validation readings on fresh poses, and what each design's covariance
  // predicts there (the comparison of designs without one noise draw).
  const MeasuredSet validation =
      Measure(world, robot, tracker, sites, plan.validation,
              All(static_cast<int>(plan.validation.size())), {&frames, "validation: pose"});
  std::vector<double> predicted_rms;
  for (const Estimate& e : estimates) {
    predicted_rms.push_back(
        calib::PredictedPositionRms(e.model, e.result.pi, e.result.covariance, validation.poses));
  }

  // ---- scoring against the truth, tables, metrics ----
  const GeometryTruthScore truth =
      ScoreGeometry(context, name, c, sites, estimates, data, validation.poses);
  RecordReadings(context, name, "identification", robot.num_joints(), before, after, data, nullptr);
  RecordReadings(context, name, "validation", robot.num_joints(), before, after, validation.poses,
                 &truth.validation);
  ReportParameters(context, name, description, plan.designs.front(), after, truth);
  ReportSeedTable(context, name, c, description, plan.candidates, after, truth);
  SetPositionMetrics(context, name, calib::PositionErrors(before, validation.poses),
                     calib::PositionErrors(after, validation.poses),
                     calib::ReadingNoiseRms(validation.poses));
  RecordCounts(context, name, plan, truth, after, data, measured.front().missed + validation.missed,
               1e3 * predicted_rms[0]);
  ReportDesignComparison(context, name, plan.designs, truth.true_rms, predicted_rms);
  // The readings the estimator saw, and the calibrated chain (in the world
  // frame, through the declared tracker pose the estimator knows).
  WriteTrackerReadingsFile(context, name, data);
  PublishCalibratedGeometry(context, name, c.robot, after, sensor.X_WS_declared, cell.X_WB());
  world.ResetToHome();
  context.world().Forward();
  context.Servo(c.robot).HoldCurrent(world);
}

}  // namespace testbed::runner
