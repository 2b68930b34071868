# Base of the `extends` tests: a valid scenario on its own.
name: base_scenario
seed: 5
robots: [panda]
world:
  model: ../../../../models/panda.xml
  objects:
    - {name: ball, shape: sphere, size_m: [0.05], position_m: [0.5, 0.0, 0.5]}
    - {name: box, shape: box, size_m: [0.1, 0.1, 0.1], position_m: [0.5, 0.4, 0.2]}
steps:
  - name: track
    type: track_joint_trajectory
    robot: panda
    waypoints_rad:
      - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
      - [0.3, -0.6, 0.1, -2.2, 0.1, 1.7, 0.9]
    segment_durations_s: [0.5]
    settle_s: 0.1
expect:
  track.joint_rms_rad: {max: 0.05}
  track.joint_max_error_rad: {max: 0.1}
