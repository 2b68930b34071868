// Eccentricity identification (seed 002 §6): the eccentric model's Jacobian
// against central differences, its agreement with the simulated injection
// (sim::JointEccentricity in MuJoCo), and Levenberg–Marquardt on either
// criterion (point residuals, eq. 18's pairs) recovering injected eccentricities from noiseless and
// noisy synthetic readings, plus bad input.

#include "calib/eccentricity.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "sim/joint_eccentricity.h"
#include "sim/world.h"
#include "tests/calib/random_kr5_poses.h"
#include "tests/test_helpers.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Eccentricities of the seed's size (δ ~ 0.1 mm, ε ~ 0.02°), seeded.
EccentricityParameters RandomParameters(std::mt19937_64& rng) {
  std::normal_distribution<double> u(0.0, 1.0);
  EccentricityParameters p = EccentricityParameters::Zero(6);
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < 5; ++k) {
      const double s = k < 3 ? 1e-4 : 0.02 * kDeg;
      p.D(j, k) = s * u(rng);
      p.A(j, k) = s * u(rng);
      p.phi(j, k) = 0.5 * u(rng);
    }
  }
  return p;
}

// Each joint alone over most of its range, from the home pose.
std::vector<Eigen::VectorXd> Protocol(int points) {
  const Eigen::VectorXd home = models::Kr5().q_home_rad;
  const double range[6][2] = {{167, -167}, {5, 162},  {-145, 114},
                              {177, -177}, {90, -90}, {178, -178}};
  std::vector<Eigen::VectorXd> out;
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < points; ++k) {
      Eigen::VectorXd q = home;
      if (j == 1) q[2] = 0.0;
      q[j] = (range[j][0] + (range[j][1] - range[j][0]) * k / points) * kDeg;
      out.push_back(q);
    }
  }
  return out;
}

// Fails the test on any MuJoCo warning.
class EccentricModelTest : public testbed::testing::MujocoTest {};

TEST_F(EccentricModelTest, JacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(1);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, 1.2, -0.7, 0.4, 1.1, -0.2).finished();
  for (const auto form :
       {EccentricModel::Form::kAmplitudePhase, EccentricModel::Form::kSineCosine}) {
    // Parameters large enough (δ ~ 1 mm, ε ~ 1°) that the nonlinear terms count.
    Eigen::VectorXd x = RandomParameters(rng).ToVector() * 10.0;
    Eigen::Matrix<double, 3, Eigen::Dynamic> J;
    model.Point(q, x, form, &J);
    // Central differences with the shared step (≈ ∛ε): the point is O(1 m)
    // and smooth in every parameter, so the shared tolerance holds.
    const double h = testing::kCentralDifferenceStep;
    Eigen::MatrixXd numeric(3, x.size());
    for (int k = 0; k < x.size(); ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      numeric.col(k) =
          (model.Point(q, xp, form, nullptr) - model.Point(q, xm, form, nullptr)) / (2 * h);
    }
    EXPECT_TRUE(testing::MatricesNear(numeric, J, testing::kCentralDifferenceTol));
  }
}

TEST_F(EccentricModelTest, AgreesWithTheSimulatedInjection) {
  sim::World::Options o;
  o.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/kr5.xml";
  sim::World world(o);
  const sim::RobotBinding& robot = world.Robot("kr5");
  std::mt19937_64 rng(2);
  const EccentricityParameters p = RandomParameters(rng);
  std::vector<sim::JointMotionErrors> errors(6);
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < 5; ++k) {
      sim::PeriodicError& e = errors[static_cast<size_t>(j)].errors[static_cast<size_t>(k)];
      e.offset = p.D(j, k);
      e.terms = {{p.A(j, k), 2 * kPi, p.phi(j, k)}};
    }
  }
  auto injection =
      std::make_shared<sim::JointEccentricity>(world, robot, models::Kr5().chain, errors);
  sim::JointEccentricity::Install(world, injection);
  const int site = mj_name2id(world.model(), mjOBJ_SITE, "kr5_target");
  ASSERT_GE(site, 0);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  for (const Eigen::VectorXd& q : Protocol(3)) {
    world.SetJointState(robot, q, Eigen::VectorXd::Zero(6));
    const Eigen::Vector3d p_sim(world.data()->site_xpos[3 * site],
                                world.data()->site_xpos[3 * site + 1],
                                world.data()->site_xpos[3 * site + 2]);
    const Eigen::Vector3d p_model =
        model.Point(q, p.ToVector(), EccentricModel::Form::kAmplitudePhase, nullptr);
    EXPECT_LT((p_sim - p_model).norm(), 1e-12);
  }
}

