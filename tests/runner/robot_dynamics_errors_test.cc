// `errors: robot_dynamics` changes the simulated robot and nothing else: the
// total mass and the static joint torques of the world move by what was
// injected, the controller's nominal model keeps the nominal ones; on a
// model with elastic joints a static load deflects each link by τ/k while
// the encoders read the motor side.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "control/nominal_dynamics.h"
#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "runner/scenario/scenario_loader.h"
#include "sim/robot_dynamics.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/runner/cli_runner.h"
#include "tests/test_helpers.h"

namespace testbed::runner {
namespace {

class RobotDynamicsErrorsTest : public testbed::testing::MujocoTest {};

const char* kPose = "[0.3, -0.4, 0.2, -2.0, 0.1, 1.9, 0.5]";

std::string ModelPath(const std::string& file) {
  return std::string(TESTBED_SCENARIOS_DIR) + "/../models/" + file;
}

// A scenario on `model` with the given world.errors entries (YAML text).
std::string WriteScenario(const std::string& name, const std::string& model,
                          const std::string& errors) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("robot_dynamics_" + name + ".yaml");
  std::ofstream(path) << "name: " << name
                      << "\nseed: 3\nrobots: [panda]\nworld:\n  model: " << ModelPath(model) << "\n"
                      << (errors.empty() ? "" : "  errors:\n" + errors)
                      << "steps:\n  - {name: hold, type: track_joint_trajectory, robot: panda,\n"
                         "     waypoints_rad: ["
                      << kPose << ", " << kPose << "], segment_durations_s: [0.1]}\n";
  return path.string();
}

Eigen::VectorXd Pose() {
  Eigen::VectorXd q(7);
  q << 0.3, -0.4, 0.2, -2.0, 0.1, 1.9, 0.5;
  return q;
}

// Gravity torques of the simulated robot at rest at q (MuJoCo's bias force
// on the motor dofs).
Eigen::VectorXd WorldGravity(sim::World& world, const Eigen::VectorXd& q) {
  const sim::RobotBinding& robot = world.Robot("panda");
  world.SetJointState(robot, q, Eigen::VectorXd::Zero(7));
  Eigen::VectorXd tau(7);
  for (int i = 0; i < 7; ++i) tau[i] = world.data()->qfrc_bias[robot.dof_address[i]];
  return tau;
}

const char* kTenPercentAndPayload =
    "    - type: robot_dynamics\n      robot: panda\n"
    "      links: [{link: 1, mass_relative: 0.1}, {link: 2, mass_relative: 0.1},\n"
    "              {link: 3, mass_relative: 0.1}, {link: 4, mass_relative: 0.1},\n"
    "              {link: 5, mass_relative: 0.1}, {link: 6, mass_relative: 0.1},\n"
    "              {link: 7, mass_relative: 0.1}]\n"
    "      payload: {mass_kg: 2.0, com_m: [0, 0, 0.05]}\n";

TEST_F(RobotDynamicsErrorsTest, ChangesTheSimulatedRobotAndNotTheNominalModel) {
  const Scenario nominal_scenario = LoadScenario(WriteScenario("nominal", "panda.xml", ""));
  RunContext nominal(nominal_scenario, 3, nullptr);
  const Scenario heavy_scenario =
      LoadScenario(WriteScenario("heavy", "panda.xml", kTenPercentAndPayload));
  RunContext heavy(heavy_scenario, 3, nullptr);
  const sim::RobotBinding& robot = heavy.world().Robot("panda");

  const double m0 = sim::RobotMass(nominal.world(), nominal.world().Robot("panda"));
  EXPECT_NEAR(sim::RobotMass(heavy.world(), robot), 1.1 * m0 + 2.0, 1e-12);
  const sim::ActualDynamics* truth = heavy.TruthForScoring().Dynamics("panda");
  ASSERT_NE(truth, nullptr);
  EXPECT_DOUBLE_EQ(truth->payload.mass_kg, 2.0);

  const Eigen::VectorXd g_nominal = WorldGravity(nominal.world(), Pose());
  const Eigen::VectorXd g_heavy = WorldGravity(heavy.world(), Pose());
  // The shoulder holds ~0.5 m of lever against 2 kg and 10 % more arm.
  EXPECT_GT(std::abs(g_heavy[1] - g_nominal[1]), 5.0);

  // The controller's model, loaded from the same file, stays nominal.
  control::NominalDynamics dynamics(heavy_scenario.world.model_path);
  const int arm = dynamics.AddArm(models::RobotByName("panda"));
  Eigen::VectorXd g_controller(7);
  dynamics.InverseDynamics(arm, Pose(), Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7),
                           &g_controller);
  EXPECT_TRUE(testing::MatricesNear(g_nominal, g_controller, 1e-9));
}

