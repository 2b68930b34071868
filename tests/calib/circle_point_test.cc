// Circle point method (seed 002 §3, §5): plane and circle fits with known
// answers, DH/Hayati parameters from known axes (incl. the parallel joints
// 2–3 and β2), the seed's sign conventions, the whole analysis on synthetic
// sweeps, and bad input.

#include "calib/circle_point.h"

#include "calib/circle_point_monte_carlo.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/kinematics/elementary_transforms.h"
#include "models/description/robot_catalog.h"
#include "tests/test_helpers.h"

namespace testbed::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Points on the circle (centre c, unit axis n, radius r) at angles θ_k, turning
// counter-clockwise about n as θ grows.
std::vector<Eigen::Vector3d> CirclePoints(const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                                          double r, const std::vector<double>& theta) {
  Eigen::Vector3d u = n.unitOrthogonal();
  const Eigen::Vector3d v = n.cross(u);
  std::vector<Eigen::Vector3d> out;
  for (const double t : theta) out.push_back(c + r * (std::cos(t) * u + std::sin(t) * v));
  return out;
}

std::vector<double> Angles(double start, double end, int count) {
  std::vector<double> out;
  for (int k = 0; k < count; ++k) out.push_back(start + (end - start) * k / (count - 1));
  return out;
}

// The seed's KR5 geometry: Table 3 "Avg. 2–6" (deviations from Table 1).
models::KinematicChain SeedKr5() {
  std::vector<models::JointGeometry> j = models::Kr5().chain.joints();
  j[0].d_m += 0.2389e-3;
  j[2].d_m += -0.3457e-3;
  j[3].d_m += 0.2779e-3;
  j[4].d_m += 0.0063e-3;
  const double dtheta[5] = {0.0803, -0.0288, -0.0512, 0.2123, 0.0611};
  const double da[5] = {-0.1633, 0.3405, 0.2756, -0.0318, -0.0003};
  const double dalpha[5] = {0.0171, 0.0077, -0.0298, 0.0290, 0.0182};
  for (int i = 0; i < 5; ++i) {
    j[static_cast<size_t>(i)].theta_offset_rad += dtheta[i] * kDeg;
    j[static_cast<size_t>(i)].a_m += da[i] * 1e-3;
    j[static_cast<size_t>(i)].alpha_rad += dalpha[i] * kDeg;
  }
  j[1].beta_rad = 0.0541 * kDeg;
  return models::KinematicChain(j);
}

// Axes of a chain at q in M (the chain's base is M's frame B).
std::vector<JointAxis> AxesOf(const models::KinematicChain& chain, const Eigen::VectorXd& q) {
  models::ChainData data = chain.MakeData();
  chain.ForwardKinematics(q, &data);
  std::vector<JointAxis> axes;
  for (const Eigen::Isometry3d& X : data.X_WJ) axes.push_back({X.translation(), X.linear().col(2)});
  return axes;
}

void ExpectTablesNear(const models::KinematicChain& expected, const models::KinematicChain& actual,
                      double tol_m, double tol_rad) {
  const auto& e = expected.joints();
  const auto& a = actual.joints();
  ASSERT_EQ(e.size(), a.size());
  for (size_t i = 0; i + 1 < e.size(); ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_NEAR(e[i].a_m, a[i].a_m, tol_m);
    EXPECT_NEAR(e[i].d_m, a[i].d_m, tol_m);
    EXPECT_NEAR(e[i].alpha_rad, a[i].alpha_rad, tol_rad);
    EXPECT_NEAR(e[i].theta_offset_rad, a[i].theta_offset_rad, tol_rad);
    EXPECT_NEAR(e[i].beta_rad, a[i].beta_rad, tol_rad);
  }
}

TEST(FitPlane, RecoversAKnownPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 3).normalized();
  const std::vector<Eigen::Vector3d> p =
      CirclePoints(Eigen::Vector3d(0.1, -0.2, 0.3), n, 0.2, Angles(0, 2, 7));
  const PlaneFit fit = FitPlane(p);
  EXPECT_NEAR(std::abs(fit.normal.dot(n)), 1.0, 1e-12);
  EXPECT_LT(fit.rms_m, 1e-12);
}

