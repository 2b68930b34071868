# Seed 002's eccentricity model with a protocol that can see it. Single-joint
# sweeps (Table 2) leave about 40 of the 90 eccentricity parameters
# unobservable, and several of those move the target at multi-joint poses;
# here 150 multi-joint poses inside the swept ranges join the sweeps in the
# eccentricity fit (eq. 18 over all of them), so that the model holds where
# the robot works. Scored, like every KR5 scenario, on 300 other fresh
# multi-joint poses (workspace_*), never fitted.
extends: base/kr5_circle_point.yaml
name: kr5_eccentricity_observable
description: "KR5: eccentricities identified from sweeps plus multi-joint poses, scored at fresh workspace poses"
steps:
  - name: circle_point
    seed_test: 0
    identification_poses: {poses: 150, ranges: swept}
expect:
  # Ten times better than circle point alone at fresh workspace poses, and
  # absolute positions within 0.05 mm. Seeds 1-6: 0.010-0.012 mm pair error
  # (circle point 0.30-0.32 mm), 0.016-0.020 mm position RMS.
  eccentricity.workspace_pair_error_avg_mm: {max: 0.03}
  eccentricity.workspace_position_rms_mm: {max: 0.05}
