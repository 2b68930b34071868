# Seed 004 (Tvede-Möller): the YuMi's right arm carries the camera platform
# and follows a head with the thesis's final tuning — median filter at 10 σ,
# Kalman kp/kv = 16/2 (position) and 1/1 (orientation), double poles at −2
# (position) and −0.5 (orientation), mid-ranging on ABB joint 7 — at 250 Hz
# over MuJoCo at 1 kHz. The head moves out and back along each axis of its
# start frame, then turns about each axis, as the thesis's test path did.
name: yumi_head_follow
description: camera platform follows a scripted head from seven simulated VL6180X ToF sensors (final tuning)
seed: 4
robots: [yumi_right, yumi_left]
world:
  model: ../models/yumi_head.xml
  timestep_s: 0.001
steps:
  - name: follow
    type: follow_head
    robot: yumi_right
    # Physical joint order 1, 2, 7, 3, 4, 5, 6: the platform frames the head
    # in front of the robot's right side, its plane horizontal.
    start_q_rad: [0.41, -1.04, 0.56, -0.96, 0.53, 0.10, 0.89]
    init_s: 1.0
    path:
      # dx, dy, dz (mm), rotation about x, y, z (deg) from the start pose.
      offsets_mm_deg:
        - [0, 0, 0, 0, 0, 0]
        - [12, 0, 0, 0, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 12, 0, 0, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 12, 0, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 0, 4, 0, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 0, 0, 4, 0]
        - [0, 0, 0, 0, 0, 0]
        - [0, 0, 0, 0, 0, 4]
        - [0, 0, 0, 0, 0, 0]
      durations_s: [1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25, 1.25]
    hold_s: 2.0
    sensors:
      outlier_probability: 0.002
      outlier_mm: [10, 50]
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
      frames: 40
      show_rangefinders: true
expect:
  follow.position_rms_mm: {max: 3.0}
  follow.orientation_rms_deg: {max: 2.0}
  follow.joint_limit_hits: {max: 0}
