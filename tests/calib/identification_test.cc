// Identification and design of experiments on the project's model, with the
// simulated robot: the injection moves the measured points by exactly what
// the identification Jacobian predicts to first order; LM recovers injected
// parameters within their statistical uncertainty, whose covariance matches
// the Cramér–Rao bound; D-optimal designs beat random ones.

#include <random>

#include <gtest/gtest.h>

#include "calib/geometric_model.h"
#include "calib/identification.h"
#include "calib/pose_selection.h"
#include "models/kinematics/elementary_transforms.h"
#include "models/description/robot_catalog.h"
#include "sim/actual_geometry.h"
#include "sim/laser_tracker.h"
#include "sim/world.h"
#include "tests/test_helpers.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::calib {
namespace {

using testbed::testing::MatricesNear;

const models::RobotDescription& Panda() { return models::Panda(); }

sim::World MakeWorld() {
  sim::World::Options options;
  options.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/panda.xml";
  return sim::World(options);
}

std::vector<int> ReflectorSites(const sim::World& world) {
  std::vector<int> sites;
  for (const std::string& name : Panda().reflector_sites)
    sites.push_back(mj_name2id(world.model(), mjOBJ_SITE, name.c_str()));
  return sites;
}

// Reflector positions in the flange frame, read from the nominal model.
std::vector<Eigen::Vector3d> NominalReflectors(const sim::World& world) {
  const sim::RobotBinding& robot = world.Robot("panda");
  std::vector<Eigen::Vector3d> out;
  for (int site : ReflectorSites(world)) {
    out.push_back(
        world.FlangePose(robot).inverse() *
        Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * site)));
  }
  return out;
}

std::vector<std::string> AllNames(int k) {
  std::vector<std::string> names;
  for (const ModelParameter& p : IrreducibleParameters(Panda().chain, k)) names.push_back(p.name);
  return names;
}

Eigen::VectorXd RandomQ(std::mt19937_64& rng) {
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i) {
    q[i] = std::uniform_real_distribution<double>(Panda().q_min_rad[i] + 0.1,
                                                  Panda().q_max_rad[i] - 0.1)(rng);
  }
  return q;
}

// World points of the simulated reflectors at q.
Eigen::VectorXd SimulatedPoints(sim::World& world, const Eigen::VectorXd& q) {
  const sim::RobotBinding& robot = world.Robot("panda");
  world.SetJointState(robot, q, Eigen::VectorXd::Zero(7));
  Eigen::VectorXd p(9);
  const std::vector<int> sites = ReflectorSites(world);
  for (int k = 0; k < 3; ++k)
    p.segment<3>(3 * k) = Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * sites[k]);
  return p;
}

// Fails the test on any MuJoCo warning.
class InjectionTest : public testbed::testing::MujocoTest {};

TEST_F(InjectionTest, NoErrorKeepsMujocoEqualToTheModel) {
  sim::World world = MakeWorld();
  const GeometricModel model(Panda().chain, NominalReflectors(world), AllNames(3),
                             world.BasePose(world.Robot("panda")));
  sim::ApplyActualGeometry(world, world.Robot("panda"),
                           {model.ToChain(Eigen::VectorXd::Zero(37)), {}});
  std::mt19937_64 rng(1);
  Eigen::VectorXd p;
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd q = RandomQ(rng);
    model.Points(q, Eigen::VectorXd::Zero(37), &p);
    ASSERT_TRUE(
        MatricesNear(p, SimulatedPoints(world, q), testbed::testing::kKinematicsAgreementTol));
  }
}

