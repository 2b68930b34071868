#pragma once
// Inverse velocity kinematics under joint-velocity bounds, with two task
// priorities: the platform's translation first, its rotation in what is left.
// A joint whose share of the solution would leave its bounds is fixed at the
// bound and the rest is solved again without it (the saturation in the null
// space of Flacco, De Luca and Khatib, "Motion control of redundant robots
// under joint constraints: saturation in the null space", ICRA 2012). A plain
// J⁺ solution clamped joint by joint keeps only part of the requested motion
// once one joint is at its limit, and in a direction nobody asked for; this
// keeps as much of the translation as the free joints can give.
//
// Used for the safety guard's retreat: moving away from the head matters more
// than holding the platform's orientation, and the retreat must not be lost
// because the arm tracked the head to a joint limit.

#include <Eigen/Core>

#include "control/damped_least_squares.h"

namespace testbed::control {

class SaturatedResolver {
 public:
  /// `damping`: of each priority's least-squares solve, active only near a
  /// singular configuration (damped_least_squares.h); ε and λ_max in metres
  /// for the translation, radians for the rotation.
  explicit SaturatedResolver(int num_joints) : SaturatedResolver(num_joints, DampingOptions()) {}
  SaturatedResolver(int num_joints, DampingOptions damping);

  /// dq within [lower, upper] (per joint; lower ≤ 0 ≤ upper) that gives the
  /// linear velocity `v` as closely as the free joints can and, in what that
  /// leaves, the angular velocity `w`. `J` is the 6×n Jacobian (linear rows
  /// first). Returns the number of joints fixed at a bound.
  int Solve(const Eigen::Matrix<double, 6, Eigen::Dynamic>& J, const Eigen::Vector3d& v,
            const Eigen::Vector3d& w, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
            Eigen::VectorXd* dq) const;

 private:
  int n_;
  DampingOptions damping_;
};

}  // namespace testbed::control
