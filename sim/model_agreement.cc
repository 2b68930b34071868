#include "sim/model_agreement.h"

#include <algorithm>
#include <random>

#include "mujoco_adapter/mujoco_handles.h"
#include "mujoco_adapter/mujoco_pose.h"

namespace testbed::sim {

double FlangeDisagreement_m(const mjModel* model, const RobotBinding& robot,
                            const models::RobotDescription& description, int samples) {
  if (description.num_joints() != robot.num_joints()) return 1e9;
  MjDataPtr scratch(mj_makeData(model));
  mjData* d = scratch.get();
  models::KinematicChain chain = description.chain;
  std::mt19937_64 rng(20241224);  // fixed: the same poses on every run
  double worst = 0.0;
  for (int s = 0; s < samples; ++s) {
    mj_resetData(model, d);
    Eigen::VectorXd q(robot.num_joints());
    for (int i = 0; i < robot.num_joints(); ++i) {
      std::uniform_real_distribution<double> u(description.q_min_rad[i], description.q_max_rad[i]);
      q[i] = u(rng);
      d->qpos[robot.qpos_address[static_cast<size_t>(i)]] = q[i];
    }
    mj_kinematics(model, d);
    const int b = robot.base_body, f = robot.flange_site;
    chain.set_base(PoseFromPosMat(d->xpos + 3 * b, d->xmat + 9 * b) * description.chain.X_WB());
    const Eigen::Vector3d p_site(d->site_xpos[3 * f], d->site_xpos[3 * f + 1],
                                 d->site_xpos[3 * f + 2]);
    worst = std::max(worst, (chain.ToolPose(q).translation() - p_site).norm());
  }
  return worst;
}

}  // namespace testbed::sim
