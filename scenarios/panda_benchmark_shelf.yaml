# Planner benchmark, shelf (after MotionBenchMaker's "cage"/"box" problems): from
# beside the shelf into its lower compartment.
extends: base/panda_planner_benchmark.yaml
name: panda_benchmark_shelf
description: Planner benchmark on the Panda, reaching into a shelf (success rate, validity checks, path length per planner)
world:
  objects:
    - {name: back, shape: box, size_m: [0.01, 0.3, 0.35], position_m: [0.82, 0.0, 0.45]}
    - {name: side_left, shape: box, size_m: [0.15, 0.01, 0.35], position_m: [0.67, 0.3, 0.45]}
    - {name: side_right, shape: box, size_m: [0.15, 0.01, 0.35], position_m: [0.67, -0.3, 0.45]}
    - {name: top, shape: box, size_m: [0.15, 0.3, 0.01], position_m: [0.67, 0.0, 0.8]}
    - {name: board, shape: box, size_m: [0.15, 0.3, 0.01], position_m: [0.67, 0.0, 0.5]}
    - {name: bottom, shape: box, size_m: [0.15, 0.3, 0.01], position_m: [0.67, 0.0, 0.1]}
steps:
  - name: plan
    start_m: [0.3, 0.35, 0.6]
    goal_m: [0.62, 0.0, 0.3]
