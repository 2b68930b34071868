#include "sim/actual_geometry.h"
#include "mujoco_adapter/mujoco_pose.h"

#include <stdexcept>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::sim {
namespace {

void WritePose(const Eigen::Isometry3d& X, mjtNum* pos, mjtNum* quat) {
  const Eigen::Quaterniond q(X.linear());
  for (int i = 0; i < 3; ++i) pos[i] = X.translation()[i];
  quat[0] = q.w();
  quat[1] = q.x();
  quat[2] = q.y();
  quat[3] = q.z();
}

}  // namespace

void ApplyActualGeometry(World& world, const RobotBinding& robot, const ActualGeometry& actual) {
  mjModel* m = world.mutable_model();
  const models::KinematicChain& nominal = robot.description->chain;
  const models::KinematicChain& chain = actual.chain;
  const int n = robot.num_joints();
  if (chain.num_joints() != n) {
    throw std::invalid_argument("actual geometry has " + std::to_string(chain.num_joints()) +
                                " joints, robot " + robot.description->name + " has " +
                                std::to_string(n));
  }
  // Bodies of the chain's links, from the hinges.
  std::vector<int> link_body;
  for (int i = 0; i < n; ++i) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, robot.description->joint_names[i].c_str());
    link_body.push_back(m->jnt_bodyid[joint]);
  }
  // Sites of the last link keep their pose relative to the flange.
  const int last = link_body.back();
  const Eigen::Isometry3d X_L_flange_nominal = nominal.after_joint(n - 1) * nominal.X_NT();
  const Eigen::Isometry3d X_L_flange_actual = chain.after_joint(n - 1) * chain.X_NT();
  for (int s = 0; s < m->nsite; ++s) {
    if (m->site_bodyid[s] != last) continue;
    Eigen::Isometry3d X_F_site =
        X_L_flange_nominal.inverse() * PoseFromPosQuat(m->site_pos + 3 * s, m->site_quat + 4 * s);
    for (const auto& [site, offset] : actual.site_offsets_F) {
      if (site == s) X_F_site.translation() += offset;
    }
    WritePose(X_L_flange_actual * X_F_site, m->site_pos + 3 * s, m->site_quat + 4 * s);
  }
  WritePose(PoseFromPosQuat(m->body_pos + 3 * robot.base_body, m->body_quat + 4 * robot.base_body) *
                chain.X_WB(),
            m->body_pos + 3 * robot.base_body, m->body_quat + 4 * robot.base_body);
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d P =
        (i == 0 ? Eigen::Isometry3d::Identity() : chain.after_joint(i - 1)) *
        chain.before_joint(i) * models::RotZ(chain.theta_offset(i));
    WritePose(P, m->body_pos + 3 * link_body[static_cast<size_t>(i)],
              m->body_quat + 4 * link_body[static_cast<size_t>(i)]);
  }
  world.Forward();
}

}  // namespace testbed::sim
