#pragma once
// Inverse kinematics on the project's KinematicChain: damped least squares
// with joint limits and seeded random restarts. Seed 001 gives the planning
// task as end-effector points; the planner needs them as joint vectors.

#include <functional>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/kinematics/kinematic_chain.h"

namespace testbed::planning {

struct IkOptions {
  int max_iterations = 300;    ///< per attempt
  int max_restarts = 30;       ///< random restarts after the seed attempt
  double damping = 0.05;       ///< λ of (J Jᵀ + λ² I)⁻¹ (m, rad)
  double max_step_rad = 0.25;  ///< largest joint change per iteration (∞-norm)
  double position_tolerance_m = 1e-6;
  double orientation_tolerance_rad = 1e-5;
  bool position_only = false;  ///< ignore the target orientation

  bool IsValid(std::string* why) const;
};

struct IkResult {
  bool success = false;
  Eigen::VectorXd q;              ///< solution (or best attempt) within the limits
  double position_error_m = 0.0;  ///< of q
  double orientation_error_rad = 0.0;
  int attempts = 0;     ///< 1 + restarts used
  std::string message;  ///< why it failed, with the best residual
};

/// Accepts or rejects a converged solution (e.g. collision-free).
using IkAcceptFn = std::function<bool(const Eigen::VectorXd&)>;

/// Solves X_WT(q) = X_target by damped least squares,
///   Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e,  e = [p* − p; log(R* Rᵀ)],
/// clamping q to [q_min, q_max] after each step. The first attempt starts at
/// `q_seed`; later ones at uniform random points inside the limits drawn from
/// `rng`. A target no attempt reaches is a failure with the best residual in
/// `message` (the caller turns it into an error).
IkResult SolveIk(const models::KinematicChain& chain, const Eigen::VectorXd& q_min,
                 const Eigen::VectorXd& q_max, const Eigen::Isometry3d& X_WT_target,
                 const Eigen::VectorXd& q_seed, std::mt19937_64& rng, const IkOptions& options = {},
                 const IkAcceptFn& accept = {});

}  // namespace testbed::planning
