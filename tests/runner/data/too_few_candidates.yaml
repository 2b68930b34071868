# Valid on paper, impossible in the cell: the tracker stands behind a wall,
# so no candidate pose is visible and the run stops with a clear message.
name: bad
robots: [panda]
world:
  model: ../../../models/panda.xml
  objects:
    - {name: wall, shape: box, size_m: [0.02, 3, 3], position_m: [1.2, 0, 1]}
  sensors:
    - {type: laser_tracker, name: tracker, position_m: [2.2, 0.0, 0.7]}
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
    candidates: 100
    max_candidate_draws: 300
    poses: 20
