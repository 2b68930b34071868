#include "calib/gravity_load.h"

#include <stdexcept>
#include <string>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::calib {

Eigen::VectorXd GravityLoadTorques(const models::KinematicChain& chain,
                                   const std::vector<LinkMass>& links, const Eigen::Vector3d& g_W,
                                   const Eigen::VectorXd& q) {
  const int n = chain.num_joints();
  if (static_cast<int>(links.size()) != n) {
    throw std::invalid_argument("GravityLoadTorques: " + std::to_string(links.size()) +
                                " links for " + std::to_string(n) + " joints");
  }
  models::ChainData data = chain.MakeData();
  chain.ForwardKinematics(q, &data);
  // Weight and first moment of everything outboard of joint j, accumulated
  // from the tip: Σ m_i and Σ m_i·c_i.
  Eigen::VectorXd tau(n);
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int j = n - 1; j >= 0; --j) {
    const Eigen::Isometry3d X_WL =
        data.X_WJ[static_cast<size_t>(j)] * models::RotZ(q[j] + chain.theta_offset(j));
    mass += links[static_cast<size_t>(j)].mass_kg;
    moment += links[static_cast<size_t>(j)].mass_kg * (X_WL * links[static_cast<size_t>(j)].com_m);
    const Eigen::Vector3d o = data.X_WJ[static_cast<size_t>(j)].translation();
    const Eigen::Vector3d z = data.X_WJ[static_cast<size_t>(j)].linear().col(2);
    tau[j] = z.dot((moment - mass * o).cross(g_W));
  }
  return tau;
}

}  // namespace testbed::calib
