# Elastostatic calibration of a Panda with elastic joints (Klimchik et al.,
# the work behind seed 001): the geometric errors of panda_calibration and
# joint stiffness drawn ±20 % around the model's defaults
# (models/panda_elastic.xml). Every D-optimal pose is measured with the
# laser tracker under two known loads; the geometry and the joint
# compliances are identified together, and both models (geometric only,
# geometric + compliances) are scored on fresh poses under a third load
# that identification never saw.
name: panda_elastostatic
description: Panda elastostatic calibration (geometry + joint compliances) with known payloads and a laser tracker
seed: 1
robots: [panda]
world:
  model: ../models/panda_elastic.xml
  timestep_s: 0.001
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
    - type: robot_dynamics
      name: stiffness
      robot: panda
      stiffness_random_relative: 0.2
  sensors:
    - type: laser_tracker
      name: tracker
      position_m: [2.2, 1.0, 0.7]
      rpy_deg: [0, 0, 205]
      reflector: static
      acceptance_half_angle_deg: 30
steps:
  - name: compliance
    type: calibrate_compliance
    robot: panda
    tracker: tracker
    reflectors: 3
    candidates: 500
    poses: 40
    validation_poses: 50
    # Known calibration loads: a light bracket and a 3 kg weight on a lever
    # (off the flange axis, so the wrist joints feel it too).
    payloads:
      - {mass_kg: 0.5, com_m: [0.0, 0.08, 0.04]}
      - {mass_kg: 3.0, com_m: [0.1, 0.0, 0.06], inertia_kgm2: [0.003, 0.006, 0.006]}
    # The tool the calibrated model is then used with.
    validation_payload: {mass_kg: 2.0, com_m: [-0.04, -0.05, 0.08], inertia_kgm2: [0.004, 0.004, 0.002]}
  - name: elastostatic
    type: summarize_metrics
    ratio:
      after_over_tracker_noise: [compliance.position_rms_payload_after_mm, compliance.tracker_noise_rms_mm]
# Seeds 1-5: every compliance within 1.3-2.4 σ of 1/k injected (stiffness
# errors 0.3-1.0 %); under the held-out 2 kg tool the geometric-only model
# (fitted to the same readings) is off by 2.3-3.3 mm RMS, the elastostatic
# one by 6.5-11.8 µm against the tracker's 5.7-6.1 µm noise (1.1-1.9x), a
# factor 283-457 better. Joint 1 (vertical axis) is not observable from
# gravity loads and is left out (compliance.unobservable_joints = 1).
expect:
  # 6 compliances: max |error|/σ of 6 standard normals exceeds 3 in ~1.6 % of
  # runs, 3.5 in ~0.3 %.
  compliance.parameter_error_max_sigma: {max: 3.5}
  compliance.position_rms_payload_before_mm: {min: 1.0}
  compliance.position_rms_payload_after_mm: {max: 0.015}
  compliance.position_rms_payload_ratio: {min: 50}
  elastostatic.after_over_tracker_noise: {max: 2.5}
