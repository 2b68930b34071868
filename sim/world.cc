#include "sim/world.h"

#include "models/description/robot_catalog.h"

#include "models/description/text_file.h"
#include "mujoco_adapter/model_cache.h"
#include "mujoco_adapter/mujoco_pose.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace testbed::sim {
namespace {

// MuJoCo 2.2 has no model-editing API: objects are added by composing a small
// MJCF that includes the scene, served from a virtual file "in" the scene's
// directory so that the scene's own relative includes still resolve.
MjModelPtr LoadWithObjects(const World::Options& options) {
  if (options.objects.empty()) return LoadModel(options.mjcf_path);
  InstallMujocoErrorHandlers();
  const std::filesystem::path scene = std::filesystem::absolute(options.mjcf_path);
  if (!std::filesystem::is_regular_file(scene)) {
    throw MujocoError("model file not found: " + options.mjcf_path);
  }
  std::string xml = "<mujoco><include file=\"" + scene.filename().string() + "\"/><worldbody>";
  for (const WorldObject& object : options.objects) xml += ObjectToMjcf(object);
  xml += "</worldbody></mujoco>";

  const std::string composed_name = "testbed_composed_scene.xml";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, composed_name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw MujocoError("cannot create the composed scene in MuJoCo's VFS");
  }
  const int file = mj_findFileVFS(&vfs, composed_name.c_str());
  std::memcpy(vfs.filedata[file], xml.data(), xml.size());
  const std::string path = (scene.parent_path() / composed_name).string();
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(MujocoLoadMutex());
    m = mj_loadXML(path.c_str(), &vfs, error, sizeof(error));
  }
  mj_deleteVFS(&vfs);
  if (m == nullptr) {
    throw MujocoError("cannot load " + options.mjcf_path +
                      " with the scenario's objects: " + error);
  }
  return MjModelPtr(m);
}

// The scene compiled once per process (mujoco_adapter/model_cache.h), known by its
// file's path and bytes and the composed objects.
MjModelPtr CompileOrCopy(const World::Options& options) {
  std::string key = std::filesystem::absolute(options.mjcf_path).string(), bytes, why;
  if (!models::ReadSmallTextFile(options.mjcf_path, &bytes, &why)) return LoadWithObjects(options);
  key += '\n' + bytes;
  for (const WorldObject& object : options.objects) key += '\n' + ObjectToMjcf(object);
  return CompiledModelCopy(key, [&] { return LoadWithObjects(options); });
}

}  // namespace

bool World::Options::IsValid(std::string* why) const {
  if (mjcf_path.empty()) {
    *why = "mjcf_path is empty";
    return false;
  }
  if (!(timestep_s > 0.0 && timestep_s <= 0.01)) {
    *why = "timestep_s must be in (0, 0.01] s, got " + std::to_string(timestep_s);
    return false;
  }
  if (integrator >= 0 && integrator != mjINT_EULER && integrator != mjINT_RK4 &&
      integrator != mjINT_IMPLICIT) {
    *why = "integrator must be an mjtIntegrator, got " + std::to_string(integrator);
    return false;
  }
  return true;
}

World::World(const Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("World: " + why);
  model_ = CompileOrCopy(options);
  model_->opt.timestep = options.timestep_s;
  if (options.integrator >= 0) model_->opt.integrator = options.integrator;
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw MujocoError("mj_makeData failed");
  BindRobots(options.robots);
  ResetToHome();
}

void World::ResetToHome() {
  for (const RobotBinding& robot : robots_) {
    for (int i = 0; i < robot.num_joints(); ++i) {
      data_->qpos[robot.qpos_address[i]] = robot.description->q_home_rad[i];
      data_->qvel[robot.dof_address[i]] = 0.0;
    }
  }
  Forward();
  for (const RobotBinding& robot : robots_) {
    if (robot.elastic()) SettleElasticJoints(robot);
  }
}

void World::SettleElasticJoints(const RobotBinding& robot) {
  // At rest each link-side hinge balances its spring against gravity:
  // k·δ = −bias(q_motor + δ). The load changes by ∂g/∂q·δ, tiny against k,
  // so the fixed-point iteration contracts by ~1e-3 per pass.
  const int n = robot.num_joints();
  for (int i = 0; i < n; ++i) {
    data_->qpos[robot.elastic_qpos_address[i]] = 0.0;
    data_->qvel[robot.elastic_dof_address[i]] = 0.0;
  }
  Forward();
  for (int pass = 0; pass < 20; ++pass) {
    double change = 0.0;
    for (int i = 0; i < n; ++i) {
      const int dof = robot.elastic_dof_address[i];
      const double k = model_->jnt_stiffness[model_->dof_jntid[dof]];
      const double delta = -data_->qfrc_bias[dof] / k;
      double& qs = data_->qpos[robot.elastic_qpos_address[i]];
      change = std::max(change, std::abs(delta - qs));
      qs = delta;
    }
    Forward();
    if (change < 1e-14) break;
  }
}

