# Gives the nested maps no bundled scenario uses (every motion component, a
# base error, per-link dynamics changes), so that key_docs_test sees their
# parsers ask for every key their tables document. Validates; not run.
extends: ../../../scenarios/base/yumi_head_motion.yaml
name: keys_nested_maps
world:
  errors:
    - type: robot_geometry
      robot: yumi_right
      base: {position_m: [0.001, 0, 0], rpy_deg: [0.05, 0, 0]}
    - type: robot_dynamics
      robot: yumi_right
      links:
        - {link: 2, mass_relative: 0.1, com_offset_m: [0.002, 0, 0], inertia_relative: 0.05}
        - {link: 3, mass_kg: 2.0}
steps:
  - name: follow
    motion:
      preset: rest
      duration_s: 20
      sway: {amplitude_mm_deg: [1, 1, 1, 0.5, 0.5, 0.5], frequency_hz: [0.2, 0.3]}
      shifts: {per_min: 1, translation_mm: 5, rotation_deg: 2, duration_s: [0.2, 0.6]}
      turns: {every_s: 8, start_s: 2, yaw_deg: 10, pitch_deg: 5, duration_s: 1.5, hold_s: 1}
      jerks:
        times_s: [5]
        direction: [1, 0, 0]
        distance_mm: 10
        duration_s: 0.75
        hold_s: 1
        return_s: 2
