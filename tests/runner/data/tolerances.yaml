# Per-metric tolerances for `testbed compare`, carried in report.json.
name: tolerances
robots: [panda]
world:
  model: ../../../models/panda.xml
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
tolerances:
  plan.path_length_final_rad: {rtol: 0.05}
  plan.duration_s: {atol: 0.02, rtol: 0.01}
