# Seed 001's own experiment: ten parameters — the joint offsets Δq2…Δq6 and
# the five link lengths 0.316, 0.0825, −0.0825, 0.384, 0.088 m — with the
# seed's injected values (lengths 1 % long, Δq2 = Δq3 = 0.01 rad,
# Δq4 = −0.01 rad, Δq5 = 0; Δq6 = 0 as the seed's table omits it). The seed
# recovered several of them with the wrong sign; the table this step prints
# puts recovered beside actual.
name: panda_calibration_seed
description: Seed 001's ten-parameter Panda calibration, recovered vs actual
seed: 3
robots: [panda]
world:
  model: ../models/panda.xml
  errors:
    - type: robot_geometry
      robot: panda
      # Franka's MDH table: d3 = 0.316, a4 = 0.0825, a5 = -0.0825, d5 = 0.384,
      # a7 = 0.088 (the seed's "d1…d5"); 1 % of each.
      table: {d3: 0.00316, a4: 0.000825, a5: -0.000825, d5: 0.00384, a7: 0.00088}
      joint_offsets_rad: [0, 0.01, 0.01, -0.01, 0, 0, 0]
  sensors:
    - type: laser_tracker
      name: tracker
      position_m: [2.2, 1.0, 0.7]
      rpy_deg: [0, 0, 205]
      reflector: active
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
    reflectors: 1
    # The tracker frame (base) and the reflector position are always
    # estimated with the seed's ten; in the irreducible model the seed's
    # lengths are link2_ty (d3, along −y2), link3_tx (a4), link4_tx (a5),
    # link4_ty (d5) and link6_tx (a7).
    parameters: [base_tx, base_ty, base_tz, base_rx, base_ry, base_rz,
                 dq2, dq3, dq4, dq5, dq6,
                 link2_ty, link3_tx, link4_tx, link4_ty, link6_tx,
                 reflector1_tx, reflector1_ty, reflector1_tz]
    candidates: 1000
    poses: 50
    design: d_optimal
    compare_designs: false
    validation_poses: 100
    seed_table: [q2, d3, q3, a4, q4, a5, d5, q5, q6, a7]
expect:
  calibration.seed_table_sign_errors: {max: 0}
  calibration.seed_table_error_max_sigma: {max: 3.0}
  calibration.parameter_error_max_sigma: {max: 3.0}
  calibration.position_rms_after_mm: {max: 0.013}
