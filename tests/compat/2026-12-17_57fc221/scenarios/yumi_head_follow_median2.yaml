# Seed 004 (Tvede-Möller): the YuMi's right arm carries the camera platform
# and follows a head with the thesis's final tuning, base/yumi_head_follow.yaml
# with the median filter rejecting beyond 2 sigma instead of 10. Judged over 8
# Monte Carlo trials (new sensor noise and outliers each): single runs scatter
# widely (seeds 1-20: 4.5-13 mm RMS, lag 0.01-1.0 s), so one draw would make
# a flaky expectation.
extends: base/yumi_head_follow.yaml
name: yumi_head_follow_median2
description: "median filter rejecting beyond 2 sigma (seed 004 fig. 4.14-4.15: delay)"
monte_carlo: {trials: 8}
steps:
  - name: follow
    filter:
      median_k_sigma: 2
expect:
  # Seed 004 §4.3: a 2 sigma median filter rejects too much and the platform
  # falls behind: many rejected samples (>= 22 % in each of seeds 1-20) and
  # the position target (3 mm RMS) missed in every trial. The lag is reported
  # but not bounded: with the window holding accepted samples only, part of
  # the "delay" is a lasting offset and the lag estimate scatters from 0.01
  # to 1.0 s between seeds.
  follow.rejected_fraction.p05: {min: 0.10}
  follow.position_rms_mm.p05: {min: 3.0}
  follow.joint_limit_hits.max: {max: 0}
