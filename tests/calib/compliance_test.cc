// Joint compliances in the identification model (Klimchik et al.'s
// elastostatic extension of seed 001's model): the analytic Jacobian of a
// compliance against central differences, and a noiseless identification on
// the simulated elastic Panda that recovers the injected stiffness.

#include <random>

#include <gtest/gtest.h>

#include "calib/geometric_model.h"
#include "calib/gravity_load.h"
#include "calib/identification.h"
#include "models/description/robot_catalog.h"
#include "sim/robot_dynamics.h"
#include "sim/world.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/test_helpers.h"

namespace testbed::calib {
namespace {

const models::RobotDescription& Panda() { return models::Panda(); }

sim::World MakeWorld(const std::string& file) {
  sim::World::Options options;
  options.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/" + file;
  return sim::World(options);
}

Eigen::VectorXd RandomQ(std::mt19937_64& rng) {
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i) {
    q[i] = std::uniform_real_distribution<double>(Panda().q_min_rad[i] + 0.1,
                                                  Panda().q_max_rad[i] - 0.1)(rng);
  }
  return q;
}

std::vector<std::string> GeometryAndCompliances() {
  std::vector<std::string> names;
  for (const ModelParameter& p : IrreducibleParameters(Panda().chain, 3)) names.push_back(p.name);
  for (const char* c : {"c2", "c3", "c4", "c5", "c6", "c7"}) names.push_back(c);
  return names;
}

std::vector<Eigen::Vector3d> Reflectors() {
  return {{0.07, 0, 0.03}, {-0.035, 0.06, 0.03}, {-0.035, -0.06, 0.03}};
}

class ComplianceTest : public testbed::testing::MujocoTest {};

TEST_F(ComplianceTest, ComplianceJacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(17);
  const GeometricModel model(Panda().chain, Reflectors(), GeometryAndCompliances(),
                             Eigen::Isometry3d::Identity());
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomQ(rng);
    Eigen::VectorXd pi(model.num_parameters()), tau(7);
    for (int i = 0; i < pi.size(); ++i) pi[i] = 1e-3 * unit(rng);
    for (int i = 0; i < 7; ++i) tau[i] = 20.0 * unit(rng);
    Eigen::VectorXd p;
    Eigen::MatrixXd J;
    model.PointsAndJacobian(q, pi, &p, &J, &tau);
    Eigen::MatrixXd J_cd(J.rows(), J.cols());
    for (int i = 0; i < pi.size(); ++i) {
      // A compliance turns its joint by c·τ: step it by h/|τ| so the angle
      // moves by h, where the tolerance of test_helpers.h holds.
      const bool compliance = model.parameters()[i].group == ModelParameter::Group::kCompliance;
      const double h = testbed::testing::kCentralDifferenceStep /
                       (compliance ? std::abs(tau[model.parameters()[i].index]) : 1.0);
      Eigen::VectorXd plus = pi, minus = pi, p_plus, p_minus;
      plus[i] += h;
      minus[i] -= h;
      model.Points(q, plus, &p_plus, &tau);
      model.Points(q, minus, &p_minus, &tau);
      J_cd.col(i) = (p_plus - p_minus) / (2.0 * h);
      if (compliance) {
        // Compare in the joint angle it stands for, u = c·|τ| (∂p/∂u is a
        // unit-scale rotation column).
        J_cd.col(i) /= std::abs(tau[model.parameters()[i].index]);
        J.col(i) /= std::abs(tau[model.parameters()[i].index]);
      }
    }
    EXPECT_TRUE(testbed::testing::MatricesNear(J_cd, J, testbed::testing::kCentralDifferenceTol));
  }
}

TEST_F(ComplianceTest, WithoutLoadTorquesTheComplianceHasNoEffect) {
  const GeometricModel model(Panda().chain, Reflectors(), GeometryAndCompliances(),
                             Eigen::Isometry3d::Identity());
  const GeometricModel rigid(Panda().chain, Reflectors(),
                             std::vector<std::string>{"link2_rx", "dq3"},
                             Eigen::Isometry3d::Identity());
  std::mt19937_64 rng(3);
  const Eigen::VectorXd q = RandomQ(rng);
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(model.num_parameters());
  pi.tail(6).setConstant(1e-4);
  Eigen::VectorXd p, p_rigid;
  model.Points(q, pi, &p);
  rigid.Points(q, Eigen::VectorXd::Zero(2), &p_rigid);
  EXPECT_TRUE(testbed::testing::MatricesNear(p_rigid, p, 1e-15));
}

// The load torques −g(q) of a rigid arm carrying `payload` (the estimator's
// model: here the nominal rigid Panda, exact for an arm without other errors).
Eigen::VectorXd LoadTorques(sim::World& rigid, const std::vector<models::BodyInertia>& links,
                            const models::Payload& payload, const Eigen::VectorXd& q_link) {
  const sim::RobotBinding& robot = rigid.Robot("panda");
  sim::MountPayload(rigid, robot, links, payload);
  rigid.SetJointState(robot, q_link, Eigen::VectorXd::Zero(7));
  Eigen::VectorXd tau(7);
  for (int i = 0; i < 7; ++i) tau[i] = -rigid.data()->qfrc_bias[robot.dof_address[i]];
  return tau;
}