void World::BindRobots(const std::vector<const models::RobotDescription*>& own) {
  const mjModel* m = model_.get();
  std::vector<const models::RobotDescription*> all = models::AllRobots();
  all.insert(all.end(), own.begin(), own.end());
  for (const models::RobotDescription* description : all) {
    const int base = mj_name2id(m, mjOBJ_BODY, description->base_body.c_str());
    if (base < 0) continue;
    RobotBinding binding;
    binding.description = description;
    binding.base_body = base;
    binding.flange_site = mj_name2id(m, mjOBJ_SITE, description->flange_site.c_str());
    for (int i = 0; i < description->num_joints(); ++i) {
      const int joint = mj_name2id(m, mjOBJ_JOINT, description->joint_names[i].c_str());
      const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, description->actuator_names[i].c_str());
      if (joint < 0 || actuator < 0 || binding.flange_site < 0) {
        throw std::invalid_argument("model has body '" + description->base_body +
                                    "' but lacks joint '" + description->joint_names[i] +
                                    "', actuator '" + description->actuator_names[i] +
                                    "' or site '" + description->flange_site + "'");
      }
      binding.qpos_address.push_back(m->jnt_qposadr[joint]);
      binding.dof_address.push_back(m->jnt_dofadr[joint]);
      binding.actuator_id.push_back(actuator);
      const std::string elastic = description->joint_names[i] + "_elastic";
      const int spring = mj_name2id(m, mjOBJ_JOINT, elastic.c_str());
      if (spring >= 0) {
        if (i != static_cast<int>(binding.elastic_qpos_address.size()) ||
            !(m->jnt_stiffness[spring] > 0.0)) {
          throw std::invalid_argument("model has elastic hinge '" + elastic +
                                      "' but not one with positive stiffness on every joint "
                                      "before it");
        }
        binding.elastic_qpos_address.push_back(m->jnt_qposadr[spring]);
        binding.elastic_dof_address.push_back(m->jnt_dofadr[spring]);
      }
    }
    if (binding.elastic() && binding.elastic_qpos_address.size() != binding.qpos_address.size()) {
      throw std::invalid_argument("model has elastic hinges on some joints of " +
                                  description->name + " but not on all");
    }
    robots_.push_back(std::move(binding));
  }
}

void World::SetDescription(std::string_view name, const models::RobotDescription* description) {
  for (RobotBinding& r : robots_) {
    if (r.description->name != name) continue;
    if (description->joint_names != r.description->joint_names ||
        description->actuator_names != r.description->actuator_names ||
        description->base_body != r.description->base_body ||
        description->flange_site != r.description->flange_site) {
      throw std::invalid_argument("description of '" + std::string(name) +
                                  "' names other MJCF bodies, joints, motors or sites");
    }
    r.description = description;
    return;
  }
  throw std::invalid_argument("robot '" + std::string(name) + "' is not in the scene");
}

bool World::HasRobot(std::string_view name) const {
  for (const RobotBinding& r : robots_) {
    if (r.description->name == name) return true;
  }
  return false;
}

const RobotBinding& World::Robot(std::string_view name) const {
  std::string present;
  for (const RobotBinding& r : robots_) {
    if (r.description->name == name) return r;
    present += (present.empty() ? "" : ", ") + r.description->name;
  }
  throw std::invalid_argument("robot '" + std::string(name) +
                              "' is not in the scene (present: " + present + ")");
}

Eigen::VectorXd World::JointPositions(const RobotBinding& robot) const {
  Eigen::VectorXd q(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) q[i] = data_->qpos[robot.qpos_address[i]];
  return q;
}

Eigen::VectorXd World::JointVelocities(const RobotBinding& robot) const {
  Eigen::VectorXd dq(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) dq[i] = data_->qvel[robot.dof_address[i]];
  return dq;
}

void World::ReadJointState(const RobotBinding& robot, Eigen::VectorXd* q,
                           Eigen::VectorXd* dq) const {
  for (int i = 0; i < robot.num_joints(); ++i) {
    (*q)[i] = data_->qpos[robot.qpos_address[i]];
    (*dq)[i] = data_->qvel[robot.dof_address[i]];
  }
}

void World::SetJointState(const RobotBinding& robot, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& dq) {
  for (int i = 0; i < robot.num_joints(); ++i) {
    data_->qpos[robot.qpos_address[i]] = q[i];
    data_->qvel[robot.dof_address[i]] = dq[i];
  }
  Forward();
  if (robot.elastic()) SettleElasticJoints(robot);
}

void World::SetTorques(const RobotBinding& robot, const Eigen::VectorXd& tau) {
  for (int i = 0; i < robot.num_joints(); ++i) data_->ctrl[robot.actuator_id[i]] = tau[i];
}

Eigen::Isometry3d World::BasePose(const RobotBinding& robot) const {
  return PoseFromPosMat(data_->xpos + 3 * robot.base_body, data_->xmat + 9 * robot.base_body);
}

Eigen::Isometry3d World::FlangePose(const RobotBinding& robot) const {
  return PoseFromPosMat(data_->site_xpos + 3 * robot.flange_site,
                        data_->site_xmat + 9 * robot.flange_site);
}

}  // namespace testbed::sim
