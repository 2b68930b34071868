# Planner benchmark, table pick (after MotionBenchMaker's "table pick"): from
# above the table to a grasp between two boxes standing on it.
extends: base/panda_planner_benchmark.yaml
name: panda_benchmark_table_pick
description: Planner benchmark on the Panda, table pick between two boxes (success rate, validity checks, path length per planner)
world:
  objects:
    - {name: table, shape: box, size_m: [0.3, 0.6, 0.02], position_m: [0.55, 0.0, 0.2]}
    - {name: box_left, shape: box, size_m: [0.04, 0.04, 0.1], position_m: [0.55, 0.12, 0.32]}
    - {name: box_right, shape: box, size_m: [0.04, 0.04, 0.1], position_m: [0.55, -0.12, 0.32]}
steps:
  - name: plan
    start_m: [0.3, 0.4, 0.55]
    goal_m: [0.55, 0.0, 0.33]
