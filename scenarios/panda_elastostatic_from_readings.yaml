# Elastostatic calibration of the Panda from a readings file alone, as with a
# user's own laser tracker measurements under known payloads: nothing is
# simulated or measured, and nothing is scored against a truth.
# data/panda_elastostatic_readings.csv holds the readings calibrate_compliance
# took in panda_elastostatic.yaml at its seed 1 (set, payload, pose,
# reflector, joint encoders, point in the tracker frame: the format is in the
# README, "Readings files"). The payloads are the ones declared there (the
# estimator's load model is the nominal link masses plus them); the world
# gives the nominal Panda and where the tracker stands, with its datasheet.
#
# The estimate is the simulated run's to the last digit: validation under the
# held-out 2 kg payload 3.06 mm (geometry alone) -> 0.0067 mm (with the
# compliances), 1.12x the tracker noise. The stiffness errors against the
# injected stiffness are absent; each identified stiffness comes with its σ.
name: panda_elastostatic_from_readings
description: Panda elastostatic calibration from a readings file (no simulation)
seed: 1
robots: [panda]
world:
  model: ../models/panda_elastic.xml
  timestep_s: 0.001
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
    readings: data/panda_elastostatic_readings.csv
    payloads:
      - {mass_kg: 0.5, com_m: [0.0, 0.08, 0.04]}
      - {mass_kg: 3.0, com_m: [0.1, 0.0, 0.06], inertia_kgm2: [0.003, 0.006, 0.006]}
    validation_payload: {mass_kg: 2.0, com_m: [-0.04, -0.05, 0.08], inertia_kgm2: [0.004, 0.004, 0.002]}
  - name: elastostatic
    type: summarize_metrics
    ratio:
      after_over_tracker_noise: [compliance.position_rms_payload_after_mm, compliance.tracker_noise_rms_mm]
expect:
  compliance.position_rms_payload_before_mm: {min: 1.0}
  compliance.position_rms_payload_after_mm: {max: 0.015}
  compliance.position_rms_payload_ratio: {min: 50}
  elastostatic.after_over_tracker_noise: {max: 2.5}
