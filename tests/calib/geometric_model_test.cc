// The complete/irreducible geometric model: the semi-analytical identification
// Jacobian equals central differences, the irreducible set has full column
// rank over random poses (the numerical proof of the elimination rules), the
// complete set does not, and asking for an eliminated parameter names it.

#include <random>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "calib/geometric_model.h"
#include "models/kinematics/elementary_transforms.h"
#include "models/description/robot_catalog.h"
#include "tests/test_helpers.h"

namespace testbed::calib {
namespace {

using testbed::testing::kCentralDifferenceStep;
using testbed::testing::MatricesNear;

std::vector<Eigen::Vector3d> Reflectors(int k) {
  const std::vector<Eigen::Vector3d> all = {
      {0.06, 0.0, 0.02}, {-0.03, 0.052, 0.02}, {-0.03, -0.052, 0.02}};
  return {all.begin(), all.begin() + k};
}

std::vector<std::string> Names(const std::vector<ModelParameter>& params) {
  std::vector<std::string> names;
  for (const ModelParameter& p : params) names.push_back(p.name);
  return names;
}

Eigen::VectorXd RandomQ(const models::RobotDescription& robot, std::mt19937_64& rng) {
  Eigen::VectorXd q(robot.num_joints());
  for (int i = 0; i < q.size(); ++i) {
    q[i] = std::uniform_real_distribution<double>(robot.q_min_rad[i], robot.q_max_rad[i])(rng);
  }
  return q;
}

// Stacked identification Jacobian over `poses` random configurations, with
// every column scaled to unit norm so that metres and radians compare.
Eigen::MatrixXd StackedJacobian(const GeometricModel& model, const models::RobotDescription& robot,
                                int poses, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd pi = Eigen::VectorXd::Zero(model.num_parameters());
  Eigen::MatrixXd stacked(3 * model.num_reflectors() * poses, model.num_parameters());
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  for (int i = 0; i < poses; ++i) {
    model.PointsAndJacobian(RandomQ(robot, rng), pi, &p, &J);
    stacked.middleRows(3 * model.num_reflectors() * i, J.rows()) = J;
  }
  // Norms first: scaling in place with a lazily evaluated norm would alias.
  const Eigen::VectorXd norms = stacked.colwise().norm().transpose();
  return stacked * norms.cwiseInverse().asDiagonal();
}

TEST(IrreducibleParametersTest, PandaCountsMatchTheoryAndSeed) {
  // 4 per revolute joint + 3 per measured point (Everett's 4R + 3 for one
  // point), with the seed's own eliminations: dq1, dq7, link7, link6 tz/rz.
  const auto& panda = models::Panda().chain;
  std::vector<Elimination> eliminated;
  EXPECT_EQ(IrreducibleParameters(panda, 1, &eliminated).size(), 31u);
  EXPECT_EQ(IrreducibleParameters(panda, 2).size(), 34u);
  EXPECT_EQ(IrreducibleParameters(panda, 3).size(), 37u);
  const std::vector<std::string> kept = Names(IrreducibleParameters(panda, 1));
  for (const char* gone :
       {"dq1", "dq7", "link1_ry", "link6_tz", "link6_ty", "link7_tx", "link1_rz"}) {
    EXPECT_EQ(std::count(kept.begin(), kept.end(), gone), 0) << gone;
  }
  // The seed's irreducible model keeps link 6 as [Tx Rx] and dq2..dq6.
  for (const char* stays :
       {"dq2", "dq6", "link6_tx", "link6_rx", "link1_tx", "link1_ty", "link1_rx"}) {
    EXPECT_EQ(std::count(kept.begin(), kept.end(), stays), 1) << stays;
  }
}

class RankTest : public ::testing::TestWithParam<int> {};

TEST_P(RankTest, IrreducibleHasFullColumnRankCompleteDoesNot) {
  const int K = GetParam();
  const models::RobotDescription& robot = models::Panda();
  const GeometricModel irreducible(robot.chain, Reflectors(K),
                                   Names(IrreducibleParameters(robot.chain, K)),
                                   Eigen::Isometry3d::Identity());
  const Eigen::MatrixXd J = StackedJacobian(irreducible, robot, 60, 11);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd s = svd.singularValues();
  const double condition = s(0) / s(s.size() - 1);
  RecordProperty("condition_number", std::to_string(condition));
  // Well conditioned: a rank defect would show as σ_min ~ 1e-12.
  EXPECT_GT(s(s.size() - 1), 1e-3) << "condition number " << condition;
  EXPECT_LT(condition, 1e4);

  // The complete model is rank deficient by exactly the number of
  // eliminated parameters: every elimination removed a true redundancy and
  // nothing identifiable was lost.
  std::vector<std::string> complete;
  for (const ModelParameter& p : CompleteParameters(robot.chain, K)) complete.push_back(p.name);
  const GeometricModel full(robot.chain, Reflectors(K), complete, Eigen::Isometry3d::Identity(),
                            true);
  const Eigen::MatrixXd Jc = StackedJacobian(full, robot, 60, 11);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_complete(Jc);
  const Eigen::VectorXd sc = svd_complete.singularValues();
  const int rank = static_cast<int>((sc.array() > 1e-8 * sc(0)).count());
  EXPECT_EQ(rank, irreducible.num_parameters());
}

INSTANTIATE_TEST_SUITE_P(Reflectors, RankTest, ::testing::Values(1, 2, 3));

TEST(GeometricModelTest, JacobianEqualsCentralDifferences) {
  const models::RobotDescription& robot = models::Panda();
  const GeometricModel model(robot.chain, Reflectors(3),
                             Names(IrreducibleParameters(robot.chain, 3)),
                             models::PoseFromXyzRpy({2.0, 0.5, -0.3}, {0.1, -0.2, 2.5}));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> small(0.0, 0.01);
  const double h = kCentralDifferenceStep;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomQ(robot, rng);
    Eigen::VectorXd pi(model.num_parameters());
    for (int i = 0; i < pi.size(); ++i) pi[i] = small(rng);  // away from nominal: exercises Ḣ(π_k)
    Eigen::VectorXd p, pp, pm;
    Eigen::MatrixXd J;
    model.PointsAndJacobian(q, pi, &p, &J);
    Eigen::MatrixXd numeric(J.rows(), J.cols());
    for (int i = 0; i < pi.size(); ++i) {
      Eigen::VectorXd a = pi, b = pi;
      a[i] += h;
      b[i] -= h;
      model.Points(q, a, &pp);
      model.Points(q, b, &pm);
      numeric.col(i) = (pp - pm) / (2 * h);
    }
    // Lever arms up to ~3 m (tracker frame) scale the unit-function bound.
    ASSERT_TRUE(MatricesNear(numeric, J, 3e-8)) << "trial " << trial;
  }
}

TEST(GeometricModelTest, ToChainReproducesThePoints) {
  const models::RobotDescription& robot = models::Panda();
  const GeometricModel model(robot.chain, Reflectors(1),
                             Names(IrreducibleParameters(robot.chain, 1)),
                             models::PoseFromXyzRpy({2.0, 0.5, -0.3}, {0.1, -0.2, 2.5}));
  std::mt19937_64 rng(9);
  std::normal_distribution<double> small(0.0, 0.002);
  Eigen::VectorXd pi(model.num_parameters());
  for (int i = 0; i < pi.size(); ++i) pi[i] = small(rng);
  const models::KinematicChain chain = model.ToChain(pi);
  const Eigen::Vector3d t = model.Reflectors(pi)[0];
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomQ(robot, rng);
    Eigen::VectorXd p;
    model.Points(q, pi, &p);
    EXPECT_TRUE(MatricesNear(p, chain.ToolPose(q) * t, 1e-12));
  }
}

TEST(GeometricModelTest, NonIdentifiableParameterIsNamed) {
  const auto& chain = models::Panda().chain;
  try {
    GeometricModel(chain, Reflectors(1), {"base_tx", "dq1"}, Eigen::Isometry3d::Identity());
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'dq1' is not identifiable"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(GeometricModel(chain, Reflectors(1), {"dq9"}, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace testbed::calib
