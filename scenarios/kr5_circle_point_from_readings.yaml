# Seed 002's circle point method and joint eccentricities on the KR5 from a
# readings file alone, as with a user's own laser tracker measurements:
# nothing is simulated or measured, and nothing is scored against a truth.
# data/kr5_circle_point_test2_readings.csv holds the readings
# circle_point_calibration took in kr5_circle_point_test2.yaml at its seed 2
# (base nests, protocol sweeps, hold-out sweeps, workspace poses: the format
# is in the README, "Readings files"). The world gives what the estimator
# knows of the cell: the nominal KR5 (its target seat on the flange) and the
# tracker's datasheet; the robot's errors are nowhere here.
#
# The estimate is the simulated run's to the last digit (the same circle point
# table and exported model, the same eccentricities): in-sample 0.2535 ->
# 0.0691 mm (circle point) -> 0.0051 mm (eccentric), workspace pair error
# 0.710 -> 0.323 -> 0.148 mm. What needs the truth (Table 3's injected
# column and errors, the workspace position errors, the recovery of each
# eccentricity function) is absent.
name: kr5_circle_point_from_readings
description: "KR5 circle point + eccentricity identification from a readings file (no simulation)"
seed: 2
robots: [kr5]
world:
  model: ../models/kr5.xml
  timestep_s: 0.001
  sensors:
    - type: laser_tracker
      name: tracker
      position_m: [2.0, 1.2, 1.0]
      rpy_deg: [0, 0, 210]
      reflector: active
steps:
  - name: circle_point
    type: circle_point_calibration
    robot: kr5
    tracker: tracker
    target_site: kr5_target
    readings: data/kr5_circle_point_test2_readings.csv
    base_nests:
      sites: [kr5_base_nest1, kr5_base_nest2, kr5_base_nest3]
      nominal_m: [[0.17320508075688776, 0.1, 0.01], [-0.17320508075688776, 0.1, 0.01], [0, -0.2, 0.01]]
    seed_test: 2
    # The table's sigma from 50 synthetic re-analyses with the tracker's
    # datasheet noise: what a user without a truth can say of each entry.
    monte_carlo_trials: 50
  - name: eccentricity
    type: identify_eccentricity
    from: circle_point
    fixed_circles: [1, 3, 5]
    identify: observable
expect:
  circle_point.points: {min: 486, max: 486}
  circle_point.distance_error_avg_cp_mm: {max: 0.08}
  circle_point.workspace_pair_error_avg_mm: {max: 0.4}
  eccentricity.distance_error_avg_mm: {max: 0.01}
  eccentricity.workspace_pair_error_ratio_vs_cp: {max: 1}
