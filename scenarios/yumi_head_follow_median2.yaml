# Seed 004 (Tvede-Möller): the YuMi's right arm carries the camera platform
# and follows a head with the thesis's final tuning, base/yumi_head_follow.yaml
# with the median filter rejecting beyond 2 sigma instead of 10. Judged over 8
# Monte Carlo trials (new sensor noise and outliers each).
#
# Seed 004 §4.3 found a 2 sigma filter "rejecting measurements too rigorously"
# and delaying the platform. Before issue 11 this simulation agreed — but only
# because its filter's window kept accepted samples only, which locks a
# coordinate out once the signal has moved 2 sigma from the frozen median
# (then: 22-43 % rejected, 4.5-13 mm RMS, a lasting offset rather than a
# delay). With the window holding the raw history the delay is gone, and the
# simulation disagrees with the thesis: seeds 1-8 give a lag of
# 0.287 +- 0.004 s against 0.276 +- 0.004 s at 10 sigma (+11 ms), a steady
# offset of 0.50 +- 0.26 mm against 0.44 +- 0.14 mm, 2.38 against 2.24 mm RMS,
# with 8.1 % of the samples rejected against 0.4 % (the Gaussian tail beyond
# 2 sigma of a 25-sample median is 5.2 %, the motion adds the rest). The
# thesis's delay is what a lock-out produces, not what 2 sigma does.
extends: base/yumi_head_follow.yaml
name: yumi_head_follow_median2
description: "median filter rejecting beyond 2 sigma (seed 004 fig. 4.14-4.15; with a raw-history window: no delay)"
monte_carlo: {trials: 8}
steps:
  - name: follow
    filter:
      median_k_sigma: 2
expect:
  # Many samples rejected (the 2 sigma tail), but no lock-out: the position
  # target (3 mm RMS) and the 10 sigma lag (0.28 s) are kept.
  follow.rejected_fraction.p05: {min: 0.05}
  follow.position_rms_mm.p95: {max: 3.0}
  follow.lag_s.p95: {max: 0.32}
  follow.joint_limit_hits.max: {max: 0}
