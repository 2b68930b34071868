# A planner benchmark in miniature: BiEST with a budget of validity checks it
# sometimes exceeds (300: cheap enough for the sanitizer run), over Monte
# Carlo trials. A trial whose planner finds no
# path is a data point (trials.csv's status, plan.success_rate), and the
# study is judged by its expectation on the success rate.
name: plan_budget_study
seed: 3
robots: [panda]
monte_carlo: {trials: 6}
world:
  model: ../../../models/panda.xml
  objects:
    - {name: ball, shape: sphere, size_m: [0.05], position_m: [0.5, 0.0, 0.5]}
    - {name: table, shape: box, size_m: [0.25, 0.6, 0.125], position_m: [0.6, 0.0, 0.125]}
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
    planner: biest
    max_validity_checks: 300
expect:
  plan.success_rate: {min: 0.3}