TEST_F(ComplianceTest, GravityLoadOnTheChainIsMujocosGravityTorque) {
  sim::World rigid = MakeWorld("panda.xml");
  const sim::RobotBinding& robot = rigid.Robot("panda");
  const std::vector<models::BodyInertia> links = sim::ReadDynamics(rigid, robot).links;
  models::Payload payload;
  payload.mass_kg = 2.0;
  payload.com_F_m = {0.03, -0.02, 0.07};
  sim::MountPayload(rigid, robot, links, payload);
  std::vector<LinkMass> masses;
  for (int body = 0; body < rigid.model()->nbody; ++body) {
    for (const std::string& joint : Panda().joint_names) {
      if (rigid.model()->jnt_bodyid[mj_name2id(rigid.model(), mjOBJ_JOINT, joint.c_str())] == body)
        masses.push_back(
            {rigid.model()->body_mass[body], Eigen::Vector3d(rigid.model()->body_ipos + 3 * body)});
    }
  }
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomQ(rng);
    const Eigen::VectorXd tau = LoadTorques(rigid, links, payload, q);
    EXPECT_TRUE(testbed::testing::MatricesNear(
        tau, GravityLoadTorques(Panda().chain, masses, Eigen::Vector3d(0, 0, -9.81), q), 1e-9));
  }
}

TEST_F(ComplianceTest, NoiselessIdentificationRecoversTheInjectedStiffness) {
  sim::World elastic = MakeWorld("panda_elastic.xml");
  sim::World rigid = MakeWorld("panda.xml");
  const sim::RobotBinding& robot = elastic.Robot("panda");
  const sim::ActualDynamics truth = sim::ReadDynamics(elastic, robot);
  const std::vector<models::BodyInertia> rigid_links =
      sim::ReadDynamics(rigid, rigid.Robot("panda")).links;
  models::Payload light, heavy;
  light.mass_kg = 0.5;
  light.com_F_m = {0.0, 0.08, 0.04};
  heavy.mass_kg = 3.0;
  heavy.com_F_m = {0.1, 0.0, 0.06};
  std::vector<int> sites;
  for (const std::string& name : Panda().reflector_sites)
    sites.push_back(mj_name2id(elastic.model(), mjOBJ_SITE, name.c_str()));
  std::vector<Eigen::Vector3d> reflectors_F;
  elastic.SetJointState(robot, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7));
  std::mt19937_64 rng(5);
  std::vector<PoseMeasurement> data;
  std::vector<const models::Payload*> payload_of;
  std::vector<Eigen::VectorXd> poses;
  for (int i = 0; i < 30; ++i) poses.push_back(RandomQ(rng));
  for (const models::Payload* payload : {&light, &heavy}) {
    sim::MountPayload(elastic, robot, truth.links, *payload);
    for (const Eigen::VectorXd& q : poses) {
      elastic.SetJointState(robot, q, Eigen::VectorXd::Zero(7));
      PoseMeasurement m;
      m.q = elastic.JointPositions(robot);
      for (int k = 0; k < 3; ++k) {
        m.reflectors.push_back(k);
        m.p_T.emplace_back(
            Eigen::Map<const Eigen::Vector3d>(elastic.data()->site_xpos + 3 * sites[k]));
        m.covariance_T.push_back(1e-12 * Eigen::Matrix3d::Identity());
      }
      m.tau_Nm = LoadTorques(rigid, rigid_links, *payload, m.q);
      data.push_back(m);
      payload_of.push_back(payload);
    }
  }
  // The nominal reflector positions on the flange, from the rigid model at home.
  {
    const sim::RobotBinding& r = rigid.Robot("panda");
    rigid.SetJointState(r, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7));
    for (int site : sites) {
      reflectors_F.push_back(
          rigid.FlangePose(r).inverse() *
          Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(rigid.data()->site_xpos + 3 * site)));
    }
  }
  const GeometricModel model(Panda().chain, reflectors_F, GeometryAndCompliances(),
                             Eigen::Isometry3d::Identity());
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(model.num_parameters());
  // Identify, then evaluate the torques at the link angles found, q + c·τ.
  for (int pass = 0; pass < 4; ++pass) {
    const IdentificationResult r = Identify(model, data, pi, {});
    ASSERT_TRUE(r.solver.converged()) << r.FullReport();
    pi = r.pi;
    for (size_t i = 0; i < data.size(); ++i) {
      data[i].tau_Nm = LoadTorques(rigid, rigid_links, *payload_of[i],
                                   data[i].q + model.Deflections(pi, &data[i].tau_Nm));
    }
  }
  for (int j = 2; j <= 7; ++j) {
    const double c = pi[pi.size() - 8 + j];
    EXPECT_NEAR(c * truth.stiffness_Nm_per_rad[j - 1], 1.0, 1e-6) << "joint " << j;
  }
  // Nothing geometric was injected.
  EXPECT_LT(pi.head(pi.size() - 6).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace testbed::calib
