# Seed 002 (circle point method + joint eccentricities), test 1 of Table 2 on the
# simulated KUKA KR5 sixx R650: base/kr5_circle_point.yaml (the robot, its
# injected errors, the tracker, the protocol) with test 1's sample (10 points per joint).
extends: base/kr5_circle_point.yaml
name: kr5_circle_point_test1
description: "seed 002 test 1: circle point + eccentricity identification on the KR5"
steps:
  - name: circle_point
    seed_test: 1
    sweeps:
      - {joint: 1, start_deg: 167, end_deg: -167, points: 10}
      - {joint: 2, start_deg: -5, end_deg: -162, points: 10, hold_deg: [0, -90, 0, 0, 90, 0]}
      - {joint: 3, start_deg: 145, end_deg: -114, points: 10}
      - {joint: 4, start_deg: 177, end_deg: -177, points: 10}
      - {joint: 5, start_deg: 90, end_deg: -90, points: 10}
      - {joint: 6, start_deg: 178, end_deg: -178, points: 10}
