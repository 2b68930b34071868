#include "calib/circle_point_pipeline.h"

#include <stdexcept>
#include <string>

#include "calib/solver_summary.h"

namespace testbed::calib {
namespace {

Eigen::Vector3d Mean(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

CirclePointCriterion Criterion(const std::vector<Eigen::VectorXd>& q,
                               const std::vector<Eigen::Vector3d>& p_M,
                               const models::KinematicChain& nominal_M,
                               const Eigen::Vector3d& reflector_nominal_F,
                               const CirclePointResult& result) {
  CirclePointCriterion c;
  c.nominal_M = ModelPoints(nominal_M, q, reflector_nominal_F);
  c.cp_M = ModelPoints(result.model.chain, q, result.reflector_F);
  c.nominal = PairwiseDistanceErrors(p_M, c.nominal_M);
  c.cp = PairwiseDistanceErrors(p_M, c.cp_M);
  return c;
}

void Concatenate(const std::vector<JointSweep>& sweeps, std::vector<Eigen::VectorXd>* q,
                 std::vector<Eigen::Vector3d>* p_M) {
  for (const JointSweep& s : sweeps) {
    q->insert(q->end(), s.q.begin(), s.q.end());
    p_M->insert(p_M->end(), s.p_M.begin(), s.p_M.end());
  }
}

}  // namespace

CirclePointSummary CalibrateCirclePoint(const CirclePointReadings& readings,
                                        const models::KinematicChain& nominal,
                                        const CirclePointOptions& options, std::mt19937_64& rng) {
  if (readings.nests.size() != options.nest_nominal_B.size()) {
    throw std::invalid_argument("the readings hold " + std::to_string(readings.nests.size()) +
                                " base nests, the options " +
                                std::to_string(options.nest_nominal_B.size()));
  }
  CirclePointSummary s;
  std::vector<Eigen::Vector3d> nests_M;
  for (const std::vector<Eigen::Vector3d>& nest : readings.nests) {
    if (nest.empty()) throw std::invalid_argument("a base nest has no reading");
    nests_M.push_back(Mean(nest));
  }
  s.X_MB = FitFrameFromPoints(options.nest_nominal_B, nests_M);
  s.result = AnalyseCirclePoint(readings.sweeps, s.X_MB, nominal, options.fit);
  for (size_t j = 0; j < s.result.circles.size(); ++j) {
    RequireConverged(s.result.circles[j].solver,
                     "the circle fit of joint " + std::to_string(j + 1));
    s.ill_conditioned_circles += s.result.circles[j].status != CircleFit::Status::kOk;
  }
  // The "before" model: the nominal chain based at X_MB.
  models::KinematicChain nominal_M = nominal;
  nominal_M.set_base(s.X_MB);
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> p_M;
  Concatenate(readings.sweeps, &q, &p_M);
  s.in_sample = Criterion(q, p_M, nominal_M, options.reflector_nominal_F, s.result);
  if (!readings.validation.empty()) {
    q.clear();
    p_M.clear();
    Concatenate(readings.validation, &q, &p_M);
    if (p_M.size() < 2) {
      throw std::invalid_argument("the hold-out sweeps hold " + std::to_string(p_M.size()) +
                                  " readings, too few for a pair distance");
    }
    s.validation = Criterion(q, p_M, nominal_M, options.reflector_nominal_F, s.result);
  }
  if (readings.workspace.q.size() >= 2) {
    s.workspace = Criterion(readings.workspace.q, readings.workspace.p_M, nominal_M,
                            options.reflector_nominal_F, s.result);
  }
  s.rows = Table3Rows(s.result.model.chain);
  if (options.monte_carlo_trials > 0) {
    TableMonteCarloOptions mc;
    mc.trials = options.monte_carlo_trials;
    mc.nest_readings = options.monte_carlo_nest_readings;
    mc.fit = options.fit;
    s.row_sigma = TableRowSigmas(s.result, readings.sweeps, options.nest_nominal_B, s.X_MB, nominal,
                                 options.noise, mc, rng);
  }
  return s;
}

}  // namespace testbed::calib
