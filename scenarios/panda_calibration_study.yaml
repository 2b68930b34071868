# A study: how the Panda calibration's true accuracy (on 100 fresh validation
# poses, against the injected truth) falls with the number of poses, for
# each pose design, over Monte Carlo trials. Every point runs the same trial
# seeds, so each trial draws the same robot errors and tracker placement at
# every point (a paired comparison). World and step as panda_calibration.yaml.
#
# The default grid is small enough for the scenario test suite (2 × 2 points
# × 5 trials). The full study (5 × 3 points × 20 trials = 300 calibrations;
# about 3 min of CPU, split over -j threads or a Slurm array, see README):
#
#   testbed run scenarios/panda_calibration_study.yaml --trials 20 \
#     --sweep steps.calibration.poses=10,20,50,100,200 \
#     --sweep steps.calibration.design=d_optimal,test_pose,random
#
# summary.csv has one row per point: calibration.position_rms_after_true_mm
# .mean/.p05/.p50/.p95/.max (and every other metric); trials.csv one row
# per calibration, which `--trial K --point P` reruns alone.
name: panda_calibration_study
description: Panda calibration study, validation RMS (true) vs number of poses x design x trials
seed: 7
monte_carlo: {trials: 5}
sweep:
  steps.calibration.poses: [20, 50]
  steps.calibration.design: [d_optimal, random]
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
    compare_designs: false
    validation_poses: 100
expect:
  # At every point, whatever the design: well below the ~1 mm before, and
  # the estimator's own covariance tells the truth (σ-normalised errors).
  calibration.position_rms_before_mm.p05: {min: 0.5}
  calibration.position_rms_after_true_mm.p95: {max: 0.05}
  calibration.efficiency: {min: 0.5, max: 2.0}
