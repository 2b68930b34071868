#include "planning/inverse_kinematics.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace testbed::planning {
namespace {

// e = [p* − p; ω] with ω the rotation vector of R* Rᵀ (in W).
Eigen::Matrix<double, 6, 1> PoseError(const Eigen::Isometry3d& X_target,
                                      const Eigen::Isometry3d& X) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = X_target.translation() - X.translation();
  const Eigen::AngleAxisd aa(X_target.linear() * X.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

}  // namespace

bool IkOptions::IsValid(std::string* why) const {
  if (max_iterations < 1 || max_restarts < 0) {
    *why = "max_iterations must be ≥ 1 and max_restarts ≥ 0";
    return false;
  }
  if (!(damping > 0.0) || !(max_step_rad > 0.0) || !(position_tolerance_m > 0.0) ||
      !(orientation_tolerance_rad > 0.0)) {
    *why = "damping, max_step_rad and the tolerances must be positive";
    return false;
  }
  return true;
}

IkResult SolveIk(const models::KinematicChain& chain, const Eigen::VectorXd& q_min,
                 const Eigen::VectorXd& q_max, const Eigen::Isometry3d& X_WT_target,
                 const Eigen::VectorXd& q_seed, std::mt19937_64& rng, const IkOptions& options,
                 const IkAcceptFn& accept) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("SolveIk: " + why);
  const int n = chain.num_joints();
  if (q_min.size() != n || q_max.size() != n || q_seed.size() != n) {
    throw std::invalid_argument("SolveIk: limits and seed must have " + std::to_string(n) +
                                " entries");
  }
  models::ChainData data = chain.MakeData();
  const int rows = options.position_only ? 3 : 6;
  IkResult best;
  best.q = q_seed.cwiseMax(q_min).cwiseMin(q_max);
  double best_cost = std::numeric_limits<double>::infinity();
  int rejected = 0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  for (int attempt = 0; attempt <= options.max_restarts; ++attempt) {
    Eigen::VectorXd q(n);
    if (attempt == 0) {
      q = best.q;
    } else {
      for (int i = 0; i < n; ++i) q[i] = q_min[i] + unit(rng) * (q_max[i] - q_min[i]);
    }
    double pos_err = 0.0, rot_err = 0.0;
    for (int it = 0; it < options.max_iterations; ++it) {
      chain.Jacobian(q, &data);
      const Eigen::Matrix<double, 6, 1> e = PoseError(X_WT_target, data.X_WT);
      pos_err = e.head<3>().norm();
      rot_err = e.tail<3>().norm();
      if (pos_err < options.position_tolerance_m &&
          (options.position_only || rot_err < options.orientation_tolerance_rad)) {
        break;
      }
      const Eigen::MatrixXd J = data.J_WT.topRows(rows);
      const Eigen::MatrixXd A = J * J.transpose() + options.damping * options.damping *
                                                        Eigen::MatrixXd::Identity(rows, rows);
      Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e.head(rows));
      const double step = dq.cwiseAbs().maxCoeff();
      if (step > options.max_step_rad) dq *= options.max_step_rad / step;
      q = (q + dq).cwiseMax(q_min).cwiseMin(q_max);
    }
    chain.ForwardKinematics(q, &data);
    const Eigen::Matrix<double, 6, 1> e = PoseError(X_WT_target, data.X_WT);
    pos_err = e.head<3>().norm();
    rot_err = options.position_only ? 0.0 : e.tail<3>().norm();
    const bool converged = pos_err < options.position_tolerance_m &&
                           (options.position_only || rot_err < options.orientation_tolerance_rad);
    const bool accepted = converged && (!accept || accept(q));
    if (converged && !accepted) ++rejected;
    const double cost = pos_err + 0.1 * rot_err;
    if (accepted || (!best.success && cost < best_cost)) {
      best_cost = cost;
      best.q = q;
      best.position_error_m = pos_err;
      best.orientation_error_rad = rot_err;
    }
    best.attempts = attempt + 1;
    if (accepted) {
      best.success = true;
      best.message.clear();
      return best;
    }
  }
  char buf[256];
  std::snprintf(
      buf, sizeof(buf),
      "no IK solution after %d attempts: best position error %.2f mm, orientation error "
      "%.3f deg%s",
      best.attempts, 1e3 * best.position_error_m, best.orientation_error_rad * 180.0 / M_PI,
      rejected > 0
          ? (", " + std::to_string(rejected) + " converged solutions rejected (in collision)")
                .c_str()
          : " (target unreachable within the joint limits)");
  best.message = buf;
  return best;
}

}  // namespace testbed::planning