TEST(FitPlane, RejectsTooFewCoincidentAndCollinearPoints) {
  EXPECT_THROW(FitPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}),
               std::invalid_argument);
  EXPECT_THROW(
      FitPlane({Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()}),
      std::invalid_argument);
  try {
    FitPlane({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2),
              Eigen::Vector3d(3, 3, 3)});
    FAIL() << "collinear points accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos) << e.what();
  }
}

TEST(FitCircle, ExactPointsGiveTheCircleAndTheRotationSense) {
  const Eigen::Vector3d c(0.3, -0.1, 0.5), n = Eigen::Vector3d(-0.2, 0.4, 1.0).normalized();
  const std::vector<double> theta = Angles(-1.0, 2.5, 12);
  const CircleFit fit = FitCircle(CirclePoints(c, n, 0.15, theta), theta);
  EXPECT_EQ(fit.status, CircleFit::Status::kOk) << fit.message;
  EXPECT_LT((fit.center - c).norm(), 1e-10);
  EXPECT_NEAR(fit.radius_m, 0.15, 1e-10);
  EXPECT_LT((fit.axis - n).norm(), 1e-10);
  EXPECT_NEAR(fit.arc_deg, 3.5 / kDeg, 1e-6);
  // The same points read with a joint turning the other way: opposite axis.
  std::vector<double> reversed;
  for (const double t : theta) reversed.push_back(-t);
  EXPECT_LT((FitCircle(CirclePoints(c, n, 0.15, theta), reversed).axis + n).norm(), 1e-10);
}

TEST(FitCircle, NoisyCentreErrorsMatchTheReportedSigma) {
  // 200 seeded trials of 15 points over 160° with 5 µm noise: the centre
  // error over its reported σ must look like a 2-D Gaussian radius (mean of
  // |e|²/σ² ≤ 2, with margin for σ being the larger principal axis).
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 5e-6);
  const Eigen::Vector3d c(0.0, 0.2, 0.4), n = Eigen::Vector3d::UnitZ();
  const std::vector<double> theta = Angles(0.0, 160 * kDeg, 15);
  double sum = 0.0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::vector<Eigen::Vector3d> p = CirclePoints(c, n, 0.3, theta);
    for (Eigen::Vector3d& x : p) x += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    CircleFitOptions o;
    o.point_sigma_m = 0.0;  // σ from the residuals alone
    const CircleFit fit = FitCircle(p, theta, o);
    const Eigen::Vector3d e = fit.center - c;
    sum += (e - e.dot(n) * n).squaredNorm() / (fit.center_sigma_m * fit.center_sigma_m);
  }
  EXPECT_LT(sum / trials, 2.5);
  EXPECT_GT(sum / trials, 0.5);
}

TEST(FitCircle, BadInputIsRejectedOrFlagged) {
  const Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::UnitZ();
  const std::vector<double> three = Angles(0, 1, 3);
  EXPECT_THROW(FitCircle(CirclePoints(c, n, 0.1, three), three), std::invalid_argument);  // too few
  const std::vector<double> ten = Angles(0, 2, 10);
  EXPECT_THROW(FitCircle(CirclePoints(c, n, 0.1, ten), std::vector<double>(10, 0.3)),
               std::invalid_argument);
  EXPECT_THROW(FitCircle(CirclePoints(c, n, 0.1, ten), three), std::invalid_argument);  // sizes
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k < 6; ++k) line.push_back(Eigen::Vector3d(k, 0, 0));
  EXPECT_THROW(FitCircle(line, Angles(0, 1, 6)), std::invalid_argument);
  // A 5° arc: fitted, but declared ill-conditioned with the reason.
  const std::vector<double> short_arc = Angles(0, 5 * kDeg, 10);
  const CircleFit fit = FitCircle(CirclePoints(c, n, 0.1, short_arc), short_arc);
  EXPECT_EQ(fit.status, CircleFit::Status::kIllConditioned);
  EXPECT_NE(fit.message.find("arc of 5.0 deg"), std::string::npos) << fit.message;
  EXPECT_TRUE(std::isfinite(fit.center_sigma_m));
  // A joint that hardly moved: its readings are noise about one point, and
  // however wide an "arc" a fit finds in them, the encoder says otherwise.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 5e-6);
  std::vector<Eigen::Vector3d> scatter;
  std::vector<double> still;
  for (int k = 0; k < 20; ++k) {
    scatter.push_back(Eigen::Vector3d(0.3 + noise(rng), 0.1 + noise(rng), 0.2 + noise(rng)));
    still.push_back(0.17 + 1e-6 * k);
  }
  const CircleFit noise_fit = FitCircle(scatter, still);
  EXPECT_EQ(noise_fit.status, CircleFit::Status::kIllConditioned);
  EXPECT_NE(noise_fit.message.find("the joint turned only"), std::string::npos)
      << noise_fit.message;
}

