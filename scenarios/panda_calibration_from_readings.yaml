# Geometric calibration of the Panda from a readings file alone, as with a
# user's own laser tracker measurements: nothing is simulated or measured,
# and nothing is scored against a truth. data/panda_calibration_readings.csv
# holds the readings calibrate_geometry took in panda_calibration.yaml at its
# seed 7 (joint encoders, reflector, point in the tracker frame: the format
# is in the README, "Readings files"). The world gives what the estimator
# knows of the cell: the nominal Panda (its reflector seats) and where the
# operator put the tracker, with its datasheet (the readings' covariance);
# the tracker's true station and the robot's errors are nowhere here.
#
# Accuracy without truth: 5-fold cross-validation over the 50 poses, each
# fold's readings predicted by the model identified from the other 40. It
# estimates what panda_calibration scores with the truth: the calibrated
# model's true error (0.00344 mm RMS at seed 7's validation poses) plus the
# tracker noise it is read through (0.00503 mm), sqrt(a^2 + b^2) = 0.00610 mm.
# Measured: 0.00637 mm (+4.4 %); the exported model is the one
# panda_calibration exports, to the last digit.
name: panda_calibration_from_readings
description: Panda geometric calibration from a readings file (no simulation), cross-validated
seed: 7
robots: [panda]
world:
  model: ../models/panda.xml
  timestep_s: 0.001
  sensors:
    - type: laser_tracker
      name: tracker
      position_m: [2.2, 1.0, 0.7]
      rpy_deg: [0, 0, 205]
      reflector: static
      acceptance_half_angle_deg: 30
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
    reflectors: 3
    readings: data/panda_calibration_readings.csv
    cross_validation_folds: 5
expect:
  calibration.position_rms_before_mm: {min: 0.5}
  # Within 10 % of the truth-scored 0.00610 mm above.
  calibration.position_rms_after_mm: {min: 0.0055, max: 0.0067}
  calibration.position_max_after_mm: {max: 0.05}
  calibration.measurements: {min: 50, max: 50}
