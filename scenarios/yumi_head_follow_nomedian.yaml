# Seed 004 (Tvede-Möller): the YuMi's right arm carries the camera platform
# and follows a head with the thesis's final tuning, base/yumi_head_follow.yaml
# without the median filter. Judged over 8 Monte Carlo trials: whether a
# large outlier arrives while the platform is moving changes from one draw to
# the next (seeds 1-20: peak acceleration 0.14-0.37 m/s^2).
extends: base/yumi_head_follow.yaml
name: yumi_head_follow_nomedian
description: "no median filter (seed 004 fig. 4.16: outliers make the platform jab)"
monte_carlo: {trials: 8}
steps:
  - name: follow
    filter:
      median: false
expect:
  # Seed 004 §4.3: without the median filter outliers make the platform jab:
  # on average, peak acceleration above the final tuning's bound (0.15 m/s^2;
  # the final tuning stays below 0.11 in seeds 1-20) and jabs above 0.15 mm.
  follow.peak_accel_m_s2.mean: {min: 0.18}
  follow.jab_mm.mean: {min: 0.15}
  follow.rejected_fraction.max: {max: 0}
  follow.joint_limit_hits.max: {max: 0}