TEST(ChainFromAxes, NominalKr5AxesGiveTable1WithTheSeedsSigns) {
  const models::KinematicChain& nominal = models::Kr5().chain;
  const Eigen::VectorXd q = models::Kr5().q_home_rad;
  const CirclePointChain cp =
      ChainFromAxes(AxesOf(nominal, q), Eigen::Isometry3d::Identity(), nominal, q);
  ExpectTablesNear(nominal, cp.chain, 1e-12, 1e-12);
  // Table 1's signs: θ3 = +90°, θ5 = +180°, every α = +90° but α2.
  const auto& t = cp.chain.joints();
  EXPECT_NEAR(t[2].theta_offset_rad, 90 * kDeg, 1e-12);
  EXPECT_NEAR(t[4].theta_offset_rad, 180 * kDeg, 1e-12);
  for (const int i : {0, 2, 3, 4})
    EXPECT_NEAR(t[static_cast<size_t>(i)].alpha_rad, 90 * kDeg, 1e-12);
}

TEST(ChainFromAxes, SeedGeometryWithBeta2IsRecoveredInAnyMeasurementFrame) {
  const models::KinematicChain truth = SeedKr5();
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, 1.2, -0.7, 0.4, 1.1, -0.2).finished();
  // The tracker frame M: arbitrary; the base frame B is known in M.
  const Eigen::Isometry3d X_MB =
      models::PoseFromXyzRpy(Eigen::Vector3d(-1.9, 0.7, -0.6), Eigen::Vector3d(0.1, -0.2, 2.5));
  std::vector<JointAxis> axes = AxesOf(truth, q);
  for (JointAxis& a : axes) {
    a.point = X_MB * a.point + 0.37 * (X_MB.linear() * a.direction);  // any point on the axis
    a.direction = X_MB.linear() * a.direction;
  }
  const CirclePointChain cp = ChainFromAxes(axes, X_MB, models::Kr5().chain, q);
  ExpectTablesNear(truth, cp.chain, 1e-10, 1e-10);
  EXPECT_NEAR(cp.chain.joints()[1].beta_rad, 0.0541 * kDeg, 1e-10);
  EXPECT_LT((cp.X_M0.matrix() - X_MB.matrix()).norm(), 1e-10);
}

TEST(ChainFromAxes, AlphaFollowsEquations6And7) {
  // Two joints: axis 2 turned by +30° about x1 (α1 = +30°), a1 = 0.2 m;
  // then turned the other way (α1 = −30°), with a nominal of −30°.
  for (const double alpha : {30 * kDeg, -30 * kDeg}) {
    const models::KinematicChain truth(
        {{models::JointConvention::kDenavitHartenberg, 0.2, alpha, 0.1, 0.0, 0.0},
         {models::JointConvention::kDenavitHartenberg, 0.0, 0.0, 0.0, 0.0, 0.0}});
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
    const CirclePointChain cp =
        ChainFromAxes(AxesOf(truth, q), Eigen::Isometry3d::Identity(), truth, q);
    EXPECT_NEAR(cp.chain.joints()[0].alpha_rad, alpha, 1e-12);
    EXPECT_NEAR(cp.chain.joints()[0].a_m, 0.2, 1e-12);
    EXPECT_NEAR(cp.chain.joints()[0].d_m, 0.1, 1e-12);
  }
}

