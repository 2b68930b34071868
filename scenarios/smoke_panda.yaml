# Smoke test of the Panda in the shared scene: a joint-space tour from home
# under PD + gravity feedforward at 1 kHz, rendered from the Panda camera.
name: smoke_panda
description: Panda follows quintic joint waypoints under PD control with gravity feedforward
seed: 1
robots: [panda]
world:
  model: ../models/scene.xml
  timestep_s: 0.001
steps:
  - name: track
    type: track_joint_trajectory
    robot: panda
    waypoints_rad:
      - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
      - [0.6, -0.3, 0.3, -1.8, 0.4, 1.9, 0.2]
      - [-0.5, 0.2, -0.4, -1.5, -0.5, 2.2, 1.4]
      - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    segment_durations_s: [1.5, 1.5, 1.5]
    feedforward: gravity
    settle_s: 0.25
    render:
      camera: panda_view
      width_px: 640
      height_px: 480
      fps: 10
      frames: 47
expect:
  # Gravity feedforward leaves only the inertial torques to the PD loop: at
  # ~1 rad/s and these gains the lag stays at a few mrad.
  track.joint_rms_rad: {max: 0.01}
  track.joint_max_error_rad: {max: 0.03}
  track.ee_max_error_mm: {max: 20}
