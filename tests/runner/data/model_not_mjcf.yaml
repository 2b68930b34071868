# world.model names a file MuJoCo cannot load: the error points at this key.
name: model_not_mjcf
robots: [panda]
world:
  model: not_a_model.xml
steps:
  - name: track
    type: track_joint_trajectory
    robot: panda
    waypoints_rad:
      - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
      - [0.3, -0.6, 0.1, -2.2, 0.1, 1.7, 0.9]
    segment_durations_s: [0.5]
