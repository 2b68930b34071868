#pragma once
// The load torques gravity puts on each joint of a serial chain, computed on
// any kinematic chain (nominal or identified) from the links' masses and
// centres of mass: τ_j = z_j · Σ_{i ≥ j} (c_i − o_j) × m_i·g. Elastostatic
// calibration evaluates the load on the identified geometry, so that the
// axis positions the geometric errors move do not bias the compliances.

#include <vector>

#include <Eigen/Core>

#include "models/kinematics/kinematic_chain.h"

namespace testbed::calib {

/// Mass and centre of mass of one link in its moving frame (the frame of
/// joint i turned by q_i + θ0_i: X_WJ_i · Rz(q_i + θ0_i)).
struct LinkMass {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
};

/// Torque gravity `g_W` (m/s², in the chain's world frame) exerts about each
/// joint at q (N·m): the negative of the torques that hold the arm.
Eigen::VectorXd GravityLoadTorques(const models::KinematicChain& chain,
                                   const std::vector<LinkMass>& links, const Eigen::Vector3d& g_W,
                                   const Eigen::VectorXd& q);

}  // namespace testbed::calib
