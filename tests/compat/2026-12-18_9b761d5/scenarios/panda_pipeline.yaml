# Calibration in the loop: a Panda with injected geometric errors is
# calibrated with the laser tracker, then seed 001's planning task is planned
# and executed twice — once on the nominal model, once on the calibrated one —
# and the true end-effector error at the goal and along the path is compared.
# The tracker defines the cell frame here (placement error 0: the cell is
# registered to the tracker, as in practice), so the calibrated model is
# known in the world frame the task is given in.
name: panda_pipeline
description: Panda calibrate → plan → control, nominal vs calibrated model
seed: 5
robots: [panda]
world:
  model: ../models/panda.xml
  objects:
    - {name: ball, shape: sphere, size_m: [0.05], position_m: [0.5, 0.0, 0.5], rgba: [0.85, 0.2, 0.2, 1]}
    - {name: table, shape: box, size_m: [0.25, 0.6, 0.125], position_m: [0.6, 0.0, 0.125], rgba: [0.55, 0.42, 0.3, 1]}
  errors:
    - type: robot_geometry
      robot: panda
      random:
        translation_m: 0.0005
        rotation_rad: 0.0005
        joint_offset_rad: 0.001
        base_translation_m: 0.002
        base_rotation_rad: 0.002
        reflector_m: 0.0002
  sensors:
    - type: laser_tracker
      name: tracker
      position_m: [2.2, 1.0, 0.7]
      rpy_deg: [0, 0, 205]
      placement_sigma_m: 0
      placement_sigma_deg: 0
      reflector: static
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
    reflectors: 3
    candidates: 1000
    poses: 50
    compare_designs: false
  - name: plan_nominal
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
    planner: rrt_connect
    velocity_scale: 0.5
    acceleration_scale: 0.5
  - name: control_nominal
    type: execute_trajectory
    trajectory: plan_nominal
    settle_s: 0.3
  - name: plan_calibrated
    type: plan_joint_path
    robot: panda
    model: calibration          # the calibrated chain the calibration step published
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
    planner: rrt_connect
    velocity_scale: 0.5
    acceleration_scale: 0.5
  - name: control_calibrated
    type: execute_trajectory
    trajectory: plan_calibrated
    settle_s: 0.3
  - name: pipeline
    type: summarize_metrics
    copy:
      goal_error_nominal_mm: control_nominal.goal_error_mm
      goal_error_calibrated_mm: control_calibrated.goal_error_mm
      path_error_max_nominal_mm: control_nominal.ee_max_error_mm
      path_error_max_calibrated_mm: control_calibrated.ee_max_error_mm
    ratio:
      goal_error_ratio: [control_nominal.goal_error_mm, control_calibrated.goal_error_mm]
expect:
  calibration.position_rms_after_mm: {max: 0.013}
  control_nominal.min_clearance_mm: {min: 0.0}
  control_calibrated.min_clearance_mm: {min: 0.0}
  # With the calibrated model the goal error is at least 10x smaller.
  pipeline.goal_error_ratio: {min: 10}
