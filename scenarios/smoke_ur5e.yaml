# Smoke test of the UR5e, a robot the testbed knows only from its files
# (models/robots/ur5e.yaml, models/ur5e.xml): a joint-space tour from home
# under PD + gravity feedforward at 1 kHz, rendered from the UR5e camera.
name: smoke_ur5e
description: UR5e follows quintic joint waypoints under PD control with gravity feedforward
seed: 1
robots: [ur5e]
world:
  model: ../models/ur5e.xml
  timestep_s: 0.001
steps:
  - name: track
    type: track_joint_trajectory
    robot: ur5e
    waypoints_rad:
      - [0.0, -1.5708, -1.5708, -1.5708, 1.5708, 0.0]
      - [0.6, -1.2, -1.9, -1.2, 1.2, 0.5]
      - [-0.6, -1.9, -1.2, -2.0, 2.0, -0.6]
      - [0.0, -1.5708, -1.5708, -1.5708, 1.5708, 0.0]
    segment_durations_s: [1.5, 1.5, 1.5]
    feedforward: gravity
    settle_s: 0.25
    render:
      camera: ur5e_view
      width_px: 640
      height_px: 480
      fps: 10
      frames: 48
expect:
  # As for the Panda: gravity feedforward leaves only the inertial torques
  # to the PD loop, so at < 1 rad/s the lag stays at a few mrad.
  track.joint_rms_rad: {max: 0.01}
  track.joint_max_error_rad: {max: 0.03}
  track.ee_max_error_mm: {max: 20}
