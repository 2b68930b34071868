# Seed 004 (Tvede-Möller): the YuMi's right arm carries the camera platform
# and follows a head with the thesis's final tuning, base/yumi_head_follow.yaml
# with double poles at -4 (position) and -1 (orientation) instead of -2/-0.5.
extends: base/yumi_head_follow.yaml
name: yumi_head_follow_poles4
description: "double poles at -4 (position) and -1 (orientation) (seed 004 fig. 4.18: oscillation)"
steps:
  - name: follow
    control:
      position_pole_rad_s: 4.0
      orientation_pole_rad_s: 1.0
expect:
  # Seed 004 §4.3: poles at -4/-1 track faster but oscillate: the fast part
  # of the position error is above the final tuning's bound (0.06 mm), and
  # the RMS errors are smaller.
  follow.oscillation_mm: {min: 0.07}
  follow.peak_accel_m_s2: {min: 0.15}
  follow.lag_s: {max: 0.2}
  follow.position_rms_mm: {max: 3.0}
  follow.joint_limit_hits: {max: 0}
