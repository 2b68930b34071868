#pragma once
// What the identification sees of one measured pose: the joint encoder
// values and the tracker's Cartesian readings of the reflectors, with their
// noise covariance (from the tracker's specification, not from the truth).

#include <vector>

#include <Eigen/Core>

namespace testbed::calib {

struct PoseMeasurement {
  Eigen::VectorXd q;                          ///< joint encoder values (rad)
  std::vector<int> reflectors;                ///< which reflectors were read
  std::vector<Eigen::Vector3d> p_T;           ///< readings in the tracker frame (m)
  std::vector<Eigen::Matrix3d> covariance_T;  ///< per reading (m²)
  /// Load torque about each joint while the pose was read (N·m, what the
  /// estimator computes from its nominal model and the known payload: the
  /// negative of the gravity torques); empty: not modelled.
  Eigen::VectorXd tau_Nm;
};

/// Reflector readings per pose, on average (0 for no pose).
inline double ReadingsPerPose(const std::vector<PoseMeasurement>& poses) {
  size_t readings = 0;
  for (const PoseMeasurement& m : poses) readings += m.reflectors.size();
  return poses.empty() ? 0.0 : static_cast<double>(readings) / static_cast<double>(poses.size());
}

}  // namespace testbed::calib
