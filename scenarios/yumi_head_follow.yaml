# Seed 004 (Tvede-Möller): the YuMi's right arm carries the camera platform
# and follows a head with the thesis's final tuning, base/yumi_head_follow.yaml
# as it is: the final tuning against the targets.
extends: base/yumi_head_follow.yaml
name: yumi_head_follow
description: camera platform follows a scripted head from seven simulated VL6180X ToF sensors (final tuning)
expect:
  # The issue's targets for the final tuning.
  follow.position_rms_mm: {max: 3.0}
  follow.orientation_rms_deg: {max: 2.0}
  follow.joint_limit_hits: {max: 0}
  # Baselines for the variants (seeds 1-4: lag 0.27 s, peak acceleration
  # <= 0.11 m/s^2, oscillation <= 0.05 mm, 0.3 % of samples rejected).
  follow.lag_s: {max: 0.30}
  follow.peak_accel_m_s2: {max: 0.15}
  follow.oscillation_mm: {max: 0.06}
  follow.rejected_fraction: {max: 0.01}
