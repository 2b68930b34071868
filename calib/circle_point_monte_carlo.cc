#include "calib/circle_point_monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>

namespace testbed::calib {

ReadingNoise DatasheetNoise(const models::LaserTrackerOptions& spec) {
  return [spec](const Eigen::Vector3d& p_S, std::mt19937_64& rng) {
    const Eigen::Matrix3d L = models::CartesianCovariance(spec, p_S).llt().matrixL();
    std::normal_distribution<double> unit(0.0, 1.0);
    const double a = unit(rng), b = unit(rng), c = unit(rng);
    return Eigen::Vector3d(p_S + L * Eigen::Vector3d(a, b, c));
  };
}

std::vector<double> TableRowSigmas(const CirclePointResult& result,
                                   const std::vector<JointSweep>& sweeps,
                                   const std::vector<Eigen::Vector3d>& nest_nominal_B,
                                   const Eigen::Isometry3d& X_MB,
                                   const models::KinematicChain& nominal, const ReadingNoise& noise,
                                   const TableMonteCarloOptions& options, std::mt19937_64& rng) {
  // Sums of deviations from the model's own table, not of the values: a row
  // of 335 mm with a spread of microns would otherwise lose its σ to
  // cancellation in Σx² − (Σx)²/n.
  const std::vector<TableRow> reference = Table3Rows(result.model.chain);
  const size_t rows = reference.size();
  std::vector<double> sum(rows, 0.0), sum2(rows, 0.0);
  for (int t = 0; t < options.trials; ++t) {
    std::vector<JointSweep> synthetic = sweeps;
    for (JointSweep& s : synthetic) {
      const std::vector<Eigen::Vector3d> model =
          ModelPoints(result.model.chain, s.q, result.reflector_F);
      for (size_t k = 0; k < model.size(); ++k) s.p_M[k] = noise(model[k], rng);
    }
    std::vector<Eigen::Vector3d> nests;
    for (const Eigen::Vector3d& p : nest_nominal_B) {
      const Eigen::Vector3d exact = X_MB * p;
      nests.push_back(exact + (noise(exact, rng) - exact) / std::sqrt(options.nest_readings));
    }
    const CirclePointResult trial = AnalyseCirclePoint(
        synthetic, FitFrameFromPoints(nest_nominal_B, nests), nominal, options.fit);
    for (size_t j = 0; j < trial.circles.size(); ++j) {
      RequireConverged(trial.circles[j].solver,
                       "the Monte Carlo circle fit of joint " + std::to_string(j + 1));
    }
    const std::vector<TableRow> table = Table3Rows(trial.model.chain);
    for (size_t k = 0; k < rows; ++k) {
      const double deviation = table[k].value - reference[k].value;
      sum[k] += deviation;
      sum2[k] += deviation * deviation;
    }
  }
  const double m = options.trials;
  std::vector<double> sigma(rows, 0.0);
  for (size_t k = 0; k < rows; ++k) {
    sigma[k] = std::sqrt(std::max(0.0, sum2[k] / m - (sum[k] / m) * (sum[k] / m)) * m /
                         std::max(1.0, m - 1));
  }
  return sigma;
}

}  // namespace testbed::calib
