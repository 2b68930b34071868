#include "sim/robot_dynamics.h"
#include "mujoco_adapter/mujoco_pose.h"

#include <stdexcept>
#include <string>

namespace testbed::sim {
namespace {

// Bodies moved by the robot's chain joints (the links), in chain order.
std::vector<int> LinkBodies(const mjModel* m, const RobotBinding& robot) {
  std::vector<int> out;
  for (const std::string& name : robot.description->joint_names) {
    out.push_back(m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, name.c_str())]);
  }
  return out;
}

void RequireSize(const Eigen::VectorXd& v, int n, const char* what) {
  if (v.size() != 0 && v.size() != n) {
    throw std::invalid_argument(std::string("ApplyDynamics: ") + what + " has " +
                                std::to_string(v.size()) + " entries, the robot " +
                                std::to_string(n) + " joints");
  }
}

// The pose of the flange site in the last link's body frame.
Eigen::Isometry3d FlangeInLastLink(const mjModel* m, const RobotBinding& robot) {
  return PoseFromPosQuat(m->site_pos + 3 * robot.flange_site, m->site_quat + 4 * robot.flange_site);
}

}  // namespace

ActualDynamics ReadDynamics(const World& world, const RobotBinding& robot) {
  const mjModel* m = world.model();
  const int n = robot.num_joints();
  ActualDynamics out;
  for (int body : LinkBodies(m, robot)) out.links.push_back(ReadBodyInertia(m, body));
  out.coulomb_Nm.resize(n);
  out.viscous_Nms_per_rad.resize(n);
  out.armature_kgm2.resize(n);
  for (int i = 0; i < n; ++i) {
    const int dof = robot.dof_address[i];
    out.coulomb_Nm[i] = m->dof_frictionloss[dof];
    out.viscous_Nms_per_rad[i] = m->dof_damping[dof];
    out.armature_kgm2[i] = m->dof_armature[dof];
  }
  if (robot.elastic()) {
    out.stiffness_Nm_per_rad.resize(n);
    out.elastic_damping_Nms_per_rad.resize(n);
    for (int i = 0; i < n; ++i) {
      const int dof = robot.elastic_dof_address[i];
      out.stiffness_Nm_per_rad[i] = m->jnt_stiffness[m->dof_jntid[dof]];
      out.elastic_damping_Nms_per_rad[i] = m->dof_damping[dof];
    }
  }
  return out;
}

void MountPayload(World& world, const RobotBinding& robot, const std::vector<BodyInertia>& links,
                  const Payload& payload) {
  mjModel* m = world.mutable_model();
  const int last = LinkBodies(m, robot).back();
  WriteBodyInertia(m, last, CombineWithPayload(links.back(), payload, FlangeInLastLink(m, robot)));
  // mj_setConst recomputes what MuJoCo derives from the inertias (subtree
  // masses, inverse weights for the constraint solver) at qpos0: it
  // overwrites the state, which is put back.
  mjData* d = world.mutable_data();
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  mj_setConst(m, d);
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  world.Forward();
}

void ApplyDynamics(World& world, const RobotBinding& robot, const ActualDynamics& actual) {
  mjModel* m = world.mutable_model();
  const int n = robot.num_joints();
  RequireSize(actual.coulomb_Nm, n, "coulomb_Nm");
  RequireSize(actual.viscous_Nms_per_rad, n, "viscous_Nms_per_rad");
  RequireSize(actual.armature_kgm2, n, "armature_kgm2");
  RequireSize(actual.stiffness_Nm_per_rad, n, "stiffness_Nm_per_rad");
  RequireSize(actual.elastic_damping_Nms_per_rad, n, "elastic_damping_Nms_per_rad");
  if (!actual.links.empty() && static_cast<int>(actual.links.size()) != n) {
    throw std::invalid_argument("ApplyDynamics: " + std::to_string(actual.links.size()) +
                                " link inertias for " + std::to_string(n) + " joints");
  }
  if (!robot.elastic() &&
      (actual.stiffness_Nm_per_rad.size() > 0 || actual.elastic_damping_Nms_per_rad.size() > 0)) {
    throw std::invalid_argument("robot " + robot.description->name +
                                " has rigid joints in this model (no '<joint>_elastic' hinges): "
                                "joint stiffness needs a model built with elastic joints");
  }
  const std::vector<int> bodies = LinkBodies(m, robot);
  for (size_t i = 0; i + 1 < actual.links.size(); ++i)
    WriteBodyInertia(m, bodies[i], actual.links[i]);
  for (int i = 0; i < n; ++i) {
    const int dof = robot.dof_address[i];
    if (actual.coulomb_Nm.size() > 0) m->dof_frictionloss[dof] = actual.coulomb_Nm[i];
    if (actual.viscous_Nms_per_rad.size() > 0) m->dof_damping[dof] = actual.viscous_Nms_per_rad[i];
    if (actual.armature_kgm2.size() > 0) m->dof_armature[dof] = actual.armature_kgm2[i];
    if (actual.stiffness_Nm_per_rad.size() > 0) {
      m->jnt_stiffness[m->dof_jntid[robot.elastic_dof_address[i]]] = actual.stiffness_Nm_per_rad[i];
    }
    if (actual.elastic_damping_Nms_per_rad.size() > 0) {
      m->dof_damping[robot.elastic_dof_address[i]] = actual.elastic_damping_Nms_per_rad[i];
    }
  }
  const std::vector<BodyInertia> links =
      actual.links.empty() ? ReadDynamics(world, robot).links : actual.links;
  MountPayload(world, robot, links, actual.payload);
  // The springs now hold a different load.
  world.SetJointState(robot, world.JointPositions(robot), world.JointVelocities(robot));
}

double RobotMass(const World& world, const RobotBinding& robot) {
  double total = 0.0;
  const mjModel* m = world.model();
  for (int body : LinkBodies(m, robot)) total += m->body_mass[body];
  return total;
}

}  // namespace testbed::sim
