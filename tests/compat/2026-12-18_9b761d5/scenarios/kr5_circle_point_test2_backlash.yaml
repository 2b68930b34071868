# Seed 002 (circle point method + joint eccentricities), test 2 of Table 2 on the
# simulated KUKA KR5 sixx R650: base/kr5_circle_point.yaml with backlash on
# (direction-dependent joint offsets). The eccentricity model cannot represent
# a direction-dependent offset: this scenario reports what is left (no
# 0.01 mm bound here, by design).
extends: base/kr5_circle_point.yaml
name: kr5_circle_point_test2_backlash
description: "seed 002 test 2 with backlash: what the eccentricity model cannot remove"
world:
  errors:
    - name: eccentricity
      # Backlash (total play, urad): joint 4's 2300 urad moves the target by about
      # 0.25 mm, the largest the seed saw.
      backlash_urad: [300, 300, 500, 2300, 800, 500]
steps:
  - name: eccentricity
    # Backlash is outside the model: LM creeps along a flat valley and needs more
    # iterations (about 150 in all) to meet the 1e-12 cost tolerance.
    max_iterations: 120
expect:
  # Backlash (outside both models) adds about 0.1 mm at the workspace poses,
  # where each pose is approached from a random direction: circle point 0.41
  # mm, with eccentricities 0.28 mm (seed 2).
  circle_point.workspace_pair_error_avg_mm: {max: 0.6}
  eccentricity.distance_error_avg_mm: null
  circle_point.validation_distance_error_avg_cp_mm: null
  eccentricity.validation_distance_error_avg_mm: null
