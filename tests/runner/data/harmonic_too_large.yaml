# An eccentricity harmonic of 1e308 mm: refused (it broke the kinematics).
name: bad
robots: [kr5]
world:
  model: ../../../models/kr5.xml
  errors:
    - type: joint_eccentricity
      robot: kr5
      harmonics: [[2, 0, 1e308, 360, 0]]
steps:
  - name: track
    type: track_joint_trajectory
    robot: kr5
    waypoints_rad: [[0, 1.5708, -1.5708, 0, 1.5708, 0], [0, 1.5708, -1.5708, 0, 1.5708, 0]]
    segment_durations_s: [0.2]
