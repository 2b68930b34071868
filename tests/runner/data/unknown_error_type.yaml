name: bad
robots: [panda]
world:
  errors:
    - {type: gravity_error, robot: panda}
steps:
  - name: track
    type: track_joint_trajectory
    robot: panda
    waypoints_rad:
      - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
      - [0.1, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    segment_durations_s: [1.0]
