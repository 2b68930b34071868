# Seed 004 (Tvede-Möller): the YuMi's right arm carries the camera platform
# and follows a head with the thesis's final tuning — median filter at 10 σ,
# Kalman kp/kv = 16/2 (position) and 1/1 (orientation), double poles at −2
# (position) and −0.5 (orientation), mid-ranging on ABB joint 7 — at 250 Hz,
# the joint servo updated at the same 250 Hz, over MuJoCo physics at 1 kHz.
# The head moves out and back along each axis of its start frame, then turns
# about each axis, as the thesis's test path did.
# Base of scenarios/yumi_head_follow*.yaml: each extends it (`extends:`) and
# changes one thing of the tuning and the expectations.
name: yumi_head_follow
description: camera platform follows a scripted head from seven simulated VL6180X ToF sensors (final tuning)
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
    # in front of the robot's right side, its plane horizontal, the head facing
    # away from the robot (the wrist above the forehead).
    start_q_rad: [0.903, -1.491, -0.633, -0.468, 2.697, 1.400, 2.913]
    init_s: 1.0
    # The internal controller (joint PD + gravity, updated on every 250 Hz
    # control tick, its torques held over the 1 kHz physics steps) stiffened
    # like an industrial position loop and tuned to the arm with its 0.3 kg platform:
    # ζ ≈ 0.9 on the diagonal of the mass matrix at start_q (0.72, 0.61,
    # 0.11, 0.21, 0.035, 0.032, 0.024 kg·m²).
    servo_kp_Nm_per_rad: [3000, 3000, 2000, 2000, 600, 600, 300]
    servo_kd_Nms_per_rad: [84, 77, 27, 37, 8.2, 7.9, 4.8]
    path:
      # dx, dy, dz (mm), rotation about x, y, z (deg) from the start pose.
      offsets_mm_deg:
        - [0, 0, 0, 0, 0, 0]
        - [10, 0, 0, 0, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 10, 0, 0, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 10, 0, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 0, 3, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 0, 0, 3, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 0, 0, 0, 3]
        - [0, 0, 0, 0, 0, 0]
      durations_s: [1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25]
    hold_s: 2.0
    sensors:
      outlier_probability: 0.002
      outlier_mm: [10, 50]
      # 50 Hz per sensor is an assumption the thesis does not state; seven
      # VL6180X polled in turn give about 13 Hz (sensors.timing, the default,
      # used by base/yumi_head_motion.yaml).
      update_rate_hz: 50
      latency_s: 0.008
      range_mm: [0, 150]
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
    render:
      camera: head_view
      width_px: 320
      height_px: 240
      fps: 2
      frames: 37
      show_rangefinders: true