TEST(ChainFromAxes, ParallelDhAxesAreRejected) {
  const models::KinematicChain two(
      {{models::JointConvention::kDenavitHartenberg, 0.2, 0.0, 0.0, 0.0, 0.0},
       {models::JointConvention::kDenavitHartenberg, 0.0, 0.0, 0.0, 0.0, 0.0}});
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(ChainFromAxes(AxesOf(two, q), Eigen::Isometry3d::Identity(), two, q),
               std::invalid_argument);
}

// Synthetic protocol: each joint sweeps alone from the home pose.
std::vector<JointSweep> Sweeps(const models::KinematicChain& chain, const Eigen::Vector3d& r_F,
                               int points, double noise_m, std::mt19937_64* rng) {
  const Eigen::VectorXd home = models::Kr5().q_home_rad;
  const double range[6][2] = {{167, -167}, {5, 162},  {-145, 114},
                              {177, -177}, {90, -90}, {178, -178}};
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<JointSweep> out;
  for (int j = 0; j < 6; ++j) {
    JointSweep s;
    s.joint = j;
    for (int k = 0; k < points; ++k) {
      Eigen::VectorXd q = home;
      if (j == 1) q[2] = 0.0;  // the forearm in line while joint 2 sweeps
      q[j] = (range[j][0] + (range[j][1] - range[j][0]) * k / points) * kDeg;
      Eigen::Vector3d p = chain.ToolPose(q) * r_F;
      if (noise_m > 0) p += Eigen::Vector3d(noise(*rng), noise(*rng), noise(*rng));
      s.q.push_back(q);
      s.p_M.push_back(p);
    }
    out.push_back(s);
  }
  return out;
}

TEST(AnalyseCirclePoint, NoiselessSweepsRecoverTheTableAndTheReflector) {
  models::KinematicChain truth = SeedKr5();
  const Eigen::Isometry3d X_MB =
      models::PoseFromXyzRpy(Eigen::Vector3d(-2.0, -1.2, -1.0), Eigen::Vector3d(0, 0, 0.5));
  truth.set_base(X_MB);
  const Eigen::Vector3d r_F(0.1, 0.0, 0.03);
  const std::vector<JointSweep> sweeps = Sweeps(truth, r_F, 20, 0.0, nullptr);
  const CirclePointResult result = AnalyseCirclePoint(sweeps, X_MB, models::Kr5().chain);
  EXPECT_TRUE(result.well_conditioned) << result.FullReport();
  ExpectTablesNear(truth, result.model.chain, 1e-9, 1e-9);
  EXPECT_LT((result.reflector_F - r_F).norm(), 1e-9);
  // Table 3 rows of the KR5: d1 d3 d4 d5, θ1–θ5, a1–a5, α1–α5, β2.
  const std::vector<TableRow> rows = Table3Rows(result.model.chain);
  ASSERT_EQ(rows.size(), 20u);
  EXPECT_EQ(rows[0].name, "d1");
  EXPECT_EQ(rows[1].name, "d3");
  EXPECT_EQ(rows.back().name, "beta2");
  EXPECT_NEAR(rows.back().value, 0.0541, 1e-7);
}