TEST_F(RobotDynamicsErrorsTest, APayloadAddsItsStaticTorqueAboutEveryJointAxis) {
  const Scenario nominal_scenario = LoadScenario(WriteScenario("bare", "panda.xml", ""));
  RunContext nominal(nominal_scenario, 3, nullptr);
  const Scenario loaded_scenario = LoadScenario(WriteScenario(
      "loaded", "panda.xml",
      "    - {type: robot_dynamics, robot: panda, payload: {mass_kg: 1.5, com_m: [0.02, -0.01, "
      "0.08]}}\n"));
  RunContext loaded(loaded_scenario, 3, nullptr);
  sim::World& world = loaded.world();
  const sim::RobotBinding& robot = world.Robot("panda");
  const Eigen::VectorXd delta = WorldGravity(world, Pose()) - WorldGravity(nominal.world(), Pose());
  // Independently: the weight m·g at the payload's COM, about each hinge.
  const Eigen::Vector3d c_W = world.FlangePose(robot) * Eigen::Vector3d(0.02, -0.01, 0.08);
  const Eigen::Vector3d weight(0, 0, 1.5 * 9.81);
  for (int i = 0; i < 7; ++i) {
    const int joint = world.model()->dof_jntid[robot.dof_address[i]];
    const Eigen::Vector3d axis(world.data()->xaxis + 3 * joint);
    const Eigen::Vector3d anchor(world.data()->xanchor + 3 * joint);
    EXPECT_NEAR(delta[i], axis.dot((c_W - anchor).cross(weight)), 1e-9) << "joint " << i + 1;
  }
}

TEST_F(RobotDynamicsErrorsTest, ElasticJointsDeflectByTorqueOverStiffness) {
  const Scenario scenario = LoadScenario(WriteScenario(
      "elastic", "panda_elastic.xml",
      "    - {type: robot_dynamics, robot: panda, payload: {mass_kg: 2.0, com_m: [0, 0, 0.05]},\n"
      "       stiffness_Nm_per_rad: [8000, 9000, 10000, 11000, 3000, 2500, 2000]}\n"));
  RunContext context(scenario, 3, nullptr);
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot("panda");
  ASSERT_TRUE(robot.elastic());
  world.SetJointState(robot, Pose(), Eigen::VectorXd::Zero(7));
  // The encoders read the motor side.
  EXPECT_TRUE(testing::MatricesNear(Pose(), world.JointPositions(robot), 0.0));
  Eigen::VectorXd deflection(7);
  for (int i = 0; i < 7; ++i) deflection[i] = world.data()->qpos[robot.elastic_qpos_address[i]];
  const Eigen::Isometry3d X_WF_elastic = world.FlangePose(robot);

  // The same load on a rigid arm at the link angles q + δ: each spring
  // carries that joint's static torque, δ = −τ/k.
  const Scenario rigid_scenario =
      LoadScenario(WriteScenario("rigid", "panda.xml",
                                 "    - {type: robot_dynamics, robot: panda, payload: {mass_kg: "
                                 "2.0, com_m: [0, 0, 0.05]}}\n"));
  RunContext rigid(rigid_scenario, 3, nullptr);
  const Eigen::VectorXd tau = WorldGravity(rigid.world(), Pose() + deflection);
  const Eigen::VectorXd k = context.TruthForScoring().Dynamics("panda")->stiffness_Nm_per_rad;
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(deflection[i], -tau[i] / k[i], 1e-12) << "joint " << i + 1;
  }
  EXPECT_GT(deflection.cwiseAbs().maxCoeff(), 1e-3);  // a real deflection
  const Eigen::Isometry3d X_WF_rigid = rigid.world().FlangePose(rigid.world().Robot("panda"));
  EXPECT_TRUE(testing::MatricesNear(X_WF_rigid.matrix(), X_WF_elastic.matrix(), 1e-9));
}

