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
  - name: control
    type: execute_trajectory
    trajectory: plan
    settle_s: 0.3
# Seeds 1-5: feedforward 9.7e-3-1.2e-2 rad joint RMS, PD alone 0.118-0.128,
# gravity only 1.11e-2-1.30e-2; ratio 9.9-12.9 (exact dynamics: 190x at
# 1.2e-4 rad). What limits it (seed 1, one error at a time): the unknown
# payload alone 9.2e-3 rad (its weight is the feedforward's largest miss, a
# 15-18 mm sag at the goal under the PD gains), Coulomb friction alone
# 3.6e-3, the ±10 % link errors alone 4.9e-4. The sag uses up the planner's
# 10 mm padding: control.min_clearance_mm is -0.66 to -1.14 mm (the arm
# touches the obstacles), reported, not expected.
expect:
  # Feedforward still cuts the joint RMS at least 5x against PD alone
  # (bound with margin under the 9.9 of seed 5).
  control.joint_rms_ratio: {min: 7}
  control.joint_rms_rad: {max: 0.02}