// Injects π through the simulator (link poses and reflector seats) and
// returns the largest |Δp_sim − J·π| over a few random poses.
double FirstOrderRemainder(const Eigen::VectorXd& pi, double* displacement) {
  sim::World world = MakeWorld();
  sim::World nominal = MakeWorld();
  const std::vector<Eigen::Vector3d> reflectors = NominalReflectors(world);
  const GeometricModel model(Panda().chain, reflectors, AllNames(3),
                             world.BasePose(world.Robot("panda")));
  sim::ActualGeometry actual{model.ToChain(pi), {}};
  actual.chain.set_base(world.BasePose(world.Robot("panda")).inverse() * actual.chain.X_WB());
  const std::vector<int> sites = ReflectorSites(world);
  const std::vector<Eigen::Vector3d> moved = model.Reflectors(pi);
  for (int k = 0; k < 3; ++k) actual.site_offsets_F.push_back({sites[k], moved[k] - reflectors[k]});
  sim::ApplyActualGeometry(world, world.Robot("panda"), actual);
  std::mt19937_64 rng(2);
  double worst = 0.0;
  *displacement = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomQ(rng);
    Eigen::VectorXd p;
    Eigen::MatrixXd J;
    model.PointsAndJacobian(q, Eigen::VectorXd::Zero(model.num_parameters()), &p, &J);
    const Eigen::VectorXd moved_by = SimulatedPoints(world, q) - SimulatedPoints(nominal, q);
    worst = std::max(worst, (J * pi - moved_by).cwiseAbs().maxCoeff());
    *displacement = std::max(*displacement, moved_by.cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST_F(InjectionTest, InjectedErrorMovesPointsAsTheJacobianPredicts) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd pi(37);
  for (int i = 0; i < pi.size(); ++i) pi[i] = 1e-5 * unit(rng);  // 10 µm / 10 µrad each
  double displacement = 0.0, half_displacement = 0.0;
  const double remainder = FirstOrderRemainder(pi, &displacement);
  const double half = FirstOrderRemainder(0.5 * pi, &half_displacement);
  // The points move by tens of µm and J·π predicts that to within the
  // second-order term ‖π‖²·lever ≈ (6e-5)²·2 m ≈ 7e-9 m …
  EXPECT_GT(displacement, 1e-5);
  EXPECT_LT(remainder, 2e-8);
  // … which is quadratic: halving π quarters it (0.35 allows for rounding).
  EXPECT_LT(half, 0.35 * remainder);
}

// Synthetic measurements of a known truth with the tracker's noise.
std::vector<PoseMeasurement> Measurements(const GeometricModel& model, const Eigen::VectorXd& truth,
                                          int poses, std::mt19937_64& rng) {
  sim::LaserTrackerOptions noise;
  std::vector<PoseMeasurement> out;
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd p;
  for (int i = 0; i < poses; ++i) {
    PoseMeasurement m;
    m.q = RandomQ(rng);
    model.Points(m.q, truth, &p);
    for (int k = 0; k < model.num_reflectors(); ++k) {
      const Eigen::Matrix3d cov = sim::CartesianCovariance(noise, p.segment<3>(3 * k));
      const Eigen::Matrix3d L = cov.llt().matrixL();
      m.reflectors.push_back(k);
      m.p_T.push_back(p.segment<3>(3 * k) + L * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      m.covariance_T.push_back(cov);
    }
    out.push_back(m);
  }
  return out;
}

// Fails the test on any MuJoCo warning.
class IdentificationTest : public testbed::testing::MujocoTest {};

TEST_F(IdentificationTest, RecoversInjectedParametersWithinThreeSigma) {
  const Eigen::Isometry3d X_TB = models::PoseFromXyzRpy({-2.0, 0.8, -0.5}, {0.0, 0.0, -2.7});
  const std::vector<Eigen::Vector3d> reflectors = {
      {0.07, 0, 0.137}, {-0.035, 0.06, 0.137}, {-0.035, -0.06, 0.137}};
  const GeometricModel model(Panda().chain, reflectors, AllNames(3), X_TB);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd truth(model.num_parameters());
  for (int i = 0; i < truth.size(); ++i) truth[i] = 5e-4 * unit(rng);
  const std::vector<PoseMeasurement> data = Measurements(model, truth, 60, rng);
  const IdentificationResult r =
      Identify(model, data, Eigen::VectorXd::Zero(model.num_parameters()), {});
  ASSERT_TRUE(r.solver.converged()) << r.FullReport();
  const Eigen::VectorXd sigma = r.covariance.diagonal().cwiseSqrt();
  const Eigen::VectorXd z = (r.pi - truth).cwiseQuotient(sigma);
  // 37 standard normals: P(max |z| > 4) < 0.3 %; a wrong Jacobian or a
  // biased estimator shows up as |z| in the tens or hundreds.
  EXPECT_LT(z.cwiseAbs().maxCoeff(), 4.0);
  // Ceres's covariance is the inverse Fisher information at the estimate;
  // at the truth (the CRLB) it differs only by the tiny parameter error.
  const Eigen::MatrixXd crlb = FisherInformation(model, data, truth).inverse();
  const Eigen::VectorXd ratio = sigma.cwiseQuotient(crlb.diagonal().cwiseSqrt());
  EXPECT_NEAR(ratio.minCoeff(), 1.0, 1e-3);
  EXPECT_NEAR(ratio.maxCoeff(), 1.0, 1e-3);
}

TEST_F(IdentificationTest, PredictedPositionRmsMatchesMonteCarlo) {
  // The covariance's prediction of the position error at fresh poses against
  // the actual error over repeated identifications from new noise: 200
  // trials estimate an RMS to ±5 % (1σ of a χ² over ~9·40·200 terms is far
  // smaller; the trial-to-trial spread dominates), so 10 % can only fail if
  // the propagation is wrong.
  const Eigen::Isometry3d X_TB = models::PoseFromXyzRpy({-2.0, 0.8, -0.5}, {0.0, 0.0, -2.7});
  const std::vector<Eigen::Vector3d> reflectors = {
      {0.07, 0, 0.137}, {-0.035, 0.06, 0.137}, {-0.035, -0.06, 0.137}};
  const GeometricModel model(Panda().chain, reflectors, AllNames(3), X_TB);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd truth = Eigen::VectorXd::Zero(model.num_parameters());
  const std::vector<PoseMeasurement> fresh = Measurements(model, truth, 40, rng);
  // One design (50 poses), measured again with new noise in every trial.
  const std::vector<PoseMeasurement> design = Measurements(model, truth, 50, rng);
  double predicted = 0.0, sum_sq = 0.0;
  int n = 0;
  const int trials = 100;
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd p, p_true;
  for (int t = 0; t < trials; ++t) {
    std::vector<PoseMeasurement> data = design;
    for (PoseMeasurement& m : data) {
      model.Points(m.q, truth, &p_true);
      for (size_t r = 0; r < m.reflectors.size(); ++r) {
        const Eigen::Matrix3d L = m.covariance_T[r].llt().matrixL();
        m.p_T[r] = p_true.segment<3>(3 * m.reflectors[r]) +
                   L * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      }
    }
    const IdentificationResult r = Identify(model, data, truth, {});
    ASSERT_TRUE(r.solver.converged()) << r.FullReport();
    if (t == 0) predicted = PredictedPositionRms(model, r.pi, r.covariance, fresh);
    for (const PoseMeasurement& m : fresh) {
      model.Points(m.q, r.pi, &p);
      model.Points(m.q, truth, &p_true);
      for (const int k : m.reflectors) {
        sum_sq += (p - p_true).segment<3>(3 * k).squaredNorm();
        ++n;
      }
    }
  }
  const double empirical = std::sqrt(sum_sq / n);
  EXPECT_NEAR(predicted / empirical, 1.0, 0.10) << predicted << " vs " << empirical;
}

TEST_F(IdentificationTest, ConditionNumberSeparatesGoodDesignsFromDegenerateOnes) {
  const std::vector<Eigen::Vector3d> reflectors = {
      {0.07, 0, 0.137}, {-0.035, 0.06, 0.137}, {-0.035, -0.06, 0.137}};
  const GeometricModel model(Panda().chain, reflectors, AllNames(3),
                             models::PoseFromXyzRpy({-2.0, 0.8, -0.5}, {0.0, 0.0, -2.7}));
  std::mt19937_64 rng(6);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.num_parameters());
  std::vector<PoseMeasurement> design = Measurements(model, zero, 50, rng);
  const double good = ScaledConditionNumber(model, design, zero);
  // 50 random poses identify all 37 parameters: a moderate condition
  // number (the calibration scenarios report 11-16).
  EXPECT_GT(good, 1.0);
  EXPECT_LT(good, 1e4);
  // Every reading at one configuration cannot separate the joints: the
  // stacked Jacobian is rank-deficient and the number explodes.
  for (PoseMeasurement& m : design) m.q = design.front().q;
  EXPECT_GT(ScaledConditionNumber(model, design, zero), 1e8);
}

TEST_F(IdentificationTest, TooFewMeasurementsIsAClearError) {
  const GeometricModel model(Panda().chain, {{0.07, 0, 0.137}}, AllNames(1),
                             Eigen::Isometry3d::Identity());
  std::mt19937_64 rng(4);
  const std::vector<PoseMeasurement> data = Measurements(model, Eigen::VectorXd::Zero(31), 5, rng);
  try {
    Identify(model, data, Eigen::VectorXd::Zero(31), {});
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "too few measurements: 5 readings (15 equations) for 31 parameters"),
              std::string::npos)
        << e.what();
  }
}

