# Geometric calibration of the UR5e with a laser tracker, as
# panda_calibration.yaml does for the Panda (seed 001, after Klimchik et
# al.): random errors on the whole irreducible parameter set, 50 D-optimal
# poses from 1000 candidates, three static reflectors on the flange, the
# tracker about 2.5 m away. Nothing here is UR5e-specific code: the step
# reads the table, limits and reflector sites from models/robots/ur5e.yaml.
name: ur5e_calibration
description: UR5e geometric calibration, full irreducible model, D-optimal poses, laser tracker
seed: 7
robots: [ur5e]
world:
  model: ../models/ur5e.xml
  timestep_s: 0.001
  errors:
    # Errors drawn on every irreducible parameter (0.5 mm / 0.5 mrad), a base
    # offset of 1 mm / 1 mrad and 0.2 mm on each reflector's seat.
    - type: robot_geometry
      robot: ur5e
      random:
        translation_m: 0.0005
        rotation_rad: 0.0005
        joint_offset_rad: 0.0005
        base_translation_m: 0.001
        base_rotation_rad: 0.001
        reflector_m: 0.0002
  sensors:
    # Where the operator put the tracker; the true station differs by a
    # seeded 2 cm / 1° that the estimator never sees.
    - type: laser_tracker
      name: tracker
      position_m: [2.2, 1.0, 0.7]
      rpy_deg: [0, 0, 205]
      reflector: static
      acceptance_half_angle_deg: 30
steps:
  - name: calibration
    type: calibrate_geometry
    robot: ur5e
    tracker: tracker
    reflectors: 3
    candidates: 1000
    poses: 50
    design: d_optimal
    compare_designs: true
    validation_poses: 100
expect:
  # Several mm before, tracker noise level after: at ~2.5 m the tracker's
  # 3-D noise is ~6.5 µm RMS (1.5 ppm, 1.5 µrad), so 2× that is 0.013 mm.
  calibration.position_rms_before_mm: {min: 1.0}
  calibration.position_rms_after_mm: {max: 0.013}
  calibration.position_max_after_mm: {max: 0.05}
  # Max |error|/σ of 33 standard normals: above 3 in ~8 % of runs, above 4
  # in ~0.2 %; a biased estimator or a wrong σ shows up as tens.
  calibration.parameter_error_max_sigma: {max: 4.0}
  # Everett's 4R + 3 per point: 4 x 6 joints + 3 x 3 reflector coordinates.
  calibration.parameters: {min: 33, max: 33}
  # The identification is efficient: its sigma equals the Cramér-Rao bound.
  calibration.sigma_over_crlb_max: {max: 1.05}
  # The design comparison on what each design's covariance predicts at the
  # validation poses (one trial's true-RMS ratio, rms_ratio_random_vs_optimal,
  # scatters around 1: 0.91 with seed 7).
  calibration.rms_ratio_random_vs_optimal_predicted: {min: 1.0}
