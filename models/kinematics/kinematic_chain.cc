#include "models/kinematics/kinematic_chain.h"

#include <stdexcept>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::models {
namespace {

// Split A_i = before · Rz(θ) · after so that FK costs one z-rotation per joint.
void SplitJoint(const JointGeometry& j, Eigen::Isometry3d* before, Eigen::Isometry3d* after) {
  switch (j.convention) {
    case JointConvention::kDenavitHartenberg:
      *before = Eigen::Isometry3d::Identity();
      *after = TransZ(j.d_m) * TransX(j.a_m) * RotX(j.alpha_rad);
      return;
    case JointConvention::kModifiedDenavitHartenberg:
      *before = RotX(j.alpha_rad) * TransX(j.a_m);
      *after = TransZ(j.d_m);
      return;
    case JointConvention::kHayati:
      // Tz(d) commutes with Rz(θ), so it can move behind the rotation.
      *before = Eigen::Isometry3d::Identity();
      *after = TransZ(j.d_m) * TransX(j.a_m) * RotX(j.alpha_rad) * RotY(j.beta_rad);
      return;
  }
  throw std::invalid_argument("unknown joint convention");
}

// Rz(θ) applied on the right, without building a full 4×4 product.
Eigen::Isometry3d TimesRotZ(const Eigen::Isometry3d& X, double theta) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  Eigen::Isometry3d out = X;
  out.linear().col(0) = c * X.linear().col(0) + s * X.linear().col(1);
  out.linear().col(1) = -s * X.linear().col(0) + c * X.linear().col(1);
  return out;
}

}  // namespace

Eigen::Isometry3d JointTransform(const JointGeometry& joint, double q_rad) {
  Eigen::Isometry3d before;
  Eigen::Isometry3d after;
  SplitJoint(joint, &before, &after);
  return TimesRotZ(before, q_rad + joint.theta_offset_rad) * after;
}

KinematicChain::KinematicChain(std::vector<JointGeometry> joints, const Eigen::Isometry3d& X_WB,
                               const Eigen::Isometry3d& X_NT)
    : joints_(std::move(joints)), X_WB_(X_WB), X_NT_(X_NT) {
  before_.resize(joints_.size());
  after_.resize(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    SplitJoint(joints_[i], &before_[i], &after_[i]);
    theta_offset_.push_back(joints_[i].theta_offset_rad);
  }
}

KinematicChain KinematicChain::FromTransforms(std::vector<Eigen::Isometry3d> before,
                                              std::vector<Eigen::Isometry3d> after,
                                              std::vector<double> theta_offset_rad,
                                              const Eigen::Isometry3d& X_WB,
                                              const Eigen::Isometry3d& X_NT) {
  if (before.size() != after.size() || before.size() != theta_offset_rad.size()) {
    throw std::invalid_argument("FromTransforms: before, after and theta_offset sizes differ");
  }
  KinematicChain chain({}, X_WB, X_NT);
  chain.before_ = std::move(before);
  chain.after_ = std::move(after);
  chain.theta_offset_ = std::move(theta_offset_rad);
  return chain;
}

ChainData KinematicChain::MakeData() const {
  ChainData data;
  data.X_WJ.assign(before_.size(), Eigen::Isometry3d::Identity());
  data.J_WT.setZero(6, num_joints());
  return data;
}

void KinematicChain::ForwardKinematics(const Eigen::VectorXd& q, ChainData* data) const {
  if (q.size() != num_joints()) {
    throw std::invalid_argument("ForwardKinematics: q has " + std::to_string(q.size()) +
                                " entries, chain has " + std::to_string(num_joints()) + " joints");
  }
  Eigen::Isometry3d X = X_WB_;
  for (int i = 0; i < num_joints(); ++i) {
    X = X * before_[i];
    data->X_WJ[i] = X;
    X = TimesRotZ(X, q[i] + theta_offset_[i]) * after_[i];
  }
  data->X_WT = X * X_NT_;
}

void KinematicChain::Jacobian(const Eigen::VectorXd& q, ChainData* data) const {
  ForwardKinematics(q, data);
  const Eigen::Vector3d p_WT = data->X_WT.translation();
  for (int i = 0; i < num_joints(); ++i) {
    const Eigen::Vector3d z = data->X_WJ[i].linear().col(2);
    const Eigen::Vector3d r = p_WT - data->X_WJ[i].translation();
    data->J_WT.block<3, 1>(0, i) = z.cross(r);
    data->J_WT.block<3, 1>(3, i) = z;
  }
}

Eigen::Isometry3d KinematicChain::ToolPose(const Eigen::VectorXd& q) const {
  ChainData data = MakeData();
  ForwardKinematics(q, &data);
  return data.X_WT;
}

}  // namespace testbed::models
