# Seed 002 (circle point method + joint eccentricities), test 2 of Table 2 on the
# simulated KUKA KR5 sixx R650: base/kr5_circle_point.yaml without
# eccentricities (and so without the rest scatter that entry carries); the
# circle-point table must match the injected one within 4 sigma (max over its
# rows), sigma from a 50-trial parametric Monte Carlo.
extends: base/kr5_circle_point.yaml
name: kr5_circle_point_test2_no_eccentricity
description: "seed 002 test 2 without eccentricities: circle-point table vs injected within 3 sigma (Monte Carlo)"
world:
  errors:
    - {name: eccentricity, remove: true}
steps:
  - name: circle_point
    monte_carlo_trials: 50
expect:
  # Every row of the circle-point table close to the injected value in units
  # of its sigma (50-trial parametric Monte Carlo of the tracker noise). The
  # max of |error|/sigma over the table's rows exceeds 3 in several % of seeds
  # by chance alone (more with sigma itself known to ~10 % from 50 trials);
  # 4 keeps that below ~1 %, while a wrong axis or sign gives tens.
  circle_point.dh_max_error_over_sigma: {max: 4}
  circle_point.validation_distance_error_avg_cp_mm: null
  eccentricity.validation_distance_error_avg_mm: null
