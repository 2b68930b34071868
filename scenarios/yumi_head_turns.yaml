# Voluntary yaw turns and nods.
extends: base/yumi_head_motion.yaml
name: yumi_head_turns
description: camera platform follows voluntary head turns (yaw up to 20 deg) and nods (pitch up to 10 deg)
steps:
  - name: follow
    motion:
      preset: turns
