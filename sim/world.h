#pragma once
// The simulated world: owns the MuJoCo model and data of the *actual* robots
// (with whatever errors are injected into them) and steps them at a fixed
// timestep. Only sensors and scoring read it; estimators never do.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "models/kinematics/robot_description.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "sim/world_object.h"

namespace testbed::sim {

/// Where one robot of the catalog lives inside the loaded MuJoCo model.
struct RobotBinding {
  const models::RobotDescription* description = nullptr;
  std::vector<int> qpos_address;  ///< per chain joint, into mjData::qpos
  std::vector<int> dof_address;   ///< per chain joint, into qvel / qfrc
  std::vector<int> actuator_id;   ///< per chain joint, into mjData::ctrl
  int base_body = -1;
  int flange_site = -1;
  /// Elastic joints (a model built with a link-side hinge "<joint>_elastic"
  /// after each motor hinge, the spring between them): per chain joint, the
  /// link-side hinge's qpos / dof address; empty for a rigid robot. The
  /// encoders (qpos_address) read the motor side.
  std::vector<int> elastic_qpos_address;
  std::vector<int> elastic_dof_address;

  int num_joints() const { return static_cast<int>(qpos_address.size()); }
  bool elastic() const { return !elastic_qpos_address.empty(); }
};

class World {
 public:
  struct Options {
    /// MJCF of the scene; relative includes resolve against its directory.
    std::string mjcf_path;
    /// Physics timestep (s); overrides the file's <option timestep>.
    double timestep_s = 0.001;
    /// An mjtIntegrator overriding the file's <option integrator>; negative:
    /// the file's.
    int integrator = -1;
    /// Static objects added to the scene's worldbody.
    std::vector<WorldObject> objects;
    /// Robots besides the catalog's that the scene may hold (a user's own,
    /// from their description files); bound like the catalog's by their MJCF
    /// names. Each must outlive the world.
    std::vector<const models::RobotDescription*> robots;

    bool IsValid(std::string* why) const;
  };

  /// Loads the scene; throws MujocoError (bad file) or std::invalid_argument
  /// (bad options, object name clash).
  explicit World(const Options& options);

  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  /// Mutable access for error injection and sensors (sim/ only).
  mjModel* mutable_model() { return model_.get(); }
  mjData* mutable_data() { return data_.get(); }

  /// Robots of the catalog found in the model, in catalog order.
  const std::vector<RobotBinding>& robots() const { return robots_; }
  bool HasRobot(std::string_view name) const;
  /// Throws std::invalid_argument naming the robots present.
  const RobotBinding& Robot(std::string_view name) const;

  double time_s() const { return data_->time; }
  double timestep_s() const { return model_->opt.timestep; }

  /// Advances the physics by one timestep (mj_step), after the kinematics
  /// hooks.
  void Step() {
    RunKinematicsHooks();
    mj_step(model_.get(), data_.get());
  }
  /// Recomputes positions, velocities and sensors without advancing time
  /// (after the kinematics hooks).
  void Forward() {
    RunKinematicsHooks();
    mj_forward(model_.get(), data_.get());
  }
  /// Sim-side error injection that depends on the state (joint eccentricity,
  /// backlash: sim/joint_eccentricity.h) registers a hook here; every hook
  /// runs, in registration order, before each mj_step / mj_forward of Step,
  /// Forward, SetJointState and ResetToHome, and may rewrite model geometry
  /// from the current qpos / qvel.
  void AddKinematicsHook(std::function<void(World&)> hook) { hooks_.push_back(std::move(hook)); }

  Eigen::VectorXd JointPositions(const RobotBinding& robot) const;
  Eigen::VectorXd JointVelocities(const RobotBinding& robot) const;
  /// Non-allocating form for control loops: q and dq must be sized already.
  void ReadJointState(const RobotBinding& robot, Eigen::VectorXd* q, Eigen::VectorXd* dq) const;
  /// Sets joint positions (velocities to zero) and recomputes kinematics.
  /// Elastic joints are put at their static deflection under gravity (and
  /// the payload), the springs holding the links at rest.
  void SetJointState(const RobotBinding& robot, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& dq);
  /// Puts every robot at its catalog home pose, at rest.
  void ResetToHome();
  /// Writes actuator commands (N·m); MuJoCo clamps to ctrlrange.
  void SetTorques(const RobotBinding& robot, const Eigen::VectorXd& tau);

  /// Binds robot `name` to another description of the same MJCF names (the
  /// scenario's own, when it describes this model's arm: see
  /// runner/world/simulated_robot.h). Throws std::invalid_argument if the
  /// robot is absent or the names differ. `description` must outlive the
  /// world.
  void SetDescription(std::string_view name, const models::RobotDescription* description);

  /// True pose of the robot's base body / flange site in the world.
  Eigen::Isometry3d BasePose(const RobotBinding& robot) const;
  Eigen::Isometry3d FlangePose(const RobotBinding& robot) const;

 private:
  void BindRobots(const std::vector<const models::RobotDescription*>& own);
  void SettleElasticJoints(const RobotBinding& robot);
  void RunKinematicsHooks() {
    for (const auto& hook : hooks_) hook(*this);
  }

  MjModelPtr model_;
  MjDataPtr data_;
  std::vector<RobotBinding> robots_;
  std::vector<std::function<void(World&)>> hooks_;
};

}  // namespace testbed::sim
