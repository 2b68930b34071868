# A resting subject (head on a head rest) followed for three minutes.
extends: base/yumi_head_motion.yaml
name: yumi_head_rest
description: camera platform follows a resting subject's head for 3 minutes (seeded drift, sway, posture shifts)
steps:
  - name: follow
    motion:
      preset: rest
      duration_s: 180
