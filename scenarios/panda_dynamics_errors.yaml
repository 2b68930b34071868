# Seed 001's feedforward controller on a Panda its model does not describe
# exactly: the pipeline's trajectory (panda_pipeline's start, goal and
# speeds) executed on a simulated arm whose link masses, centres of mass and
# inertias are off by up to ±10 %, whose joints have Coulomb friction and
# twice the nominal viscous damping and 20 % more rotor inertia, and which
# carries a 2 kg payload the controller does not know of. The feedforward
# (mj_inverse on the nominal model) is compared with PD alone and with
# gravity compensation only, all three on the true simulated arm.
name: panda_dynamics_errors
description: Panda computed-torque feedforward vs PD vs gravity-only with mass, friction and payload errors
seed: 1
robots: [panda]
world:
  model: ../models/panda.xml
  objects:
    - {name: ball, shape: sphere, size_m: [0.05], position_m: [0.5, 0.0, 0.5], rgba: [0.85, 0.2, 0.2, 1]}
    - {name: table, shape: box, size_m: [0.25, 0.6, 0.125], position_m: [0.6, 0.0, 0.125], rgba: [0.55, 0.42, 0.3, 1]}
  errors:
    - type: robot_dynamics
      name: dynamics
      robot: panda
      # Uniform draws on every link: mass ×(1 ± 10 %), COM ± 5 mm per axis,
      # inertia ×(1 ± 10 %).
      random: {mass_relative: 0.1, com_m: 0.005, inertia_relative: 0.1}
      # Coulomb friction: Gaz et al. 2019's identified saturation φ1 of the
      # Panda's joint friction (N·m); viscous: twice the nominal damping;
      # rotor armature: +20 % on the nominal model's.
      coulomb_Nm: [0.55, 0.87, 0.64, 1.28, 0.84, 0.30, 0.56]
      viscous_Nms_per_rad: [1.0, 1.0, 1.0, 1.0, 0.4, 0.4, 0.4]
      armature_kgm2: [0.12, 0.12, 0.12, 0.12, 0.06, 0.06, 0.06]
      # A 2 kg tool, COM 5 mm off axis and 50 mm out from the flange.
      payload: {mass_kg: 2.0, com_m: [0.005, 0.0, 0.05], inertia_kgm2: [0.004, 0.004, 0.002]}
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
    planner: rrt_connect
    velocity_scale: 0.5
    acceleration_scale: 0.5
    # The unknown payload sags the arm 15-18 mm under the PD gains: a 25 mm
    # margin keeps the executed path off the obstacles (10 mm, the default,
    # let it touch them in 98 of 100 trials; 20 mm in 1).
    padding_m: 0.025
  - name: control
    type: execute_trajectory
    trajectory: plan
    settle_s: 0.3
    render:                    # the feedforward run (the view of panda_planning)
      camera: {lookat_m: [0.35, 0.0, 0.4], distance_m: 1.5, azimuth_deg: 200, elevation_deg: -55}
      width_px: 480
      height_px: 360
      fps: 20
      quality: fast
# Over 100 Monte Carlo trials (testbed run --trials 100: new plans, new
# dynamics draws): feedforward joint RMS 9.2e-3-1.2e-2 rad; PD alone is
# 2.5-11x worse (median 6.1x: the ratio depends on the path the planner
# finds, so one plan's ratio is not the feedforward's merit); executed
# clearance 3.8-20.5 mm, so the arm never touches the obstacles. PD alone
# does sag into them (control.min_clearance_no_feedforward_mm down to
# -4.6 mm): reported, it is the comparison, not the controller under test.
# Seed 1 at 10 mm padding: exact dynamics give 1.2e-4 rad (190x); one error
# at a time, the unknown payload alone 9.2e-3 rad (its weight is the
# feedforward's largest miss), Coulomb friction alone 3.6e-3, the ±10 % link
# errors alone 4.9e-4.
expect:
  # Every bound holds on all 100 trials, with margin.
  control.min_clearance_mm: {min: 0.0}
  control.joint_rms_ratio: {min: 2}
  control.joint_rms_rad: {max: 0.02}
