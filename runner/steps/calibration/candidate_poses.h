#pragma once
// Candidate measurement poses for geometric calibration, screened on the
// estimator's side: within the joint limits (with a margin), free of
// collisions with the world and between non-adjacent links, and predicted
// visible to the tracker — all on the NOMINAL model and the tracker pose the
// operator wrote down, never on the simulated truth.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/geometric_model.h"
#include "models/kinematics/robot_description.h"
#include "sim/laser_tracker.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "runner/steps/calibration/reflector_reading.h"
#include "sim/world_object.h"

namespace testbed::runner {

struct CandidatePose {
  Eigen::VectorXd q;
  std::vector<int> visible_reflectors;  ///< predicted visible (indices into the used set)
};

struct CandidateStats {
  int drawn = 0;
  int colliding = 0;
  int invisible = 0;
};

/// The estimator's view of the cell: the nominal MJCF (plus the scenario's
/// objects), the robot's nominal reflector positions and the declared tracker.
class NominalCell {
 public:
  NominalCell(const std::string& mjcf_path, const std::vector<sim::WorldObject>& objects,
              const models::RobotDescription& robot, int num_reflectors,
              const Eigen::Isometry3d& X_WS_declared, const sim::LaserTrackerOptions& tracker_spec);

  void set_reflector_reading(ReflectorReading reading) { reflector_reading_ = reading; }

  /// Nominal reflector positions in the flange frame.
  const std::vector<Eigen::Vector3d>& reflectors_F() const { return reflectors_F_; }
  /// Nominal base pose in the world.
  const Eigen::Isometry3d& X_WB() const { return X_WB_; }
  /// The nominal position of any site on the robot's last link in the
  /// flange frame (the design the estimator knows: a reflector or a target
  /// placed elsewhere than robot.reflector_sites); throws on an unknown site.
  Eigen::Vector3d SiteInFlange(const std::string& site);

  /// True if q collides (robot vs world, or links three or more apart).
  bool Collides(const Eigen::VectorXd& q);
  /// Reflectors predicted visible from the declared tracker pose at q.
  std::vector<int> PredictVisible(const Eigen::VectorXd& q);

  /// Draws random poses until `count` usable ones are found (or `max_draws`
  /// were tried); counts the rejected ones.
  std::vector<CandidatePose> Draw(int count, int max_draws, double joint_margin_rad,
                                  std::mt19937_64& rng, CandidateStats* stats);
  /// As above, uniform in the box [lo, hi] (joint angles, rad) instead of
  /// the joint limits.
  std::vector<CandidatePose> Draw(int count, int max_draws, const Eigen::VectorXd& lo,
                                  const Eigen::VectorXd& hi, std::mt19937_64& rng,
                                  CandidateStats* stats);

 private:
  void SetQ(const Eigen::VectorXd& q);

  const models::RobotDescription& robot_;
  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
  std::vector<int> qpos_address_;
  std::vector<int> reflector_sites_;
  std::vector<int> link_of_body_;  ///< chain link index of each body, −1 for others
  std::vector<Eigen::Vector3d> reflectors_F_;
  ReflectorReading reflector_reading_ = ReflectorReading::kAllVisible;
  Eigen::Isometry3d X_WB_;
  Eigen::Isometry3d X_WS_declared_;
  sim::LaserTrackerOptions tracker_spec_;
};

/// The identification Jacobian of `model` at a candidate's predicted-visible
/// readings (at zero parameter deviations), whitened by the tracker's
/// specified covariance if `whiten`; `tau`: the load torques the estimator
/// expects there (compliances), or nullptr.
Eigen::MatrixXd CandidateJacobian(const calib::GeometricModel& model, const CandidatePose& c,
                                  const sim::LaserTrackerOptions& spec, bool whiten,
                                  const Eigen::VectorXd* tau = nullptr);

}  // namespace testbed::runner