// The table's Monte Carlo σ: none without noise, and (a linear analysis at
// 10-20 µm) twice as much with twice the noise on the same draws.
TEST(TableRowSigmas, ScaleWithTheNoiseAndVanishWithout) {
  models::KinematicChain truth = SeedKr5();
  const Eigen::Isometry3d X_MB =
      models::PoseFromXyzRpy(Eigen::Vector3d(-2.0, -1.2, -1.0), Eigen::Vector3d(0, 0, 0.5));
  truth.set_base(X_MB);
  const std::vector<JointSweep> sweeps =
      Sweeps(truth, Eigen::Vector3d(0.1, 0.0, 0.03), 20, 0.0, nullptr);
  const CirclePointResult result = AnalyseCirclePoint(sweeps, X_MB, models::Kr5().chain);
  const std::vector<Eigen::Vector3d> nests = {
      {0.17, 0.1, 0.01}, {-0.17, 0.1, 0.01}, {0, -0.2, 0.01}};
  auto isotropic = [](double sigma_m) {
    return [sigma_m](const Eigen::Vector3d& p, std::mt19937_64& rng) {
      std::normal_distribution<double> unit(0.0, 1.0);
      const double a = unit(rng), b = unit(rng), c = unit(rng);
      return Eigen::Vector3d(p + sigma_m * Eigen::Vector3d(a, b, c));
    };
  };
  TableMonteCarloOptions options;
  options.trials = 20;
  std::mt19937_64 rng0(9), rng1(9), rng2(9);
  const std::vector<double> none = TableRowSigmas(result, sweeps, nests, X_MB, models::Kr5().chain,
                                                  isotropic(0.0), options, rng0);
  const std::vector<double> small = TableRowSigmas(result, sweeps, nests, X_MB, models::Kr5().chain,
                                                   isotropic(10e-6), options, rng1);
  const std::vector<double> large = TableRowSigmas(result, sweeps, nests, X_MB, models::Kr5().chain,
                                                   isotropic(20e-6), options, rng2);
  ASSERT_EQ(small.size(), 20u);
  for (size_t k = 0; k < small.size(); ++k) {
    EXPECT_LT(none[k], 1e-9) << k;  // mm or deg: rounding only
    EXPECT_GT(small[k], 1e-5) << k;
    // Same draws, doubled: linear to first order; the second-order terms of
    // a 20 µm perturbation on 0.1-0.3 m arms are below 1e-3 relative.
    EXPECT_NEAR(large[k] / small[k], 2.0, 0.02) << k;
  }
}

TEST(AnalyseCirclePoint, TooFewPointsOnACircleSaysWhichJoint) {
  std::vector<JointSweep> sweeps =
      Sweeps(models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03), 10, 0.0, nullptr);
  sweeps[3].p_M.resize(2);
  sweeps[3].q.resize(2);
  try {
    AnalyseCirclePoint(sweeps, Eigen::Isometry3d::Identity(), models::Kr5().chain);
    FAIL() << "accepted 2 points";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 4"), std::string::npos) << e.what();
  }
}

TEST(PairwiseDistanceErrors, AverageAndMaxOverAllPairs) {
  const std::vector<Eigen::Vector3d> a = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  const std::vector<Eigen::Vector3d> b = {{0, 0, 0}, {1.1, 0, 0}, {0, 2, 0}};
  const DistanceErrors e = PairwiseDistanceErrors(a, b);
  EXPECT_EQ(e.pairs, 3);
  EXPECT_NEAR(e.max_m, 0.1, 1e-12);
  const double d12 = std::abs(std::sqrt(5.0) - std::sqrt(1.21 + 4.0));
  EXPECT_NEAR(e.average_m, (0.1 + 0.0 + d12) / 3, 1e-12);
  EXPECT_THROW(PairwiseDistanceErrors(a, {b[0]}), std::invalid_argument);
}

TEST(FitFrameFromPoints, RecoversAPose) {
  const Eigen::Isometry3d X =
      models::PoseFromXyzRpy(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.3, -0.1, 2.0));
  const std::vector<Eigen::Vector3d> b = {{0.2, 0, 0.01}, {-0.1, 0.17, 0.01}, {-0.1, -0.17, 0.01}};
  std::vector<Eigen::Vector3d> m;
  for (const auto& p : b) m.push_back(X * p);
  EXPECT_LT((FitFrameFromPoints(b, m).matrix() - X.matrix()).norm(), 1e-12);
  EXPECT_THROW(FitFrameFromPoints({b[0], b[1]}, {m[0], m[1]}), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::calib