// Fails the test on any MuJoCo warning.
class JointEccentricityTest : public testbed::testing::MujocoTest {};

TEST_F(JointEccentricityTest, BacklashLagsBehindTheLastMotion) {
  sim::World::Options o;
  o.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/kr5.xml";
  sim::World world(o);
  const sim::RobotBinding& robot = world.Robot("kr5");
  std::vector<sim::JointMotionErrors> errors(6);
  const double b = 2e-3;
  errors[3].backlash_rad = b;
  auto injection =
      std::make_shared<sim::JointEccentricity>(world, robot, models::Kr5().chain, errors);
  sim::JointEccentricity::Install(world, injection);
  const int site = mj_name2id(world.model(), mjOBJ_SITE, "kr5_target");
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(90);
  const Eigen::VectorXd q = models::Kr5().q_home_rad;
  auto target = [&]() {
    return Eigen::Vector3d(world.data()->site_xpos[3 * site], world.data()->site_xpos[3 * site + 1],
                           world.data()->site_xpos[3 * site + 2]);
  };
  for (const double direction : {1.0, -1.0}) {
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(6);
    dq[3] = 0.1 * direction;
    world.SetJointState(robot, q, dq);                        // moving: the side is set
    world.SetJointState(robot, q, Eigen::VectorXd::Zero(6));  // at rest: it stays
    EXPECT_EQ(injection->backlash_direction(3), static_cast<int>(direction));
    Eigen::VectorXd lagging = q;
    lagging[3] -= 0.5 * b * direction;
    EXPECT_LT(
        (target() - model.Point(lagging, zero, EccentricModel::Form::kAmplitudePhase, nullptr))
            .norm(),
        1e-12);
  }
}

// The rest scatter (repeatability): a fresh offset after every motion, none
// while the joint stays at rest, the same draws for the same seed, a target
// scatter whose covariance is J·σ²·Jᵀ of the simulated robot, and the
// seed's ISO 9283 repeatability (RP = ±0.02 mm) at the home pose.
TEST_F(JointEccentricityTest, RestScatterIsRedrawnAfterEachMotion) {
  sim::World::Options o;
  o.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/kr5.xml";
  sim::World world(o);
  const sim::RobotBinding& robot = world.Robot("kr5");
  const int site = mj_name2id(world.model(), mjOBJ_SITE, "kr5_target");
  const Eigen::VectorXd q = models::Kr5().q_home_rad;
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd moving = Eigen::VectorXd::Constant(6, 0.1);
  auto target = [site](const sim::World& w) -> Eigen::Vector3d {
    return Eigen::Map<const Eigen::Vector3d>(w.data()->site_xpos + 3 * site);
  };
  // 18 µrad on every joint: the scatter the KR5 scenarios inject for the
  // seed's ISO 9283 repeatability of ±0.02 mm.
  const double sigma = 18e-6;
  // Displacement of the target per joint for a σ offset: the columns of J·σ.
  world.SetJointState(robot, q, still);
  const Eigen::Vector3d p0 = target(world);
  double expected_trace = 0.0;
  for (int i = 0; i < 6; ++i) {
    Eigen::VectorXd qi = q;
    qi[i] += sigma;
    world.SetJointState(robot, qi, still);
    expected_trace += (target(world) - p0).squaredNorm();
  }

  std::vector<sim::JointMotionErrors> errors(6);
  for (sim::JointMotionErrors& e : errors) e.rest_scatter_rad = sigma;
  auto visits = [&](std::uint64_t seed, int count) {
    sim::World w(o);
    auto injection = std::make_shared<sim::JointEccentricity>(
        w, w.Robot("kr5"), models::Kr5().chain, errors, 1e-3, seed);
    sim::JointEccentricity::Install(w, injection);
    std::vector<Eigen::Vector3d> out;
    for (int k = 0; k < count; ++k) {
      w.SetJointState(w.Robot("kr5"), q, moving);
      w.SetJointState(w.Robot("kr5"), q, still);
      const Eigen::Vector3d p = target(w);
      w.SetJointState(w.Robot("kr5"), q, still);  // still at rest: no new draw
      EXPECT_EQ(p, target(w));
      out.push_back(p);
    }
    return out;
  };
  const int n = 400;
  const std::vector<Eigen::Vector3d> a = visits(11, n), b = visits(11, n), c = visits(12, n);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : a) mean += p / n;
  double trace = 0.0;
  for (const Eigen::Vector3d& p : a) trace += (p - mean).squaredNorm() / (n - 1);
  // The sample trace of 400 visits scatters by about ±10 % (1σ) around J·σ²·Jᵀ's.
  EXPECT_NEAR(trace / expected_trace, 1.0, 0.25);
  // ISO 9283 pose repeatability RP = mean(l) + 3·std(l), l the distance to the barycentre.
  double l_sum = 0.0, l2_sum = 0.0;
  for (const Eigen::Vector3d& p : a) {
    l_sum += (p - mean).norm();
    l2_sum += (p - mean).squaredNorm();
  }
  const double l_mean = l_sum / n;
  const double rp = l_mean + 3.0 * std::sqrt((l2_sum / n - l_mean * l_mean) * n / (n - 1));
  EXPECT_NEAR(rp, 0.02e-3, 0.003e-3);
}

