# Voluntary yaw turns and nods.
extends: base/yumi_head_motion.yaml
name: yumi_head_turns
description: camera platform follows voluntary head turns (yaw up to 20 deg) and nods (pitch up to 10 deg)
steps:
  - name: follow
    motion:
      preset: turns
    # The thesis's orientation tuning (Kalman kp = 1, pole -0.5) lags a 20 deg
    # turn by up to 38 deg; its plates then touch the band (up to 6.9 N in
    # seeds 1-10). Faster for turns: kp = 4 and a double pole at -1.
    filter:
      kalman_orientation: [4, 1]
    control:
      orientation_pole_rad_s: 1.0
