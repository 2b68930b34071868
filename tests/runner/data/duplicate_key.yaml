# A key twice in one map: YAML forbids it, and the second would be ignored.
name: tiny_panda
robots: [panda]
world:
  model: ../../../models/panda.xml
  timestep_s: 0.001
  timestep_s: 0.002
steps:
  - name: track
    type: track_joint_trajectory
    robot: panda
    waypoints_rad:
      - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
      - [0.3, -0.6, 0.1, -2.2, 0.1, 1.7, 0.9]
    segment_durations_s: [0.5]
