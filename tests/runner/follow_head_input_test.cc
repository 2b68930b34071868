// Bad follow_head settings give exit 2 and one located message: the head
// motion, the sensor timing and the safety settings (issue 11), each checked
// by `validate` on yumi_head_rest.yaml with one override.

#include <gtest/gtest.h>

#include <string>

#include "tests/runner/cli_runner.h"

namespace {

using testbed::testing::RunCli;

struct BadSetting {
  const char* override_arg;      // --set argument
  const char* expected_message;  // must appear verbatim
};

class FollowHeadBadSetting : public ::testing::TestWithParam<BadSetting> {};

TEST_P(FollowHeadBadSetting, ExitsTwoWithALocatedMessage) {
  const BadSetting& c = GetParam();
  const std::string file = std::string(TESTBED_SCENARIOS_DIR) + "/yumi_head_rest.yaml";
  const auto r = RunCli("validate " + file + " --set '" + c.override_arg + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expected_message), std::string::npos)
      << "expected \"" << c.expected_message << "\" in:\n"
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Issue11, FollowHeadBadSetting,
    ::testing::Values(
        BadSetting{
            "steps.follow.motion.preset=sleep",
            "steps[0].motion.preset: unknown preset 'sleep' (known: rest, turns, turns_fast, jerk, "
            "jerk_back, jerk_left, jerk_right, jerk_up, jerk_down, jerk_diagonal, "
            "jerk_diagonal_back)"},
        BadSetting{"steps.follow.motion.swey={}", "steps[0].motion.swey: unknown key 'swey'"},
        BadSetting{"steps.follow.motion.sway.frequency_hz=[0.3, 0.2]",
                   "steps[0].motion.sway.frequency_hz: expected [min, max] with min <= max"},
        BadSetting{"steps.follow.motion.jerks={times_s: [500]}",
                   "steps[0].motion: invalid head motion: jerk times must lie within"},
        BadSetting{"steps.follow.path={offsets_mm_deg: [[0,0,0,0,0,0],[1,0,0,0,0,0]], "
                   "durations_s: [1]}",
                   "expected exactly one of 'path' (waypoints) and 'motion'"},
        BadSetting{"steps.follow.sensors.poll_order=[0, 0, 1, 2, 3, 4, 5]",
                   "steps[0].sensors.poll_order: expected each sensor index 0-6 exactly once"},
        BadSetting{"steps.follow.sensors.timing.convergence_ms=-1",
                   "steps[0].sensors.timing.convergence_ms: expected a number in [0, 100], got -1"},
        BadSetting{"steps.follow.sensors.update_rate_hz=50",
                   "give either update_rate_hz/latency_s or timing/poll_order, not both"},
        BadSetting{"steps.follow.safety.min_distance_mm=500",
                   "steps[0].safety.min_distance_mm: expected a number in [0, 150], got 500"},
        BadSetting{"steps.follow.safety.retreat_speed_mm_s=0",
                   "steps[0].safety.retreat_speed_mm_s: expected a number in [1, 1000], got 0"},
        BadSetting{"steps.follow.safety.missed_samples=1.5",
                   "steps[0].safety.missed_samples: expected an integer"},
        BadSetting{"steps.follow.control.pose_model=spherical",
                   "steps[0].control.pose_model: expected 'flat', 'flat_checked' or 'head_shape', "
                   "got 'spherical'"},
        BadSetting{"steps.follow.control.max_inconsistent_s=0",
                   "steps[0].control.max_inconsistent_s: expected a number in [0.004, 10], got 0"},
        BadSetting{"steps.follow.control.rotation_center_mm=[0, 0]",
                   "steps[0].control.rotation_center_mm: expected"}));

}  // namespace