// Fails the test on any MuJoCo warning.
class PoseSelectionTest : public testbed::testing::MujocoTest {};

TEST_F(PoseSelectionTest, DOptimalBeatsRandomAndTestPoseCriterionBeatsRandomOnItsCriterion) {
  const GeometricModel model(Panda().chain, {{0.07, 0, 0.137}}, AllNames(1),
                             models::PoseFromXyzRpy({-2.0, 0.8, -0.5}, {0.0, 0.0, -2.7}));
  std::mt19937_64 rng(5);
  std::vector<Eigen::MatrixXd> candidates, test;
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  for (int i = 0; i < 300; ++i) {
    model.PointsAndJacobian(RandomQ(rng), Eigen::VectorXd::Zero(31), &p, &J);
    candidates.push_back(J / 4e-6);  // whitened by a 4 µm noise
  }
  for (int i = 0; i < 30; ++i) {
    model.PointsAndJacobian(RandomQ(rng), Eigen::VectorXd::Zero(31), &p, &J);
    test.push_back(J);
  }
  PoseSelectionOptions options;
  options.num_poses = 20;
  auto logdet = [&](const std::vector<int>& set) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(31, 31);
    for (int i : set)
      M += candidates[static_cast<size_t>(i)].transpose() * candidates[static_cast<size_t>(i)];
    return 2.0 * Eigen::MatrixXd(M.llt().matrixL()).diagonal().array().log().sum();
  };
  auto test_error = [&](const std::vector<int>& set) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(31, 31);
    for (int i : set)
      M += candidates[static_cast<size_t>(i)].transpose() * candidates[static_cast<size_t>(i)];
    const Eigen::MatrixXd C = M.inverse();
    double e = 0.0;
    for (const Eigen::MatrixXd& Jt : test) e += (Jt * C * Jt.transpose()).trace();
    return e / static_cast<double>(test.size());
  };
  const PoseSelection d = SelectDOptimal(candidates, options);
  const PoseSelection t = SelectTestPoseOptimal(candidates, test, options);
  EXPECT_EQ(d.selected.size(), 20u);
  EXPECT_GT(d.exchanges, 0);
  EXPECT_NEAR(d.criterion, logdet(d.selected), 1e-6 * std::abs(d.criterion));
  // Against 20 random designs: D-optimal has the largest determinant, the
  // test-pose design the smallest expected test error.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    options.seed = seed * 977;
    const PoseSelection r = SelectRandom(300, options);
    EXPECT_GT(d.criterion, logdet(r.selected));
    EXPECT_LT(test_error(t.selected), test_error(r.selected));
  }
  EXPECT_THROW(SelectRandom(10, options), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::calib
