# valid_panda.yaml without its render block: a run renders no frames (for
# `run --video`, which then says so instead of staying silent).
name: tiny_panda_no_render
description: a short joint trajectory on the Panda, nothing rendered
seed: 42
robots: [panda]
world:
  model: ../../../models/panda.xml
  timestep_s: 0.001
  objects:
    - {name: ball, shape: sphere, size_m: [0.05], position_m: [0.5, 0.0, 0.5]}
steps:
  - name: track
    type: track_joint_trajectory
    robot: panda
    waypoints_rad:
      - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
      - [0.3, -0.6, 0.1, -2.2, 0.1, 1.7, 0.9]
    segment_durations_s: [0.5]
