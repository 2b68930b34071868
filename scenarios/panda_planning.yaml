# Seed 001's planning task on the whole Panda arm: IK for the end-effector
# start and goal around a sphere, RRTConnect in joint space with FCL collision
# checking (capsules from the MJCF, the sphere, the table, self-collision),
# random shortcutting, Bézier smoothing, time parameterization within the
# Panda's velocity and acceleration limits at dt = 0.01 s; then seed 001's
# feedforward controller (numerical dq, ddq; mj_inverse on the controller's
# nominal model + PD) at 1 kHz, compared with PD alone.
name: panda_planning
description: Panda plans around a sphere (OMPL + FCL), smooths the path and executes it with computed-torque feedforward
seed: 1
robots: [panda]
world:
  model: ../models/panda.xml
  timestep_s: 0.001
  objects:
    - {name: ball, shape: sphere, size_m: [0.05], position_m: [0.5, 0.0, 0.5], rgba: [0.85, 0.2, 0.2, 1]}
    - {name: table, shape: box, size_m: [0.25, 0.6, 0.125], position_m: [0.6, 0.0, 0.125], rgba: [0.55, 0.42, 0.3, 1]}
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
    planner: rrt_connect       # rrt (the seed's) | rrt_connect | rrt_star
    motion_resolution_rad: 0.02
    padding_m: 0.01
    shortcut_iterations: 200   # the seed's maxrep
    bezier_blend_fraction: 0.45
    velocity_scale: 0.5
    acceleration_scale: 0.5
    dt_s: 0.01                 # the seed's sampling period
  - name: control
    type: execute_trajectory
    trajectory: plan
    settle_s: 0.3
    render:                    # the feedforward run: sphere, table, planned flange path (green)
      camera: {lookat_m: [0.35, 0.0, 0.4], distance_m: 1.5, azimuth_deg: 200, elevation_deg: -55}
      width_px: 480
      height_px: 360
      fps: 20
      frames: 40
expect:
  # The executed motion never touches the obstacles (true simulated arm).
  control.min_clearance_mm: {min: 0.0}
  plan.min_clearance_mm: {min: 0.0}
  # "Markedly shorter": shortcutting + smoothing remove at least 30 % of the raw RRT path.
  plan.final_to_raw_length_ratio: {max: 0.7}
  # Within the limits, as the controller differentiates the samples.
  plan.max_velocity_ratio: {max: 1.0}
  plan.max_acceleration_ratio: {max: 1.0}
  # Computed-torque feedforward cuts the joint RMS error at least 10x.
  control.joint_rms_ratio: {min: 10}
