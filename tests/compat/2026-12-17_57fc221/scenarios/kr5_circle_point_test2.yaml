# Seed 002 (circle point method + joint eccentricities), test 2 of Table 2 on the
# simulated KUKA KR5 sixx R650: base/kr5_circle_point.yaml (the robot, its
# injected errors, the tracker, the protocol) with test 2's sample (the base is test 2).
extends: base/kr5_circle_point.yaml
name: kr5_circle_point_test2
description: "seed 002 test 2: circle point + eccentricity identification on the KR5"
steps:
  - name: circle_point
    seed_test: 2
