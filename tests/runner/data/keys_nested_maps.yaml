# Gives the nested maps no bundled scenario uses (every motion component, a
# base error, per-link dynamics changes, a declared simulated arm), so that key_docs_test sees their
# parsers ask for every key their tables document. Validates; not run.
extends: ../../../scenarios/base/yumi_head_motion.yaml
name: keys_nested_maps
# The simulated arm declared explicitly (here the bundled file itself).
robots:
  - {name: yumi_right, simulated_as: ../../../models/robots/yumi_right.yaml}
  - yumi_left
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
    # The neck, the collision detection and the guard after a trip
    # (issue 24), and the legacy key that now only warns.
    neck:
      stiffness_N_per_m: 1000
      damping_Ns_per_m: 93
      rotational_stiffness_Nm_per_rad: 20
      rotational_damping_Nms_per_rad: 0.84
    collision_detection: {bandwidth_per_s: 50, torque_noise_Nm: 0.1}
    control:
      max_joint_accel_rad_s2: 10
      position_band_mm: [0, 0]
      orientation_band_deg: [0, 0]
      consistent_rms_mm: 1.5
      max_inconsistent_s: 0.12
    safety:
      collision_noise_N: 0.5
      keep_out_mm: 28
      retreat_gain_per_s: 8
      retreat_accel_m_s2: 4
      yield_mm_s_per_N: 20
      yield_deadband_N: 3
      resume: true
      resume_distance_mm: 32
      resume_after_s: 1
      resume_force_N: 1
      max_platform_accel_m_s2: 8
