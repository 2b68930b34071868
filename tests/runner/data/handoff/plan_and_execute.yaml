# The second half of panda_pipeline as a scenario of its own: the same cell
# and the same injected errors (seed 5, the same world.errors entry, so the
# same random stream and hence the same true robot), planning and executing
# seed 001's task on whatever description `robots` gives the Panda. Alone it
# uses the bundled (nominal) one; calibrated_handoff_test.cc adds
#   --set robots.panda.description=<DIR>/models/calibration_panda.yaml
# with the file panda_pipeline's calibration step exported.
name: plan_and_execute
seed: 5
robots:
  - {name: panda}
world:
  model: ../../../../models/panda.xml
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
expect:
  control.min_clearance_mm: {min: 0.0}