struct Synthetic {
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> truth, measured, fixed;
};

Synthetic MakeData(const EccentricModel& model, const EccentricityParameters& p, int points,
                   double noise, std::mt19937_64& rng) {
  Synthetic s;
  s.q = Protocol(points);
  s.truth = EccentricModelPoints(model, s.q, p);
  std::normal_distribution<double> n(0.0, noise);
  for (const Eigen::Vector3d& x : s.truth)
    s.measured.push_back(x + Eigen::Vector3d(n(rng), n(rng), n(rng)) * (noise > 0));
  // Three points the error matrices do not move (the seed uses circle centres).
  s.fixed = {Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0.075, 0, 0.335),
             Eigen::Vector3d(0.2, 0.1, 0.6)};
  return s;
}

constexpr EccentricityOptions::Criterion kCriteria[] = {EccentricityOptions::Criterion::kPoints,
                                                        EccentricityOptions::Criterion::kPairs};

// Fails the test on any MuJoCo warning.
class IdentifyEccentricityTest : public testbed::testing::MujocoTest {};

TEST_F(IdentifyEccentricityTest, NoiselessDataRecoverTheInjectedMotion) {
  std::mt19937_64 rng(3);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const EccentricityParameters p = RandomParameters(rng);
  const Synthetic s = MakeData(model, p, 12, 0.0, rng);
  for (const auto criterion : kCriteria) {
    EccentricityOptions o;
    o.criterion = criterion;
    o.prior_weight_m = 1e-9;  // barely there: noiseless data, exact fit wanted
    const EccentricityResult r = IdentifyEccentricity(model, s.q, s.measured, s.fixed, o);
    EXPECT_GT(r.before.average_m, 2e-5) << r.FullReport();
    EXPECT_LT(r.after.average_m, 1e-8) << r.FullReport();
    // Three fixed points pin the model's frame (eq. 18: equal pair distances
    // to three fixed points and each other fix a congruent cloud; points:
    // the fixed points' residuals fix the frame correction), so the injected
    // motion is recovered wherever it was sampled, whatever unobservable
    // combination of the 90 numbers produced it.
    const std::vector<Eigen::Vector3d> fitted = EccentricModelPoints(model, s.q, r.parameters);
    double worst = 0.0;
    for (size_t k = 0; k < fitted.size(); ++k)
      worst = std::max(worst, (fitted[k] - s.truth[k]).norm());
    EXPECT_LT(worst, 1e-7) << r.FullReport();
  }
}

