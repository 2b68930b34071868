#pragma once
// One robot (or one arm of the YuMi) as the algorithms know it: the nominal
// kinematic chain, limits, home pose, servo gains and the names that tie it to
// the MJCF models. Filled from a description file (models/robots/*.yaml) by
// models/description/robot_file.h; this header is Eigen only.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/kinematics/kinematic_chain.h"

namespace testbed::models {

/// A controller's joint-angle convention: table angle θ_i = sign_i · A_i +
/// offset_i for the controller's angle A_i (e.g. KUKA's A2 = −θ2).
struct ControllerAngles {
  Eigen::VectorXd sign;        ///< +1 or −1 per joint
  Eigen::VectorXd offset_rad;  ///< per joint

  /// Table angles of controller angles `A_rad`.
  Eigen::VectorXd ToTable(const Eigen::VectorXd& A_rad) const {
    return sign.cwiseProduct(A_rad) + offset_rad;
  }
};

struct RobotDescription {
  std::string name;         ///< e.g. "panda", "kr5", "yumi_right"
  std::string source_file;  ///< the description file it was read from
  /// Nominal chain; its base frame is the MJCF body `base_body`.
  KinematicChain chain{std::vector<JointGeometry>{}};
  std::string base_body;                    ///< MJCF body of the chain's base frame
  std::string flange_site;                  ///< MJCF site at the tool frame
  std::vector<std::string> link_bodies;     ///< MJCF bodies moved by each joint, chain order
  std::vector<std::string> joint_names;     ///< MJCF hinges, in chain order
  std::vector<std::string> actuator_names;  ///< MJCF torque motors, chain order
  /// MJCF files (relative to models/) that hold this robot.
  std::vector<std::string> model_files;
  Eigen::VectorXd q_min_rad;
  Eigen::VectorXd q_max_rad;
  Eigen::VectorXd dq_max_rad_s;
  Eigen::VectorXd ddq_max_rad_s2;
  Eigen::VectorXd tau_max_Nm;
  /// A collision-free rest pose inside the limits, where runs start.
  Eigen::VectorXd q_home_rad;
  /// Joint-space PD gains of the servo loop at 1 kHz.
  Eigen::VectorXd kp_Nm_per_rad;
  Eigen::VectorXd kd_Nms_per_rad;
  /// MJCF sites of the laser-tracker reflectors on the last link (may be empty).
  std::vector<std::string> reflector_sites;
  /// For an MJCF generated from the description (models/description/mjcf_writer.h),
  /// all optional: each reflector site's position in the tool frame (m),
  /// the links' capsule radius (m; 0: the writer's rule) and masses (kg;
  /// empty: the writer's estimate).
  std::vector<Eigen::Vector3d> reflector_positions_m;
  double link_radius_m = 0.0;
  Eigen::VectorXd link_masses_kg;
  /// Named controller angle conventions (may be empty).
  std::map<std::string, ControllerAngles> controller_angles;

  int num_joints() const { return chain.num_joints(); }
};

}  // namespace testbed::models
