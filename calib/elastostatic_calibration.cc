#include "calib/elastostatic_calibration.h"

#include <algorithm>
#include <cmath>

#include "calib/gravity_load.h"
#include "calib/solver_summary.h"

namespace testbed::calib {
namespace {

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
                    const Eigen::VectorXd& pi, const std::vector<models::Payload>& payloads,
                    const std::vector<int>& payload_of, std::vector<PoseMeasurement>* data) {
  for (size_t i = 0; i < data->size(); ++i) {
    PoseMeasurement& m = (*data)[i];
    const models::Payload& p = payloads[static_cast<size_t>(payload_of[i])];
    for (int pass = 0; pass < 3; ++pass) {
      const Eigen::VectorXd q_link = m.q + model.Deflections(pi, &m.tau_Nm);
      m.tau_Nm = load.Torques(frame.chain, frame.g, p, q_link);
    }
  }
}

IdentificationResult IdentifyOrStop(const GeometricModel& model,
                                    const std::vector<PoseMeasurement>& data,
                                    const Eigen::VectorXd& start, const std::string& what) {
  IdentificationResult r = Identify(model, data, start, {});
  RequireConverged(r.solver, what);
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

}  // namespace

Eigen::VectorXd LoadModel::Torques(const models::KinematicChain& chain, const Eigen::Vector3d& g,
                                   const models::Payload& payload,
                                   const Eigen::VectorXd& q_link) const {
  std::vector<LinkMass> masses;
  for (size_t i = 0; i < links_.size(); ++i) {
    const models::BodyInertia b =
        i + 1 < links_.size() ? links_[i] : models::CombineWithPayload(links_[i], payload, X_LF_);
    masses.push_back({b.mass_kg, b.com_m});
  }
  return GravityLoadTorques(chain, masses, g, q_link);
}

std::vector<int> ObservableCompliantJoints(const LoadModel& load, const LoadFrame& nominal,
                                           const std::vector<models::Payload>& payloads,
                                           const std::vector<Eigen::VectorXd>& poses) {
  const int n = nominal.chain.num_joints();
  Eigen::VectorXd tau_max = Eigen::VectorXd::Zero(n);
  for (const Eigen::VectorXd& q : poses) {
    for (const models::Payload& p : payloads)
      tau_max = tau_max.cwiseMax(load.Torques(nominal.chain, nominal.g, p, q).cwiseAbs());
  }
  std::vector<int> out;
  for (int j = 0; j < n; ++j) {
    if (tau_max[j] > 1e-3 * tau_max.maxCoeff()) out.push_back(j);
  }
  return out;
}

ElastostaticSummary CalibrateElastostatic(const ComplianceReadings& readings,
                                          const GeometricModel& prior,
                                          const GeometricModel& geometric_prior,
                                          const LoadModel& load, const LoadFrame& nominal,
                                          const ElastostaticOptions& options) {
  ElastostaticSummary s{prior, {}, geometric_prior, {}, 0, 0, 0, 0, 0, readings};
  ComplianceReadings& data = s.readings;
  // The loads the estimator expects at the encoder angles, on its nominal
  // robot.
  for (size_t i = 0; i < data.identification.size(); ++i) {
    PoseMeasurement& m = data.identification[i];
    m.tau_Nm = load.Torques(nominal.chain, nominal.g,
                            options.payloads[static_cast<size_t>(data.payload_of[i])], m.q);
  }
  for (PoseMeasurement& m : data.validation)
    m.tau_Nm = load.Torques(nominal.chain, nominal.g, options.validation_payload, m.q);

  // Geometry and compliances together; then the loads again, on the
  // geometry just identified and at the link angles it predicts; then the
  // final fit.
  s.model.set_X_TB0(RegisterBase(prior, data.identification));
  const IdentificationResult first =
      IdentifyOrStop(s.model, data.identification, Eigen::VectorXd::Zero(s.model.num_parameters()),
                     "elastostatic identification");
  RefreshTorques(load, IdentifiedLoadFrame(s.model, first.pi, nominal), s.model, first.pi,
                 options.payloads, data.payload_of, &data.identification);
  s.fit = IdentifyOrStop(s.model, data.identification, first.pi,
                         "elastostatic identification (refreshed)");
  // The geometric-only model on the same readings.
  s.rigid.set_X_TB0(s.model.X_TB0());
  s.rigid_fit =
      IdentifyOrStop(s.rigid, data.identification, Eigen::VectorXd::Zero(s.rigid.num_parameters()),
                     "geometric identification (no compliance)");

  // Validation under the held-out payload: the load the user declares.
  const std::vector<models::Payload> validation_load = {options.validation_payload};
  const std::vector<int> all_validation(data.validation.size(), 0);
  RefreshTorques(load, IdentifiedLoadFrame(s.model, s.fit.pi, nominal), s.model, s.fit.pi,
                 validation_load, all_validation, &data.validation);
  s.position_rms_after_m = PositionRms(s.model, s.fit.pi, data.validation, true);
  s.position_rms_before_m = PositionRms(s.rigid, s.rigid_fit.pi, data.validation, false);
  double noise_sq = 0.0;
  int noise_n = 0;
  for (const PoseMeasurement& m : data.validation) {
    for (const Eigen::Matrix3d& cov : m.covariance_T) {
      noise_sq += cov.trace();
      ++noise_n;
    }
  }
  s.tracker_noise_rms_m = std::sqrt(noise_sq / noise_n);
  s.position_rms_fit_m = PositionRms(s.model, s.fit.pi, data.identification, true);
  s.condition_number = ScaledConditionNumber(s.model, data.identification, s.fit.pi);
  return s;
}

}  // namespace testbed::calib
