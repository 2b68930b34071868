# A calibration handed to a later run: the Panda of panda_pipeline (same cell,
# same injected errors, drawn from panda_pipeline's seed: the same true robot) plans and executes
# seed 001's task on the description panda_pipeline's calibration step
# exported, loaded in place of the bundled Panda; the simulated robot is
# unchanged. With the nominal description the goal is about 2.7 mm off; on
# the calibrated one about 0.05 mm (identification plus settling error).
#
# scenarios/data/panda_pipeline_calibration_panda.yaml is that export. After
# a change to panda_pipeline or to the calibration, regenerate it with
#   build/testbed run scenarios/panda_pipeline.yaml --no-render --out /tmp/pp
#   cp /tmp/pp/models/calibration_panda.yaml scenarios/data/panda_pipeline_calibration_panda.yaml
# (tests/runner/calibrated_handoff_test.cc does the same handoff live.)
name: panda_calibrated_handoff
description: Panda plans and executes on a calibrated description file from an earlier run
seed: 5
robots:
  - {name: panda, description: data/panda_pipeline_calibration_panda.yaml}
world:
  model: ../models/panda.xml
  objects:
    - {name: ball, shape: sphere, size_m: [0.05], position_m: [0.5, 0.0, 0.5], rgba: [0.85, 0.2, 0.2, 1]}
    - {name: table, shape: box, size_m: [0.25, 0.6, 0.125], position_m: [0.6, 0.0, 0.125], rgba: [0.55, 0.42, 0.3, 1]}
  errors:
    # The same physical robot under any --seed: its errors are drawn from
    # seed 5, the seed panda_pipeline calibrated it with.
    - type: robot_geometry
      robot: panda
      seed: 5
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
    render:                    # the calibrated robot's run (the view of panda_planning)
      camera: {lookat_m: [0.35, 0.0, 0.4], distance_m: 1.5, azimuth_deg: 200, elevation_deg: -55}
      width_px: 480
      height_px: 360
      fps: 20
      quality: fast
expect:
  control.min_clearance_mm: {min: 0.0}
  # A tenth of the nominal description's 2.7 mm (panda_pipeline's ratio 10).
  control.goal_error_mm: {max: 0.27}
