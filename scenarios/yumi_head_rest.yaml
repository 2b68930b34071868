# A resting subject (head on a head rest) followed for three minutes, with
# the thesis's final tuning and realistic sensor timing
# (base/yumi_head_motion.yaml). The head motion is the "rest" preset
# (sim/head_motion.cc), set against the "rest" figures of Richter, Robotized
# Transcranial Magnetic Stimulation (Springer 2013) §2.3.1: mean speed
# 1.16 mm/s and 1.9 deg/s (maxima 86 mm/s and 28 deg/s over 30 min),
# 16.4 mm and 5.4 deg mean displacement after 30 min. Seeds 1-10 give a mean
# speed of 1.06-1.47 mm/s and 1.7-2.5 deg/s, peaks of 12-32 mm/s and
# 5-10 deg/s in the 3 minutes (follow.head_*).
#
# Targets (issues 11 and 24; the medians are what a commercial robotic TMS
# system, ANT Neuro, reports over 160 h: Goetz et al. 2019, "Accuracy of
# robotic coil positioning during transcranial magnetic stimulation"):
# position median <= 1.34 mm, orientation median <= 2 deg, and better than
# a platform that stands still on the same motion (follow.*_vs_static_ratio
# < 1). The thesis's tuning missed all of it against that honest baseline:
# its 1 s reference (13 samples per sensor) was 2.9 mm / 4.6 deg off on
# seed 1, and its orientation loop (pole -0.5) lags the breathing sway
# (about 1 deg at 0.2-0.3 Hz, i.e. 1.3-1.9 rad/s) enough to double it; with
# noise-free sensors it still scored 1.17 x the standing platform, so the
# loop, not the noise, was the limit. A resting subject is tuned here as
# such: the reference is the median of 8 s at rest, the orientation loop
# (pole -0.05) corrects posture shifts and drift but not the sway, and the
# position loop is faster (pole -4) on a slower observer (kp/kv 8/1).
# Seeds 1-20 (every sample checked against the head's shape, the default):
# orientation 0.38-0.94 x the standing platform (RMS), position
# 0.20-0.83 x; orientation median 1.34-1.52 deg; position median
# 1.08-1.31 mm; RMS 1.23-1.49 mm and 1.49-1.67 deg; no trip, no contact.
# With pole -3 the position median reached 1.36 mm (seed 14); poles -4 to
# -6 give 1.27-1.31 on the four worst seeds, -2 gives 1.41-1.44; -4 is the
# slowest that meets the target (peak acceleration 0.43 m/s^2, oscillation
# 0.10 mm). A tolerance band on the orientation loop
# (control.orientation_band_deg) did not help (1.07-1.55 x). The bounds
# below are the targets themselves or record what holds over seeds 1-20
# with margin.
extends: base/yumi_head_motion.yaml
name: yumi_head_rest
description: camera platform follows a resting subject's head for 3 minutes (seeded drift, sway, posture shifts)
steps:
  - name: follow
    init_s: 8
    motion:
      preset: rest
      duration_s: 180
    filter:
      kalman_position: [8, 1]
    control:
      position_pole_rad_s: 4.0
      orientation_pole_rad_s: 0.05
    render:
      frames: 300   # the first 60 s of the 190 (at the base's 5 fps)
expect:
  follow.max_contact_force_N: {max: 10}
  follow.tripped: {max: 0}
  follow.position_rms_mm: {max: 2.0}
  follow.orientation_median_deg: {max: 2.0}
  follow.position_median_mm: {max: 1.34}
  follow.orientation_rms_deg: {max: 2.0}
  follow.orientation_rms_vs_static_ratio: {max: 1.0}
  follow.position_rms_vs_static_ratio: {max: 1.0}
  follow.min_head_distance_mm: {min: 30}
  follow.joint_limit_hits: {max: 0}
  # The preset stays near the published rest figures.
  follow.head_mean_speed_mm_s: {min: 0.9, max: 1.8}
  follow.head_mean_rate_deg_s: {min: 1.4, max: 3.0}
