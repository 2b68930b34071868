# A small study for the CLI tests: a cheap Panda calibration (few
# candidates, poses and validation poses), Monte Carlo over 3 trials, swept
# over two pose counts. Every trial's metrics depend on its seed.
name: study_small
description: sweep x Monte Carlo fixture
seed: 5
monte_carlo: {trials: 3}
sweep:
  steps.calibration.poses: [15, 20]
robots: [panda]
world:
  model: ../../../models/panda.xml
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
    candidates: 100
    poses: 15
    design: d_optimal
    compare_designs: true
    validation_poses: 10
expect:
  calibration.position_rms_after_mm.p95: {max: 0.05}
  calibration.efficiency: {min: 0.2, max: 5}
