// The seeded head motion (sim/head_motion.h) and the VL6180X polling
// schedule (sim/vl6180x.h) against what their options promise.

#include "sim/head_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/vl6180x.h"

namespace testbed::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(HeadMotion, SameSeedSameMotionStartsAtRestPose) {
  HeadMotionOptions o;
  ASSERT_TRUE(HeadMotionPreset("rest", &o));
  const HeadMotion a(o, 7), b(o, 7), c(o, 8);
  EXPECT_EQ(a.OffsetAt(0.0).norm(), 0.0);
  double differs = 0.0;
  for (double t = 0.0; t < o.duration_s; t += 0.7) {
    EXPECT_EQ((a.OffsetAt(t) - b.OffsetAt(t)).norm(), 0.0);
    differs = std::max(differs, (a.OffsetAt(t) - c.OffsetAt(t)).norm());
  }
  EXPECT_GT(differs, 1e-4);
}

// Only a jerk (no sway, drift or shifts): the head is at the full distance
// along the direction after the jerk's duration, held, and back at the end.
TEST(HeadMotion, JerkCoversItsDistanceAndReturns) {
  HeadMotionOptions o;
  o.duration_s = 10.0;
  o.jerk_times_s = {2.0};
  o.jerk_direction = Eigen::Vector3d(2.0, 0.0, 0.0);  // normalised inside
  o.jerk_distance_m = 0.04;
  o.jerk_duration_s = 0.75;
  o.jerk_hold_s = 1.0;
  o.jerk_return_s = 2.0;
  const HeadMotion m(o, 1);
  EXPECT_NEAR(m.OffsetAt(1.99).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.OffsetAt(2.75)[0], 0.04, 1e-12);
  EXPECT_NEAR(m.OffsetAt(3.7)[0], 0.04, 1e-12);
  EXPECT_NEAR(m.OffsetAt(5.75).norm(), 0.0, 1e-12);
  // Quintic: peak speed 1.875 · d / T at mid-move.
  const double v = (m.OffsetAt(2.3755)[0] - m.OffsetAt(2.3745)[0]) / 1e-3;
  EXPECT_NEAR(v, 1.875 * 0.04 / 0.75, 1e-4);
}

// Turns alternate yaw and pitch within [½, 1] of their maxima.
TEST(HeadMotion, TurnsAlternateYawAndPitchWithinTheirAmplitudes) {
  HeadMotionOptions o;
  o.duration_s = 60.0;
  o.turn_every_s = 8.0;
  o.turn_start_s = 2.0;
  o.turn_yaw_rad = 20 * kDeg;
  o.turn_pitch_rad = 10 * kDeg;
  o.turn_duration_s = 1.5;
  o.turn_hold_s = 2.0;
  const HeadMotion m(o, 3);
  for (int k = 0; k < 7; ++k) {
    const HeadTrajectory::Offset6 held = m.OffsetAt(2.0 + 8.0 * k + 2.5);
    const bool yaw = k % 2 == 0;
    const double a = std::abs(held[yaw ? 5 : 4]), other = std::abs(held[yaw ? 4 : 5]);
    const double max = yaw ? o.turn_yaw_rad : o.turn_pitch_rad;
    EXPECT_GE(a, 0.5 * max - 1e-12) << k;
    EXPECT_LE(a, max + 1e-12) << k;
    EXPECT_EQ(other, 0.0) << k;
    EXPECT_NEAR(m.OffsetAt(2.0 + 8.0 * k + 5.0).norm(), 0.0, 1e-12) << k;
  }
}

TEST(HeadMotion, RejectsInvalidOptionsAndUnknownPresets) {
  HeadMotionOptions o;
  EXPECT_FALSE(HeadMotionPreset("sleep", &o));
  o = HeadMotionOptions();
  o.jerk_times_s = {500.0};
  EXPECT_THROW(HeadMotion(o, 1), std::invalid_argument);
  o = HeadMotionOptions();
  o.sway_min_hz = 0.5;
  o.sway_max_hz = 0.2;
  EXPECT_THROW(HeadMotion(o, 1), std::invalid_argument);
}

// Seven sensors in turn, 10.9 ms slots: each samples at 1/(7·10.9 ms), its
// slot k·10.9 ms after the first plus 3.7 ms (pre-calibration and half the
// convergence), published when its slot ends.
TEST(Vl6180xTiming, PollingScheduleFollowsTheSlots) {
  Vl6180xTiming t;
  EXPECT_NEAR(t.SlotTime(), 0.0109, 1e-12);
  std::vector<Vl6180xOptions> o(7);
  ApplyPollingSchedule(t, {0, 2, 4, 6, 1, 3, 5}, &o);
  const std::vector<int> slot_of = {0, 4, 1, 5, 2, 6, 3};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(o[static_cast<size_t>(i)].update_rate_hz, 1.0 / (7 * 0.0109), 1e-9);
    EXPECT_NEAR(o[static_cast<size_t>(i)].phase_s,
                slot_of[static_cast<size_t>(i)] * 0.0109 + 0.0037, 1e-12);
    EXPECT_NEAR(o[static_cast<size_t>(i)].latency_s, 0.0109 - 0.0037, 1e-12);
    std::string why;
    EXPECT_TRUE(o[static_cast<size_t>(i)].IsValid(&why)) << why;
  }
  EXPECT_THROW(ApplyPollingSchedule(t, {0, 0, 1, 2, 3, 4, 5}, &o), std::invalid_argument);
  t.convergence_s = -1.0;
  EXPECT_THROW(ApplyPollingSchedule(t, {0, 1, 2, 3, 4, 5, 6}, &o), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::sim
