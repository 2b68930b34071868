name: bad
robots: [panda]
world:
  model: ../../../models/panda.xml
  sensors:
    - {type: laser_tracker, name: tracker, position_m: [2.2, 1.0, 0.7]}
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
    parameters: [base_tx, dq1]
