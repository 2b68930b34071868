# Seed 002 (circle point method + joint eccentricities), test 5 of Table 2 on the
# simulated KUKA KR5 sixx R650: base/kr5_circle_point.yaml (the robot, its
# injected errors, the tracker, the protocol) with test 5's local ranges.
extends: base/kr5_circle_point.yaml
name: kr5_circle_point_test5
description: "seed 002 test 5: circle point + eccentricity identification on the KR5"
steps:
  - name: circle_point
    seed_test: 5
    sweeps:
      - {joint: 1, start_deg: 80, end_deg: -80, points: 30}
      - {joint: 2, start_deg: -40, end_deg: -120, points: 15, hold_deg: [0, -90, 0, 0, 90, 0]}
      - {joint: 3, start_deg: 80, end_deg: -50, points: 25}
      - {joint: 4, start_deg: 90, end_deg: -90, points: 30}
      - {joint: 5, start_deg: 45, end_deg: -45, points: 15}
      - {joint: 6, start_deg: 90, end_deg: -90, points: 30}
expect:
  # This test's local ranges do not cover the hold-out's full ranges: no bound
  # on the circle-point model there; the eccentricity model still
  # extrapolates to within 0.03 mm.
  circle_point.validation_distance_error_avg_cp_mm: null
  eccentricity.validation_distance_error_avg_mm: {max: 0.03}
