# A base with a bad value: an extending file's error names this file.
name: bad_base
robots: [panda]
world:
  model: ../../../../models/panda.xml
steps:
  - name: track
    type: track_joint_trajectory
    robot: panda
    waypoints_rad: [[0, 0, 0, -1.5, 0, 1.5, 0], [0, 0, 0, -1.5, 0, 1.5, 0]]
    segment_durations_s: [0.5]
    bogus_key: 1