TEST_F(RobotDynamicsErrorsTest, ElasticJointsSettleWhereTheStaticSolutionIs) {
  // Held by the servo for 2 s, the elastic arm comes to rest at the static
  // deflection SetJointState puts it in.
  const Scenario scenario = LoadScenario(WriteScenario("settle", "panda_elastic.xml", ""));
  RunContext context(scenario, 3, nullptr);
  sim::World& world = context.world();
  const sim::RobotBinding& robot = world.Robot("panda");
  world.SetJointState(robot, Pose(), Eigen::VectorXd::Zero(7));
  RobotServo& servo = context.Servo("panda");
  servo.HoldCurrent(world);
  for (int k = 0; k < 2000; ++k) context.StepPhysics(true);
  Eigen::VectorXd q_motor = world.JointPositions(robot);
  Eigen::VectorXd dynamic(7);
  for (int i = 0; i < 7; ++i) dynamic[i] = world.data()->qpos[robot.elastic_qpos_address[i]];
  world.SetJointState(robot, q_motor, Eigen::VectorXd::Zero(7));
  Eigen::VectorXd settled(7);
  for (int i = 0; i < 7; ++i) settled[i] = world.data()->qpos[robot.elastic_qpos_address[i]];
  EXPECT_TRUE(testing::MatricesNear(settled, dynamic, 1e-6));
}

TEST(RobotDynamicsErrorsInput, BadValuesAreRefusedWithTheirKey) {
  struct Case {
    std::string errors, message;
  };
  const std::vector<Case> cases = {
      {"    - {type: robot_dynamics, robot: panda, payload: {mass_kg: -1}}\n",
       "payload.mass_kg: expected a number in [0, 1000], got -1"},
      {"    - {type: robot_dynamics, robot: panda, links: [{link: 8, mass_relative: 0.1}]}\n",
       "links[0].link: expected an integer in [1, 7]"},
      {"    - {type: robot_dynamics, robot: panda, links: [{link: 2, mass_kg: 0}]}\n",
       "links[0].mass_kg: expected a number > 0"},
      {"    - {type: robot_dynamics, robot: panda, coulomb_Nm: [1, 1, 1]}\n",
       "coulomb_Nm: expected a sequence of 7 numbers"},
      {"    - {type: robot_dynamics, robot: panda, stiffness_Nm_per_rad: [1e4, 1e4, 1e4, 1e4, "
       "-3e3, 3e3, 3e3]}\n",
       "stiffness_Nm_per_rad[4]: expected a number in [1, 1e+08], got -3e3"},
      {"    - {type: robot_dynamics, robot: panda, frictoin: 1}\n", "unknown key 'frictoin'"},
      {"    - {type: robot_dynamics, robot: panda, stiffness_random_relative: 0.1}\n",
       "stiffness_random_relative: joint stiffness needs a model with elastic joints"},
      {"    - {type: robot_dynamics, robot: panda, payload: {mass_kg: 1, inertia_kgm2: [1, 1, "
       "3]}}\n",
       "payload.inertia_kgm2: expected a physical inertia tensor"},
  };
  for (const Case& c : cases) {
    const testing::CommandResult r =
        testing::RunCli("validate " + WriteScenario("bad", "panda.xml", c.errors));
    EXPECT_EQ(r.exit_code, 2) << c.errors << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.errors << r.output;
  }
}

}  // namespace
}  // namespace testbed::runner
