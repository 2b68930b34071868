# Smoke test of the ABB YuMi's right arm in the shared scene (the left arm
# holds its home pose under its own servo).
name: smoke_yumi
description: YuMi right arm follows quintic joint waypoints under PD control with gravity feedforward
seed: 1
robots: [yumi_right, yumi_left]
world:
  model: ../models/scene.xml
  timestep_s: 0.001
steps:
  - name: track
    type: track_joint_trajectory
    robot: yumi_right
    # Physical joint order 1, 2, 7, 3, 4, 5, 6 (seed 004 Table 3.2).
    waypoints_rad:
      - [0.0, -0.785, 0.0, -0.785, 0.0, 0.785, 0.0]
      - [0.5, -1.0, 0.4, -0.4, 0.5, 1.2, 0.8]
      - [-0.4, -0.5, -0.4, -1.1, -0.5, 0.4, -0.8]
      - [0.0, -0.785, 0.0, -0.785, 0.0, 0.785, 0.0]
    segment_durations_s: [1.5, 1.5, 1.5]
    feedforward: gravity
    settle_s: 0.25
    render:
      camera: yumi_view
      width_px: 640
      height_px: 480
      fps: 10
      frames: 48
expect:
  track.joint_rms_rad: {max: 0.01}
  track.joint_max_error_rad: {max: 0.03}
  track.ee_max_error_mm: {max: 20}
