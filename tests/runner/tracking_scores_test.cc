// The tracking scores on signals whose answer is known: a delayed copy has
// that delay as its lag, a smooth error has no fast part while a one-sample
// spike is all fast, a parabola's peak acceleration is its curvature, and
// swings are counted only beyond the hysteresis band.

#include "runner/score/tracking_scores.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace testbed::runner::score {
namespace {

constexpr double kH = 0.004;  // 250 Hz, the follow_head control period
constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector3d> Sine(int n, double delay_s) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double t = i * kH - delay_s;
    out.emplace_back(0.01 * std::sin(2 * kPi * 0.4 * t), 0.005 * std::cos(2 * kPi * 0.3 * t), 0);
  }
  return out;
}

TEST(TrackingScoresTest, LagOfADelayedCopyIsItsDelay) {
  const int n = 2500;  // 10 s
  EXPECT_DOUBLE_EQ(EstimateLag(Sine(n, 0), Sine(n, 0.0), kH, 1.0), 0.0);
  EXPECT_NEAR(EstimateLag(Sine(n, 0), Sine(n, 0.28), kH, 1.0), 0.28, 1e-9);
  // A delay beyond the search range ends at its edge.
  EXPECT_NEAR(EstimateLag(Sine(n, 0), Sine(n, 1.5), kH, 1.0), 1.0, 1e-9);
}

TEST(TrackingScoresTest, FastPartSeparatesSpikesFromSlowErrors) {
  const int n = 1000;
  std::vector<Eigen::Vector3d> slow = Sine(n, 0), zero(n, Eigen::Vector3d::Zero());
  // A 0.4 Hz error is nearly constant over a 0.2 s window: its fast part is
  // (ωT)²/6 = (2π·0.4·0.1)²/6 ≈ 1.05 % of its 10 mm amplitude (the 0.3 Hz
  // component adds 0.6 % of 5 mm at right angles), so under 1.2 %, while
  // the spike below is all fast.
  const FastErrorStats smooth = FastErrors(slow, zero, kH, 0.1);
  EXPECT_LT(smooth.max_position, 0.012 * 0.01);
  EXPECT_GT(smooth.max_position, 0.010 * 0.01);
  EXPECT_DOUBLE_EQ(smooth.rms_orientation, 0.0);
  // One 1 mm spike: its fast part is the spike less its share of the
  // 51-sample average.
  std::vector<Eigen::Vector3d> spike = zero;
  spike[500] = Eigen::Vector3d(0.001, 0, 0);
  const FastErrorStats jab = FastErrors(spike, spike, kH, 0.1);
  EXPECT_NEAR(jab.max_position, 0.001 * (1.0 - 1.0 / 51.0), 1e-15);
  EXPECT_GT(jab.rms_position, 0.0);
  EXPECT_DOUBLE_EQ(jab.rms_position, jab.rms_orientation);
}

TEST(TrackingScoresTest, PeakAccelerationOfAParabolaIsItsCurvature) {
  // v(t) = a·t along y: constant acceleration a, differenced over 0.02 s.
  const double a = 0.7;
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 500; ++i) v.emplace_back(0, a * i * kH, 0);
  EXPECT_NEAR(PeakAcceleration(v, kH, 0.02), a, 1e-12);
  // A velocity step of 1 mm/s shows as 1 mm/s over the 0.02 s difference.
  std::vector<Eigen::Vector3d> step(100, Eigen::Vector3d::Zero());
  for (size_t i = 50; i < step.size(); ++i) step[i] = Eigen::Vector3d(0.001, 0, 0);
  EXPECT_NEAR(PeakAcceleration(step, kH, 0.02), 0.001 / 0.02, 1e-12);
}

TEST(TrackingScoresTest, ReversalsCountOnlySwingsBeyondTheBand) {
  EXPECT_EQ(Reversals({0.0, 0.2, -0.2, 0.2, -0.2}, 0.5), 0);  // noise inside the band
  EXPECT_EQ(Reversals({1.0, -1.0, 1.0, -1.0}, 0.5), 3);
  EXPECT_EQ(Reversals({1.0, 0.0, 0.3, -1.0}, 0.5), 1);  // the band does not reset the sign
  EXPECT_EQ(Reversals({}, 0.5), 0);
}

}  // namespace
}  // namespace testbed::runner::score
