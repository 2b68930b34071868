# The Panda planner benchmark's common part (MotionBenchMaker-like problems
# extend it: panda_benchmark_{table_pick,shelf,bookshelf}.yaml): the whole
# arm planned in joint space by every planner of the sweep, over Monte Carlo
# trials (each trial a new planner seed and IK draw), with one budget of
# validity checks for all, so that success rate, validity checks (the
# deterministic cost) and path length compare per planner; planning times and
# OMPL's benchmark log for Planner Arena in DIR/planner_benchmark.log.
seed: 1
robots: [panda]
monte_carlo: {trials: 4}
sweep:
  # A small set for CI (seconds); every planner: --sweep steps.plan.planner=rrt,
  # rrt_connect,rrt_star,… (testbed describe plan_joint_path lists them).
  steps.plan.planner: [rrt_connect, rrt, rrt_star, biest, sbl, pdst, est, fmt_star]
world:
  model: ../../models/panda.xml
  timestep_s: 0.001
steps:
  - name: plan
    type: plan_joint_path
    robot: panda
    start_m: [0.45, 0.25, 0.5]
    goal_m: [0.45, -0.25, 0.5]
    planner: rrt_connect
    motion_resolution_rad: 0.02
    padding_m: 0.005
    max_validity_checks: 200000
    rrt_star_iterations: 1000
    shortcut_iterations: 100
    velocity_scale: 0.5
    acceleration_scale: 0.5
expect:
  # Failures are data here (each planner's success rate is the result);
  # what a planner returns must never collide.
  plan.success_rate: {min: 0}
  plan.min_clearance_mm.min: {min: 0}
