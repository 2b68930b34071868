#include "sim/mocap_body.h"

#include <stdexcept>

namespace testbed::sim {

MocapBody::MocapBody(const mjModel* model, const std::string& name) {
  body_ = mj_name2id(model, mjOBJ_BODY, name.c_str());
  if (body_ < 0) throw std::invalid_argument("no body '" + name + "' in the model");
  mocap_ = model->body_mocapid[body_];
  if (mocap_ < 0) throw std::invalid_argument("body '" + name + "' is not a mocap body");
}

void MocapBody::SetPose(mjData* data, const Eigen::Isometry3d& X_WB) const {
  const Eigen::Quaterniond q(X_WB.linear());
  for (int k = 0; k < 3; ++k) data->mocap_pos[3 * mocap_ + k] = X_WB.translation()[k];
  data->mocap_quat[4 * mocap_ + 0] = q.w();
  data->mocap_quat[4 * mocap_ + 1] = q.x();
  data->mocap_quat[4 * mocap_ + 2] = q.y();
  data->mocap_quat[4 * mocap_ + 3] = q.z();
}

Eigen::Isometry3d MocapBody::Pose(const mjData* data) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const mjtNum* p = data->mocap_pos + 3 * mocap_;
  const mjtNum* q = data->mocap_quat + 4 * mocap_;
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return X;
}

}  // namespace testbed::sim
