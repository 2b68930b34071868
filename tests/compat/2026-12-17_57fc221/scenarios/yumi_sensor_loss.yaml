# Seed 004 §5.1: "the loss of sensor data caused the platform to slam into
# the table" — here the front sensor's wire comes loose while the platform
# follows the head backwards (the head moving away from the front of the
# semicircle, the platform moving towards the head to keep its distance).
# The safety supervisor must bring the arm to a controlled stop within
# 0.1 s without ever getting closer to the head than the reference distance.
name: yumi_sensor_loss
description: a ToF sensor disconnects mid-motion; the supervisor stops the arm (final tuning)
seed: 6
robots: [yumi_right, yumi_left]
world:
  model: ../models/yumi_head.xml
  timestep_s: 0.001
steps:
  - name: safety
    type: follow_head
    robot: yumi_right
    start_q_rad: [0.903, -1.491, -0.633, -0.468, 2.697, 1.400, 2.913]
    init_s: 1.0
    # The internal controller (joint PD + gravity at 1 kHz) stiffened like an
    # industrial position loop and tuned to the arm with its 0.3 kg platform:
    # ζ ≈ 0.9 on the diagonal of the mass matrix at start_q (0.72, 0.61,
    # 0.11, 0.21, 0.035, 0.032, 0.024 kg·m²).
    servo_kp_Nm_per_rad: [3000, 3000, 2000, 2000, 600, 600, 300]
    servo_kd_Nms_per_rad: [84, 77, 27, 37, 8.2, 7.9, 4.8]
    path:
      offsets_mm_deg:
        - [0, 0, 0, 0, 0, 0]
        - [-20, 0, 0, 0, 0, 0]
      durations_s: [2.0]
    hold_s: 1.5
    sensors:
      outlier_probability: 0.002
      update_rate_hz: 50
      latency_s: 0.008
      range_mm: [0, 150]
      # Step time: 1.0 s into the head's 2 s move, at its highest speed.
      disconnect: {sensor: 0, time_s: 2.0}
    filter:
      median: true
      median_k_sigma: 10
    control:
      rate_hz: 250
      position_pole_rad_s: 2.0
      orientation_pole_rad_s: 0.5
      stop_ramp_s: 0.03
expect:
  safety.stop_time_s: {max: 0.1}
  # The reference distance is the closest ToF range at the start (38 mm, the
  # front pair; reported as safety.reference_distance_mm).
  safety.min_head_distance_mm: {min: 38.0}
  safety.joint_limit_hits: {max: 0}
  safety.tripped: {min: 1}
