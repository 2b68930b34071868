# A sudden jerk of the head toward the front of the platform.
extends: base/yumi_head_motion.yaml
name: yumi_head_jerk
description: the head jerks 40 mm toward the platform's front; the supervisor backs the platform off before contact
steps:
  - name: follow
    motion:
      preset: jerk
