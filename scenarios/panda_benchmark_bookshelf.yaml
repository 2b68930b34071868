# Planner benchmark, bookshelf (after MotionBenchMaker's "bookshelf"): from one
# compartment of a tall shelf to the one above it, around the board between.
extends: base/panda_planner_benchmark.yaml
name: panda_benchmark_bookshelf
description: Planner benchmark on the Panda, from one bookshelf compartment to the next (success rate, validity checks, path length per planner)
world:
  objects:
    - {name: back, shape: box, size_m: [0.01, 0.35, 0.45], position_m: [0.85, 0.0, 0.45]}
    - {name: side_left, shape: box, size_m: [0.14, 0.01, 0.45], position_m: [0.71, 0.35, 0.45]}
    - {name: side_right, shape: box, size_m: [0.14, 0.01, 0.45], position_m: [0.71, -0.35, 0.45]}
    - {name: board_low, shape: box, size_m: [0.14, 0.35, 0.01], position_m: [0.71, 0.0, 0.25]}
    - {name: board_mid, shape: box, size_m: [0.14, 0.35, 0.01], position_m: [0.71, 0.0, 0.5]}
    - {name: board_high, shape: box, size_m: [0.14, 0.35, 0.01], position_m: [0.71, 0.0, 0.75]}
steps:
  - name: plan
    start_m: [0.63, 0.15, 0.37]
    goal_m: [0.63, -0.15, 0.62]
    ee_rpy_rad: [0, 1.5708, 0]   # the hand pointing into the shelf