TEST_F(IdentifyEccentricityTest, NoisyDataReachTheNoiseFloor) {
  std::mt19937_64 rng(5);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const EccentricityParameters p = RandomParameters(rng);
  const double sigma = 3.75e-6;  // the seed's tracker at 2.5 m
  const Synthetic s = MakeData(model, p, 15, sigma, rng);
  for (const auto criterion : kCriteria) {
    EccentricityOptions o;
    o.criterion = criterion;
    const EccentricityResult r = IdentifyEccentricity(model, s.q, s.measured, s.fixed, o);
    // A pair distance error of two points with σ per axis has σ√2; its mean
    // absolute value is √(2/π)·σ√2 ≈ 1.13σ = 4.2 µm; the fit absorbs a little.
    EXPECT_LT(r.after.average_m, 1.2 * 1.13 * sigma) << r.FullReport();
    EXPECT_GT(r.after.average_m, 0.6 * 1.13 * sigma) << r.FullReport();
    // The motion itself: fitted points within a few σ of the true ones (RMS),
    // in the re-fitted frame (the fitted shape is what eq. 18 scores).
    const std::vector<Eigen::Vector3d> fitted =
        EccentricModelPoints(WithFrameCorrection(model, r), s.q, r.parameters);
    double ss = 0.0;
    for (size_t k = 0; k < fitted.size(); ++k) ss += (fitted[k] - s.truth[k]).squaredNorm();
    EXPECT_LT(std::sqrt(ss / fitted.size()), 3 * sigma) << r.FullReport();
  }
}

TEST_F(IdentifyEccentricityTest, OneJointsSweepLeavesTheOtherJointsFunctionsUnobservable) {
  // Joint 1 alone turns; joints 2–6 stay at home, where each of their error
  // functions D + a·sin q + b·cos q is seen at one angle q0 only: the
  // combinations (sin q0, −1, 0) and (cos q0, 0, −1) of (D, a, b) change
  // nothing measured, 2 per error, 50 in all.
  std::mt19937_64 rng(8);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const Eigen::VectorXd home = models::Kr5().q_home_rad;
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < 40; ++k) {
    Eigen::VectorXd qk = home;
    qk[0] = (-160.0 + 8.0 * k) * kDeg;
    q.push_back(qk);
  }
  const std::vector<Eigen::Vector3d> p = EccentricModelPoints(model, q, RandomParameters(rng));
  const std::vector<Eigen::Vector3d> fixed = {Eigen::Vector3d(0, 0, 0.2)};
  const EccentricityResult r = IdentifyEccentricity(model, q, p, fixed, {});
  // What it can see, it fits (the weakest kept and dropped directions leave
  // a few 1e-5 of the initial error).
  EXPECT_LT(r.after.average_m, 1e-4 * r.before.average_m) << r.FullReport();
  const Observability& o = r.observability;
  ASSERT_EQ(o.num_parameters(), 90);
  EXPECT_LE(o.rank, 90 - 50);
  EXPECT_GT(o.rank, 3);
  const Eigen::MatrixXd kept = o.directions.leftCols(o.rank);
  for (int j = 1; j < 6; ++j) {
    for (int e = 0; e < 5; ++e) {
      // Scaled coordinates: D, a and b of one error share one scale.
      for (const Eigen::Vector3d& dab :
           {Eigen::Vector3d(std::sin(home[j]), -1, 0), Eigen::Vector3d(std::cos(home[j]), 0, -1)}) {
        Eigen::VectorXd v = Eigen::VectorXd::Zero(90);
        for (int t = 0; t < 3; ++t) v[15 * j + 5 * t + e] = dab[t];
        EXPECT_LT((kept.transpose() * v.normalized()).norm(), 1e-6)
            << "joint " << j + 1 << " error " << e;
      }
    }
  }
}

// (D, A, φ) ↔ the sine–cosine vector (D, a, b) the observability basis uses.
Eigen::VectorXd SineCosine(const EccentricityParameters& p) {
  Eigen::VectorXd x = p.ToVector();
  for (int j = 0; j < p.num_joints(); ++j) {
    for (int e = 0; e < 5; ++e) {
      x[15 * j + 5 + e] = p.A(j, e) * std::cos(p.phi(j, e));
      x[15 * j + 10 + e] = p.A(j, e) * std::sin(p.phi(j, e));
    }
  }
  return x;
}
EccentricityParameters FromSineCosine(Eigen::VectorXd x, int n) {
  for (int j = 0; j < n; ++j) {
    for (int e = 0; e < 5; ++e) {
      const double a = x[15 * j + 5 + e], b = x[15 * j + 10 + e];
      x[15 * j + 5 + e] = std::hypot(a, b);
      x[15 * j + 10 + e] = std::atan2(b, a);
    }
  }
  return EccentricityParameters::FromVector(x, n);
}

