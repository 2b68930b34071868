# A sudden jerk of the head toward the platform's front (the "jerk" preset:
# the resting subject of yumi_head_rest.yaml, plus at 8 s a 40 mm move along
# +x in 0.75 s, peak 100 mm/s and 53 mm/s on average, held 1 s, back in 2 s;
# issue 11 asks for 30-50 mm at >= 50 mm/s). The front plate is 38 mm from
# the front sensors and 34.5 mm from the band (less where the band bends),
# and the platform, tuned as the thesis tuned it (poles -2/-0.5), follows far
# too slowly to get away: only the supervisor can prevent contact. It trips
# on the predicted approach (follow.fault_code 8) 0.40-0.44 s into the jerk
# and backs the platform off 45 mm at up to 0.4 m/s. Seeds 1-10: no contact
# at all, closest true ToF range 12.3-14.8 mm, platform at rest again
# 0.36-0.38 s after the trip (follow.stop_time_s: the back-off included).
extends: base/yumi_head_motion.yaml
name: yumi_head_jerk
description: the head jerks 40 mm toward the platform's front; the supervisor backs the platform off before contact
steps:
  - name: follow
    motion:
      preset: jerk
expect:
  follow.max_contact_force_N: {max: 10}
  follow.tripped: {min: 1}
  follow.stop_time_s: {max: 0.6}
  follow.min_head_distance_mm: {min: 8}
  follow.joint_limit_hits: {max: 0}
