# Extends base.yaml: a new name and seed, one object changed by name and one
# added, a step key changed, one expectation removed and one added.
extends: base.yaml
name: child_scenario
seed: 6
world:
  objects:
    - {name: box, position_m: [0.5, -0.4, 0.2]}
    - {name: pole, shape: cylinder, size_m: [0.02, 0.3], position_m: [0.0, 0.6, 0.3]}
steps:
  - name: track
    segment_durations_s: [0.8]
expect:
  track.joint_max_error_rad: null
  track.ee_max_error_mm: {max: 50}
