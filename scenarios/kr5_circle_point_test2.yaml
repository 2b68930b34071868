# Seed 002 (circle point method + joint eccentricities), test 2 of Table 2 on the
# simulated KUKA KR5 sixx R650: base/kr5_circle_point.yaml (the robot, its
# injected errors, the tracker, the protocol) with test 2's sample (the base is test 2).
extends: base/kr5_circle_point.yaml
name: kr5_circle_point_test2
description: "seed 002 test 2: circle point + eccentricity identification on the KR5"
steps:
  - name: circle_point
    seed_test: 2
    # The table's sigma from 50 synthetic re-analyses with the tracker's
    # datasheet noise.
    monte_carlo_trials: 50
expect:
  # The identified table against the protocol's limit (the same analysis of
  # the true target positions): within tracker noise. Against the injected
  # geometry it is off by 14-550 sigma, because the table absorbs the
  # eccentricities' constant parts (joint 5's D_dz = +0.31 mm is d5's
  # +0.30 mm): a model-class difference, not an estimator bias.
  circle_point.dh_max_noise_error_over_sigma: {max: 4}
