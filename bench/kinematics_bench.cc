// Our FK + geometric Jacobian vs MuJoCo's mj_kinematics + mj_jacSite on the
// same robot (target: ours at least as fast).

#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "models/description/robot_catalog.h"
#include "mujoco_adapter/mujoco_handles.h"

namespace {

using testbed::models::RobotDescription;

std::vector<Eigen::VectorXd> RandomConfigurations(const RobotDescription& robot, int count) {
  std::mt19937_64 rng(3);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd q(robot.num_joints());
    for (int i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.q_min_rad[i], robot.q_max_rad[i])(rng);
    }
    qs.push_back(q);
  }
  return qs;
}

const RobotDescription& RobotArg(const benchmark::State& state) {
  return *testbed::models::AllRobots()[static_cast<size_t>(state.range(0))];
}

std::string ModelFile(const RobotDescription& robot) {
  const std::string name = robot.name.rfind("yumi", 0) == 0 ? "yumi" : robot.name;
  return std::string(TESTBED_MODELS_DIR) + "/" + name + ".xml";
}

void BM_ProjectFkAndJacobian(benchmark::State& state) {
  const RobotDescription& robot = RobotArg(state);
  const auto qs = RandomConfigurations(robot, 256);
  testbed::models::ChainData data = robot.chain.MakeData();
  size_t k = 0;
  for (auto _ : state) {
    robot.chain.Jacobian(qs[k++ & 255], &data);
    benchmark::DoNotOptimize(data.J_WT.data());
  }
  state.SetLabel(robot.name);
}

void BM_MujocoKinematicsAndJacSite(benchmark::State& state) {
  const RobotDescription& robot = RobotArg(state);
  const auto qs = RandomConfigurations(robot, 256);
  testbed::sim::MjModelPtr m = testbed::sim::LoadModel(ModelFile(robot));
  testbed::sim::MjDataPtr d(mj_makeData(m.get()));
  std::vector<int> qadr;
  for (const auto& name : robot.joint_names) {
    qadr.push_back(m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, name.c_str())]);
  }
  const int site = mj_name2id(m.get(), mjOBJ_SITE, robot.flange_site.c_str());
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  size_t k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = qs[k++ & 255];
    for (size_t i = 0; i < qadr.size(); ++i) d->qpos[qadr[i]] = q[static_cast<Eigen::Index>(i)];
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());  // mj_jacSite needs subtree centres
    mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), site);
    benchmark::DoNotOptimize(jacp.data());
  }
  state.SetLabel(robot.name);
}

BENCHMARK(BM_ProjectFkAndJacobian)->DenseRange(0, 2);
BENCHMARK(BM_MujocoKinematicsAndJacSite)->DenseRange(0, 2);

}  // namespace
