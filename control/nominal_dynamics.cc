#include "control/nominal_dynamics.h"

#include <stdexcept>

namespace testbed::control {

NominalDynamics::NominalDynamics(const std::string& mjcf_path,
                                 const models::RobotDescription& robot)
    : model_(sim::LoadModel(mjcf_path)) {
  // Free-space inverse dynamics: contacts of the nominal model must not leak
  // into the feedforward torque.
  model_->opt.disableflags |= mjDSBL_CONTACT;
  data_.reset(mj_makeData(model_.get()));
  for (const std::string& name : robot.joint_names) {
    const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str());
    if (joint < 0) {
      throw std::invalid_argument(mjcf_path + " has no joint '" + name + "' of robot " +
                                  robot.name);
    }
    qpos_address_.push_back(model_->jnt_qposadr[joint]);
    dof_address_.push_back(model_->jnt_dofadr[joint]);
  }
}

void NominalDynamics::InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                      const Eigen::VectorXd& ddq, Eigen::VectorXd* tau) {
  for (int i = 0; i < num_joints(); ++i) {
    data_->qpos[qpos_address_[i]] = q[i];
    data_->qvel[dof_address_[i]] = dq[i];
    data_->qacc[dof_address_[i]] = ddq[i];
  }
  mj_inverse(model_.get(), data_.get());
  for (int i = 0; i < num_joints(); ++i) (*tau)[i] = data_->qfrc_inverse[dof_address_[i]];
}

void NominalDynamics::BiasTorques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                  Eigen::VectorXd* tau) {
  for (int i = 0; i < num_joints(); ++i) data_->qacc[dof_address_[i]] = 0.0;
  for (int i = 0; i < num_joints(); ++i) {
    data_->qpos[qpos_address_[i]] = q[i];
    data_->qvel[dof_address_[i]] = dq[i];
  }
  mj_inverse(model_.get(), data_.get());
  for (int i = 0; i < num_joints(); ++i) (*tau)[i] = data_->qfrc_inverse[dof_address_[i]];
}

}  // namespace testbed::control