TEST_F(IdentifyEccentricityTest, TruncatedFitRecoversWhatIsObservableAndMatchesTheFullFit) {
  // Random multi-joint poses. Motion whose parameters lie in the observable
  // subspace is recovered exactly, parameter by parameter; and the full
  // 90-parameter fit (no prior) predicts the same points at other poses:
  // where everything that matters is observable, truncation changes nothing.
  std::mt19937_64 rng(9);
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const std::vector<Eigen::VectorXd> q = RandomKr5Poses(150, rng);
  const std::vector<Eigen::Vector3d> fixed = {
      Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0.075, 0, 0.335), Eigen::Vector3d(0.2, 0.1, 0.6)};
  EccentricityOptions truncated;
  truncated.prior_weight_m = 0.0;
  // The observable subspace of these poses, from a first analysis.
  const EccentricityResult probe = IdentifyEccentricity(
      model, q, EccentricModelPoints(model, q, RandomParameters(rng)), fixed, truncated);
  const Observability& o = probe.observability;
  ASSERT_GT(o.rank, 45) << probe.FullReport();
  const Eigen::VectorXd y = SineCosine(RandomParameters(rng)).cwiseQuotient(o.scales);
  const Eigen::MatrixXd V = o.directions.leftCols(o.rank);
  const Eigen::VectorXd x_true = o.scales.cwiseProduct(V * (V.transpose() * y));
  const EccentricityParameters truth = FromSineCosine(x_true, 6);
  const std::vector<Eigen::Vector3d> p = EccentricModelPoints(model, q, truth);

  const EccentricityResult a = IdentifyEccentricity(model, q, p, fixed, truncated);
  const Eigen::VectorXd x_fit = SineCosine(a.parameters);
  for (int i = 0; i < 90; ++i) EXPECT_NEAR(x_fit[i], x_true[i], 1e-6 * o.scales[i]) << i;

  EccentricityOptions full = truncated;
  full.observable_only = false;
  const EccentricityResult b = IdentifyEccentricity(model, q, p, fixed, full);
  const std::vector<Eigen::VectorXd> fresh = RandomKr5Poses(50, rng);
  const std::vector<Eigen::Vector3d> pa = EccentricModelPoints(model, fresh, a.parameters);
  const std::vector<Eigen::Vector3d> pb = EccentricModelPoints(model, fresh, b.parameters);
  const std::vector<Eigen::Vector3d> pt = EccentricModelPoints(model, fresh, truth);
  for (size_t k = 0; k < fresh.size(); ++k) {
    EXPECT_LT((pa[k] - pt[k]).norm(), 1e-8) << k;
    EXPECT_LT((pb[k] - pt[k]).norm(), 1e-8) << k;
  }
}

TEST_F(IdentifyEccentricityTest, TooFewPointsAreRejected) {
  const EccentricModel model(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  const std::vector<Eigen::VectorXd> q(5, models::Kr5().q_home_rad);
  const std::vector<Eigen::Vector3d> p(5, Eigen::Vector3d::Zero());
  EXPECT_THROW(IdentifyEccentricity(model, q, p, {}, {}), std::invalid_argument);
  EXPECT_THROW(IdentifyEccentricity(model, q, std::vector<Eigen::Vector3d>(4), {}, {}),
               std::invalid_argument);
}

// Fails the test on any MuJoCo warning.
class EccentricityParametersTest : public testbed::testing::MujocoTest {};

TEST_F(EccentricityParametersTest, NormaliseKeepsTheFunction) {
  std::mt19937_64 rng(6);
  EccentricityParameters p = RandomParameters(rng);
  p.phi *= 6.0;  // far outside (−π/2, π/2]
  EccentricityParameters n = p;
  n.Normalise();
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < 5; ++k) {
      EXPECT_GT(n.phi(j, k), -kPi / 2);
      EXPECT_LE(n.phi(j, k), kPi / 2);
      for (const double q : {-2.0, 0.1, 1.7})
        EXPECT_NEAR(n.Evaluate(j, k, q), p.Evaluate(j, k, q), 1e-15);
    }
  }
  EXPECT_EQ(EccentricityParameters::FromVector(p.ToVector(), 6).ToVector(), p.ToVector());
}

}  // namespace
}  // namespace testbed::calib
