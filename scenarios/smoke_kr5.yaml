# Smoke test of the KUKA KR5 sixx R650 in the shared scene.
name: smoke_kr5
description: KR5 follows quintic joint waypoints under PD control with gravity feedforward
seed: 1
robots: [kr5]
world:
  model: ../models/scene.xml
  timestep_s: 0.001
steps:
  - name: track
    type: track_joint_trajectory
    robot: kr5
    # Home is KUKA's A2 = -90°, A3 = +90° (θ2 = −A2, θ3 = −A3 in Table 1's
    # convention): upper arm up, forearm forward, flange down.
    waypoints_rad:
      - [0.0, 1.5708, -1.5708, 0.0, 1.5708, 0.0]
      - [0.8, 1.2, -1.2, 0.6, 1.2, 1.0]
      - [-0.8, 1.9, -1.9, -0.6, 1.8, -1.0]
      - [0.0, 1.5708, -1.5708, 0.0, 1.5708, 0.0]
    segment_durations_s: [1.5, 1.5, 1.5]
    feedforward: gravity
    settle_s: 0.25
    render:
      camera: kr5_view
      width_px: 640
      height_px: 480
      fps: 10
      frames: 48
expect:
  track.joint_rms_rad: {max: 0.01}
  track.joint_max_error_rad: {max: 0.03}
  track.ee_max_error_mm: {max: 20}
