name: bad
robots: [panda]
world:
  model: ../../../models/panda.xml
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
