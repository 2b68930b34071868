// The controller's scene-wide inverse dynamics: one pass for every arm
// of models/scene.xml gives each arm the torques a model holding that arm
// alone gives (the arms are separate trees), whatever the others do.

#include "control/nominal_dynamics.h"

#include <random>

#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/test_helpers.h"

namespace testbed::control {
namespace {

// Fails the test on any MuJoCo warning.
class NominalDynamicsTest : public testbed::testing::MujocoTest {};

struct Motion {
  Eigen::VectorXd q, dq, ddq;
};

Motion RandomMotion(const models::RobotDescription& robot, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = robot.num_joints();
  Motion m{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    m.q[i] = robot.q_min_rad[i] + (robot.q_max_rad[i] - robot.q_min_rad[i]) * u(rng);
    m.dq[i] = g(rng);
    m.ddq[i] = 3.0 * g(rng);
  }
  return m;
}

TEST_F(NominalDynamicsTest, OneSolveForTheSceneMatchesEachArmAlone) {
  const std::string scene = std::string(TESTBED_MODELS_DIR) + "/scene.xml";
  const std::vector<const models::RobotDescription*> robots = {
      &models::Panda(), &models::Kr5(), &models::YumiLeft(), &models::YumiRight()};
  NominalDynamics all(scene);
  for (const auto* robot : robots) all.AddArm(*robot);
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<Motion> motions;
    for (size_t a = 0; a < robots.size(); ++a) {
      motions.push_back(RandomMotion(*robots[a], rng));
      all.SetMotion(static_cast<int>(a), motions[a].q, motions[a].dq, motions[a].ddq);
    }
    all.Solve();
    for (size_t a = 0; a < robots.size(); ++a) {
      // The same arm in a model of its own, every other joint at rest at its
      // reference pose.
      NominalDynamics alone(scene);
      const int arm = alone.AddArm(*robots[a]);
      Eigen::VectorXd expected(robots[a]->num_joints()), actual(robots[a]->num_joints());
      alone.InverseDynamics(arm, motions[a].q, motions[a].dq, motions[a].ddq, &expected);
      all.Torques(static_cast<int>(a), &actual);
      ASSERT_GT(expected.norm(), 1.0) << robots[a]->name;  // a motion, not rest
      // Each arm's recursion touches its own tree only: the same operations,
      // so the same numbers (up to summation order, far below 1e-12 N·m).
      EXPECT_TRUE(testing::MatricesNear(expected, actual, 1e-12 * expected.norm()))
          << robots[a]->name;
    }
  }
}

// Solve() runs only the stages of mj_inverse the torque needs; it must give
// mj_inverse's numbers on the same model without constraint forces.
TEST_F(NominalDynamicsTest, SolveMatchesMujocoInverseDynamics) {
  const std::string scene = std::string(TESTBED_MODELS_DIR) + "/scene.xml";
  const std::vector<const models::RobotDescription*> robots = {
      &models::Panda(), &models::Kr5(), &models::YumiLeft(), &models::YumiRight()};
  NominalDynamics all(scene);
  for (const auto* robot : robots) all.AddArm(*robot);
  sim::MjModelPtr model = sim::LoadModel(scene);
  model->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_SENSOR;
  sim::MjDataPtr data(mj_makeData(model.get()));
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<Motion> motions;
    for (size_t a = 0; a < robots.size(); ++a) {
      motions.push_back(RandomMotion(*robots[a], rng));
      all.SetMotion(static_cast<int>(a), motions[a].q, motions[a].dq, motions[a].ddq);
      for (int i = 0; i < robots[a]->num_joints(); ++i) {
        const int j = mj_name2id(model.get(), mjOBJ_JOINT, robots[a]->joint_names[i].c_str());
        data->qpos[model->jnt_qposadr[j]] = motions[a].q[i];
        data->qvel[model->jnt_dofadr[j]] = motions[a].dq[i];
        data->qacc[model->jnt_dofadr[j]] = motions[a].ddq[i];
      }
    }
    all.Solve();
    mj_inverse(model.get(), data.get());
    for (size_t a = 0; a < robots.size(); ++a) {
      Eigen::VectorXd expected(robots[a]->num_joints()), actual(robots[a]->num_joints());
      for (int i = 0; i < robots[a]->num_joints(); ++i) {
        const int j = mj_name2id(model.get(), mjOBJ_JOINT, robots[a]->joint_names[i].c_str());
        expected[i] = data->qfrc_inverse[model->jnt_dofadr[j]];
      }
      all.Torques(static_cast<int>(a), &actual);
      ASSERT_GT(expected.norm(), 1.0) << robots[a]->name;
      EXPECT_TRUE(testing::MatricesNear(expected, actual, 1e-12 * expected.norm()))
          << robots[a]->name << "\n"
          << expected.transpose() << "\n"
          << actual.transpose();
    }
  }
}

TEST_F(NominalDynamicsTest, UnknownJointsAndArmsAreRejected) {
  NominalDynamics panda_only(std::string(TESTBED_MODELS_DIR) + "/panda.xml");
  EXPECT_THROW(panda_only.AddArm(models::Kr5()), std::invalid_argument);
  EXPECT_THROW(panda_only.num_joints(0), std::out_of_range);
}

}  // namespace
}  // namespace testbed::control
