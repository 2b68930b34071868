# Geometric calibration of the Panda with a laser tracker (seed 001, after
# Klimchik et al.): random errors on the whole irreducible parameter set,
# 50 D-optimal poses from 1000 candidates, three static reflectors on the
# flange, tracker about 2.5 m away.
name: panda_calibration
description: Panda geometric calibration, full irreducible model, D-optimal poses, laser tracker
seed: 7
robots: [panda]
world:
  model: ../models/panda.xml
  timestep_s: 0.001
  errors:
    # Errors drawn on every irreducible parameter (0.5 mm / 0.5 mrad), a base
    # offset of 1 mm / 1 mrad and 0.2 mm on each reflector's seat.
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
    robot: panda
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
  calibration.parameter_error_max_sigma: {max: 3.0}
  calibration.rms_ratio_random_vs_optimal: {min: 1.0}
