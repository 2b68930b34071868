# Seed 004 (Tvede-Möller) under realistic conditions: the YuMi's right arm
# carries the camera platform with the thesis's final tuning (median filter at
# 10 sigma, Kalman kp/kv = 16/2 position and 1/1 orientation, double poles at
# -2 and -0.5, mid-ranging on ABB joint 7) and follows a seated subject's head
# (sim/head_motion.h), seeded, instead of the thesis's one-axis-at-a-time path.
# Base of yumi_head_rest.yaml, yumi_head_turns.yaml and yumi_head_jerk.yaml.
#
# Timing: the controller runs at 250 Hz (seed 004 §3.1) and so does the arm's
# joint servo (PD + gravity, its reference and torques updated on every
# control tick and held over the 1 kHz physics steps in between). The seven
# VL6180X sensors are polled one after another on one I2C bus (§3.1), each
# single-shot ranging taking 3.2 ms pre-calibration + 1.0 ms convergence +
# 4.4 ms readout averaging (ST DocID026171 §2.11.2; the convergence time is
# assumed for a light target) + 2.3 ms of bus traffic at 100 kHz: a 10.9 ms
# slot, so each sensor delivers at 13.1 Hz with 7.2 ms latency (reported as
# follow.sensor_rate_hz); the stale-sample limit follows from that
# (latency + 2 periods = 160 ms, follow.stale_limit_ms).
#
# Safety: contact is measured from MuJoCo's contact solver (the head against
# any part of the robot) for scoring only; the controller sees it through the
# arm's collision detection (a momentum observer on the motor torques, 0.1 N m
# noise per joint, force and moment at the platform) and trips above 5 N;
# it also trips when both sensors of a pair (or the lone extrusion sensor,
# three samples running) predict their range 0.15 s ahead below 20 mm, and
# then backs the platform off by 45 mm away from the head at up to 0.4 m/s.
# (15 mm or 0.3 m/s let the 40 mm jerk touch the band in 1-5 of seeds 1-10,
# up to 23 N; 20 mm and 0.4 m/s: no contact in any.)
name: yumi_head_motion
description: camera platform follows a seeded seated-subject head motion (final tuning, realistic sensor timing)
seed: 4
robots: [yumi_right, yumi_left]
world:
  model: ../../models/yumi_head.xml
  timestep_s: 0.001
steps:
  - name: follow
    type: follow_head
    robot: yumi_right
    # Physical joint order 1, 2, 7, 3, 4, 5, 6: the platform frames the head
    # in front of the robot's right side, its plane horizontal.
    start_q_rad: [0.903, -1.491, -0.633, -0.468, 2.697, 1.400, 2.913]
    init_s: 1.0
    # The joint servo stiffened like an industrial position loop. Updated at
    # 250 Hz with its torque held for 4 ms, the damping of the older files
    # (zeta ~ 0.9 on the diagonal of the mass matrix at start_q, as if it ran
    # at 1 kHz) falls into a 125 Hz limit cycle at the pose the platform
    # backs off to (measured: 0.3-0.6 rad/s joint chatter, torques at their
    # limits); 0.7 times that damping (zeta ~ 0.63) is stable there.
    servo_kp_Nm_per_rad: [3000, 3000, 2000, 2000, 600, 600, 300]
    servo_kd_Nms_per_rad: [60, 55, 19, 26, 5.8, 5.6, 3.4]
    motion:
      preset: rest
    hold_s: 2.0
    sensors:
      outlier_probability: 0.002
      outlier_mm: [10, 50]
      range_mm: [0, 150]
      timing:
        pre_calibration_ms: 3.2
        convergence_ms: 1.0
        readout_averaging_ms: 4.4
        bus_overhead_ms: 2.3
      poll_order: [0, 2, 4, 6, 1, 3, 5]
    filter:
      median: true
      median_k_sigma: 10
      median_window: 25
      kalman_position: [16, 2]
      kalman_orientation: [1, 1]
    control:
      rate_hz: 250
      position_pole_rad_s: 2.0
      orientation_pole_rad_s: 0.5
      derivative_filter_N: 10
      midrange_gain_per_s: 0.5
      midrange_reference_rad: 0.0
    safety:
      contact_force_limit_N: 5
      min_distance_mm: 20
      approach_horizon_s: 0.15
      retreat_distance_mm: 45
      retreat_speed_mm_s: 400
      missed_samples: 1
    # The head, the platform and its ToF beams, side on; every 0.2 s of the
    # motion (the page's strip and `run --video` show the trips and resumes).
    render:
      camera: head_view
      width_px: 320
      height_px: 240
      fps: 5
      show_rangefinders: true
      quality: fast
