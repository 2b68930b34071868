# A planner benchmark in miniature: RRT with a budget of validity checks it
# sometimes exceeds, over Monte Carlo trials. A trial whose planner finds no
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
    planner: rrt
    max_validity_checks: 150000
expect:
  plan.success_rate: {min: 0.3}
