// Seed 004's filters against known signals: the moving median with k-sigma
// rejection (§4) and the per-axis observer ("Kalman filter", eq. 2.21–2.22)
// whose steady state follows from its gains analytically.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "control/axis_kalman.h"
#include "control/median_filter.h"

namespace testbed::control {
namespace {

MovingMedianRejector::Options MedianOptions(int window, double k) {
  MovingMedianRejector::Options o;
  o.window = window;
  o.k_sigma = k;
  o.sigma = 1.0;
  return o;
}

TEST(MovingMedianRejector, MedianOfKnownWindows) {
  MovingMedianRejector f(MedianOptions(5, 0.0));
  for (double x : {5.0, 1.0, 4.0}) f.Push(x);
  EXPECT_DOUBLE_EQ(f.median(), 4.0);  // {1, 4, 5}
  f.Push(2.0);
  EXPECT_DOUBLE_EQ(f.median(), 3.0);  // {1, 2, 4, 5}: mean of the middle two
  f.Push(3.0);
  f.Push(100.0);  // drops 5: {1, 4, 2, 3, 100}
  EXPECT_DOUBLE_EQ(f.median(), 3.0);
}

TEST(MovingMedianRejector, RejectsAnOutlierAndKeepsTheMedian) {
  MovingMedianRejector f(MedianOptions(11, 10.0));
  for (int i = 0; i < 11; ++i) EXPECT_TRUE(f.Push(0.1 * (i % 3)));
  EXPECT_FALSE(f.Push(25.0));  // 25 σ away
  EXPECT_TRUE(f.Push(9.0));    // 9 σ: within 10 σ
  // Both entered the raw window (dropping two of the oldest samples); the
  // median of {0.2, 0, 0.1, 0.2, 0, 0.1, 0.2, 0, 0.1, 25, 9} is still 0.1.
  EXPECT_NEAR(f.median(), 0.1, 1e-12);
}

// On white Gaussian noise a 2 σ test rejects P(|n − med| > 2σ): the median of
// 25 samples has variance ≈ (π/2)/25·σ², so |n − med| has σ ≈ 1.031 and the
// rejected fraction is 2·(1 − Φ(2/1.031)) ≈ 5.2 %. 40 000 samples: the
// binomial standard error is 0.11 %, so [4.5 %, 6.0 %] is > 6 σ wide.
TEST(MovingMedianRejector, TwoSigmaRejectsTheGaussianTail) {
  MovingMedianRejector f(MedianOptions(25, 2.0));
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  int rejected = 0;
  const int count = 40000;
  for (int i = 0; i < count; ++i) rejected += f.Push(n(rng)) ? 0 : 1;
  const double fraction = static_cast<double>(rejected) / count;
  EXPECT_GT(fraction, 0.045);
  EXPECT_LT(fraction, 0.060);
}

// The lock-out (issue 11): the head steps by 20 σ and stays. A window of
// accepted samples only would keep its old median and reject every later
// sample for good; the raw window follows: once more than half of it holds
// the new level, the median is there and the samples pass again.
TEST(MovingMedianRejector, AStepIsAcceptedOnceTheWindowHasFollowed) {
  MovingMedianRejector f(MedianOptions(25, 2.0));
  for (int i = 0; i < 25; ++i) EXPECT_TRUE(f.Push(0.0));
  int rejected = 0;
  int last_rejected = -1;
  for (int i = 0; i < 200; ++i) {
    if (!f.Push(20.0)) {
      ++rejected;
      last_rejected = i;
    }
  }
  // 12 old samples outvoted: the median jumps on the 13th new sample.
  EXPECT_EQ(rejected, 12);
  EXPECT_EQ(last_rejected, 11);
  EXPECT_DOUBLE_EQ(f.median(), 20.0);
}

// A ramp of 3 σ per sample on noise σ: faster than a 2 σ band around a
// median that lags by half the window. The raw window keeps lagging by the
// same 12 samples (it never locks out, the rejection is what a 2 σ band
// around a lagging median gives); and at rest again, after the ramp, every
// sample passes within a window length.
TEST(MovingMedianRejector, RecoversAtRestAfterARampFasterThanTheBand) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  MovingMedianRejector f(MedianOptions(25, 2.0));
  double lag = 0.0;
  for (int i = 0; i < 400; ++i) {
    const double truth = 3.0 * i;
    f.Push(truth + n(rng));
    if (i >= 100) lag += truth - f.median();
  }
  lag /= 300;
  EXPECT_NEAR(lag, 36.0, 1.5);  // 12 samples · 3 σ; the median of noise scatters ≈ 0.25 σ
  const double rest = 3.0 * 399;
  int rejected_late = 0;
  for (int i = 0; i < 400; ++i) {
    const bool ok = f.Push(rest + n(rng));
    if (i >= 25 && !ok) ++rejected_late;
  }
  // At rest the 2 σ tail alone: ≈ 5.2 % of 375 samples (≈ 20 ± 4.3).
  EXPECT_LT(rejected_late, 40);
  EXPECT_NEAR(f.median(), rest, 0.5);
}

AxisKalman::Options KalmanOptions(double kp, double kv) {
  AxisKalman::Options o;
  o.kp_per_s = kp;
  o.kv_per_s = kv;
  o.h_s = 0.004;
  return o;
}

// Eq. 2.22 with constant measurements: the pose error shrinks by exactly
// (1 − h·kp) per step, the velocity error by (1 − h·kv).
TEST(AxisKalman, ConvergesGeometricallyWithTheGains) {
  AxisKalman f(KalmanOptions(16.0, 2.0));
  f.Reset(0.0, 0.0);
  const double x = 0.01, v = 0.0;
  for (int k = 1; k <= 50; ++k) {
    f.Update(x, true, v, 0.0);
    EXPECT_NEAR(x - f.pose(), x * std::pow(1.0 - 0.004 * 16.0, k), 1e-15);
  }
  AxisKalman g(KalmanOptions(1.0, 2.0));
  g.Reset(0.0, 0.0);
  for (int k = 1; k <= 50; ++k) g.Update(0.0, true, 0.02, 0.0);
  EXPECT_NEAR(0.02 - g.velocity(), 0.02 * std::pow(1.0 - 0.004 * 2.0, 50), 1e-15);
}

// Steady state for a head moving at w with the platform still: the pose
// estimate lags by w/kp (exactly, also in discrete time); with the platform
// accelerating at a (u = a) and its velocity measured, the velocity
// estimate is exact (the model is right) — and with u = 0 it lags by a/kv.
TEST(AxisKalman, SteadyStateLagsMatchTheAnalyticGains) {
  const double h = 0.004, kp = 16.0, kv = 2.0, w = 0.05, a = 0.2;
  AxisKalman f(KalmanOptions(kp, kv));
  f.Reset(0.0, 0.0);
  for (int k = 0; k < 5000; ++k) f.Update(w * k * h, true, 0.0, 0.0);
  EXPECT_NEAR(w * 5000 * h - f.pose(), w / kp, 1e-12);

  AxisKalman with_u(KalmanOptions(kp, kv)), without_u(KalmanOptions(kp, kv));
  with_u.Reset(0.0, 0.0);
  without_u.Reset(0.0, 0.0);
  for (int k = 0; k < 5000; ++k) {
    with_u.Update(0.0, true, a * k * h, a);
    without_u.Update(0.0, true, a * k * h, 0.0);
  }
  EXPECT_NEAR(with_u.velocity(), a * 5000 * h, 1e-9);
  EXPECT_NEAR(a * 5000 * h - without_u.velocity(), a / kv, 1e-9);
}

// White noise σ on the pose: the first-order recursion e' = (1 − hkp)e +
// hkp·n has stationary variance σ²·hkp/(2 − hkp). 200 000 samples give the
// variance to ~1 % (its estimate's relative error ≈ √(2τ/N) with τ ≈ 16
// correlation steps); 5 % tolerance.
TEST(AxisKalman, NoiseReductionMatchesTheGain) {
  const double h = 0.004, kp = 16.0, sigma = 1e-3;
  AxisKalman f(KalmanOptions(kp, 2.0));
  f.Reset(0.0, 0.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, sigma);
  double sum2 = 0.0;
  const int count = 200000;
  for (int k = 0; k < count + 1000; ++k) {
    f.Update(n(rng), true, 0.0, 0.0);
    if (k >= 1000) sum2 += f.pose() * f.pose();
  }
  const double expected = sigma * sigma * h * kp / (2.0 - h * kp);
  EXPECT_NEAR(sum2 / count / expected, 1.0, 0.05);
}

TEST(AxisKalman, RejectedPoseSampleOnlyIntegratesThePlatformVelocity) {
  AxisKalman f(KalmanOptions(16.0, 2.0));
  f.Reset(0.02, 0.1);
  f.Update(0.5, false, 0.1, 0.0);
  EXPECT_DOUBLE_EQ(f.pose(), 0.02 - 0.004 * 0.1);
  EXPECT_DOUBLE_EQ(f.velocity(), 0.1);
}

TEST(AxisKalman, RejectsUnstableDiscretisation) {
  AxisKalman::Options o = KalmanOptions(300.0, 2.0);
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(AxisKalman{o}, std::invalid_argument);
}

}  // namespace
}  // namespace testbed::control
