# Voluntary turns: the resting subject of yumi_head_rest.yaml plus, every
# 8 s, a yaw turn (up to 20 deg) or a nod (up to 10 deg), 1.5 s out, 2 s
# held, 1.5 s back (the "turns" preset; peak 21-27 deg/s in seeds 1-10).
#
# What limits tracking (seeds 1-10, follow.*):
# - the controller and its filter, not the sensors: orientation RMS
#   4.7-6.4 deg, peaks 13-35 deg; with noise-free sensors at 286 Hz the same
#   tuning still scores 3.8 deg RMS and 13.6 deg peak on seed 4 (4.9 / 15.8
#   with the real ones). The orientation estimate (Kalman kp = 4/s) and the
#   double pole at -1 lag a 25 deg/s turn by ~14 deg; faster gains are
#   ruled out by the orientation noise (Table 4.1: 3.3-6.0 deg per sample)
#   at rest (see yumi_head_rest.yaml);
# - the sensor range is not reached: the closest true range is 14-35 mm and
#   no ray left the 0-150 mm range in the seeds checked (3, 4, 6, 9:
#   follow.out_of_range_s = 0);
# - the joint range (Table 3.2) in one seed of ten (seed 6: 239 ticks with
#   a clipped joint reference, 41 mm position error), where the supervisor
#   then trips on the approach;
# - the supervisor trips in 2 of 10 (seed 6: approach; seed 9: estimate
#   20 deg off the reference, "implausible", a stop). No contact in any.
# The thesis's orientation tuning (Kalman kp = 1, pole -0.5) lags a 20 deg
# turn by up to 38 deg; its plates then touch the band (up to 6.9 N in
# seeds 1-10, tripping on contact). Turns use kp = 4 and a double pole at -1.
extends: base/yumi_head_motion.yaml
name: yumi_head_turns
description: camera platform follows voluntary head turns (yaw up to 20 deg) and nods (pitch up to 10 deg)
steps:
  - name: follow
    motion:
      preset: turns
    filter:
      kalman_orientation: [4, 1]
    control:
      orientation_pole_rad_s: 1.0
expect:
  follow.max_contact_force_N: {max: 10}
  # A ray that leaves the sensors' range must trip the supervisor.
  follow.out_of_range_s: {max: 0.25}
  follow.orientation_rms_deg: {max: 8.0}
  follow.position_rms_mm: {max: 7.0}
  follow.min_head_distance_mm: {min: 8}
