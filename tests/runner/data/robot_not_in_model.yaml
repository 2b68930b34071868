name: bad
robots: [kr5]
world:
  model: ../../../models/panda.xml
steps:
  - name: track
    type: track_joint_trajectory
    robot: kr5
    waypoints_rad:
      - [0, 1.5707963, -1.5707963, 0, 1.5707963, 0]
      - [0.1, 1.5707963, -1.5707963, 0, 1.5707963, 0]
    segment_durations_s: [1.0]
