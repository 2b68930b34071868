# Monte Carlo of the Panda calibration: 100 trials, each with new injected
# errors, a new tracker placement error, new candidates and new noise. The
# efficiency is trace(CRLB) / empirical MSE of the identified parameters: an
# efficient estimator reaches 1.
name: panda_calibration_monte_carlo
description: Monte Carlo (100 trials) of the Panda calibration; efficiency vs the Cramér–Rao bound
seed: 11
monte_carlo: {trials: 100}
robots: [panda]
world:
  model: ../models/panda.xml
  errors:
    - type: robot_geometry
      robot: panda
      random:
        translation_m: 0.0005
        rotation_rad: 0.0005
        joint_offset_rad: 0.0005
        base_translation_m: 0.001
        base_rotation_rad: 0.001
        reflector_m: 0.0002
  sensors:
    - type: laser_tracker
      name: tracker
      position_m: [2.2, 1.0, 0.7]
      rpy_deg: [0, 0, 205]
      reflector: static
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
    reflectors: 3
    candidates: 1000
    poses: 50
    design: d_optimal
    compare_designs: false
    validation_poses: 100
expect:
  calibration.efficiency: {min: 0.8}
  calibration.position_rms_after_mm.p95: {max: 0.013}
  calibration.parameter_error_rms_sigma.mean: {max: 1.2}
