#include "control/nominal_dynamics.h"

#include <stdexcept>

namespace testbed::control {

NominalDynamics::NominalDynamics(const std::string& mjcf_path)
    : mjcf_path_(mjcf_path), model_(sim::LoadModel(mjcf_path)) {
  // Free-space rigid-body inverse dynamics: contacts and joint-limit forces
  // of the nominal model must not leak into the feedforward torque (nor
  // couple one arm's rows to another's), and its sensors (the ToF
  // rangefinders cast rays through the whole scene) have no say in it.
  model_->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_SENSOR;
  // Tendons (their passive forces need tendon velocities) and equality-
  // coupled joints keep MuJoCo's whole inverse pipeline.
  rigid_body_only_ = model_->ntendon == 0 && model_->neq == 0;
  data_.reset(mj_makeData(model_.get()));
}

int NominalDynamics::AddArm(const models::RobotDescription& robot) {
  Arm a;
  for (const std::string& name : robot.joint_names) {
    const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str());
    if (joint < 0) {
      throw std::invalid_argument(mjcf_path_ + " has no joint '" + name + "' of robot " +
                                  robot.name);
    }
    a.qpos_address.push_back(model_->jnt_qposadr[joint]);
    a.dof_address.push_back(model_->jnt_dofadr[joint]);
  }
  arms_.push_back(std::move(a));
  return num_arms() - 1;
}

const NominalDynamics::Arm& NominalDynamics::arm(int index) const {
  if (index < 0 || index >= num_arms())
    throw std::out_of_range("NominalDynamics: no arm " + std::to_string(index));
  return arms_[static_cast<size_t>(index)];
}

int NominalDynamics::num_joints(int index) const {
  return static_cast<int>(arm(index).dof_address.size());
}

void NominalDynamics::SetMotion(int index, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                const Eigen::VectorXd& ddq) {
  const Arm& a = arm(index);
  for (size_t i = 0; i < a.dof_address.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    data_->qpos[a.qpos_address[i]] = q[k];
    data_->qvel[a.dof_address[i]] = dq[k];
    data_->qacc[a.dof_address[i]] = ddq[k];
  }
}

void NominalDynamics::Solve() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  if (!rigid_body_only_) {
    mj_inverse(m, d);
    return;
  }
  // What mj_inverse computes for a model without tendons, equalities or
  // (disabled) constraints, without the stages the torque does not use: the
  // mass matrix and its factorisation, cameras and lights, collision, the
  // constraint rows and the second, acceleration-free RNE pass for
  // qfrc_bias. τ = RNE(q, dq, ddq) + armature·ddq − passive.
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mj_passive(m, d);
  mj_rne(m, d, 1, d->qfrc_inverse);
  for (int i = 0; i < m->nv; ++i) {
    d->qfrc_inverse[i] += m->dof_armature[i] * d->qacc[i] - d->qfrc_passive[i];
  }
}

void NominalDynamics::Torques(int index, Eigen::VectorXd* tau) const {
  const Arm& a = arm(index);
  for (size_t i = 0; i < a.dof_address.size(); ++i)
    (*tau)[static_cast<Eigen::Index>(i)] = data_->qfrc_inverse[a.dof_address[i]];
}

void NominalDynamics::InverseDynamics(int index, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                                      Eigen::VectorXd* tau) {
  SetMotion(index, q, dq, ddq);
  Solve();
  Torques(index, tau);
}

}  // namespace testbed::control
