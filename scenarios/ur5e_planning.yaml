# Seed 001's planning task moved to the UR5e, a robot the testbed knows only
# from its files: IK for a flange-down start and goal on either side of a
# sphere above a table, RRTConnect in joint space with FCL collision checking
# (capsules from models/ur5e.xml, the sphere, the table, self-collision),
# random shortcutting, Bézier smoothing, time parameterization within the
# UR5e's 180°/s and Universal Robots' 5 rad/s² (models/robots/ur5e.yaml) at
# dt = 0.01 s; then the feedforward controller (mj_inverse on the nominal
# model + PD) at 1 kHz, compared with PD alone.
name: ur5e_planning
description: UR5e plans around a sphere (OMPL + FCL), smooths the path and executes it with computed-torque feedforward
seed: 1
robots: [ur5e]
world:
  model: ../models/ur5e.xml
  timestep_s: 0.001
  objects:
    - {name: ball, shape: sphere, size_m: [0.06], position_m: [0.5, -0.05, 0.45], rgba: [0.85, 0.2, 0.2, 1]}
    - {name: table, shape: box, size_m: [0.25, 0.6, 0.125], position_m: [0.6, 0.0, 0.125], rgba: [0.55, 0.42, 0.3, 1]}
steps:
  - name: plan
    type: plan_joint_path
    robot: ur5e
    start_m: [0.45, 0.25, 0.45]
    goal_m: [0.45, -0.35, 0.45]
    planner: rrt_connect
    motion_resolution_rad: 0.02
    padding_m: 0.01
    shortcut_iterations: 200
    bezier_blend_fraction: 0.45
    velocity_scale: 0.5
    acceleration_scale: 0.5
    dt_s: 0.01
  - name: control
    type: execute_trajectory
    trajectory: plan
    settle_s: 0.3
    render:                    # the feedforward run: sphere, table, planned flange path (green)
      camera: {lookat_m: [0.4, -0.05, 0.4], distance_m: 1.6, azimuth_deg: 200, elevation_deg: -50}
      width_px: 480
      height_px: 360
      fps: 20
      frames: 40
expect:
  # The executed motion never touches the obstacles (true simulated arm).
  control.min_clearance_mm: {min: 0.0}
  plan.min_clearance_mm: {min: 0.0}
  # Within the limits, as the controller differentiates the samples.
  plan.max_velocity_ratio: {max: 1.0}
  plan.max_acceleration_ratio: {max: 1.0}
  # "Markedly shorter": shortcutting + smoothing remove at least 30 % of the
  # raw RRT path (far more here: RRTConnect wanders in the +/-360° ranges).
  plan.final_to_raw_length_ratio: {max: 0.7}
  # Computed-torque feedforward cuts the joint RMS error at least 10x.
  control.joint_rms_ratio: {min: 10}
  # PD + feedforward settle on the planned goal (0.3 s settle) well inside
  # a millimetre.
  control.goal_error_mm: {max: 1.0}
  # The plan stays within the UR5e's 150 / 28 N m (velocity and acceleration
  # at half their limits).
  control.max_torque_ratio: {max: 1.0}
