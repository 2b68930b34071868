# Base of the KR5 circle point scenarios (seed 002): test 2 of Table 2 on the
# simulated KUKA KR5 sixx R650. scenarios/kr5_circle_point_test*.yaml extend
# it (`extends:`) and change only what differs: the sweeps, the speed, the
# injected errors and the expectations.
# The robot *is* the seed's robot: its geometry is Table 3's "Avg. 2-6" column
# (incl. beta2), injected as deviations from Table 1; its joint eccentricities
# are the seed's identified Tables 5-7.
# Angles below are Table 2's, i.e. KUKA controller angles A1..A6
# (angles: kuka_controller maps them to Table 1's convention: theta2 = -A2,
# theta3 = -A3, the others equal). Each joint moves alone from its start angle
# in `points` steps of range/points (Table 2's "angle step"), the others held
# at home (A = [0, -90, 90, 0, 90, 0]); while A2 sweeps, A3 is held at 0.
name: kr5_circle_point
description: "seed 002: circle point + eccentricity identification on the KR5"
seed: 2
robots: [kr5]
world:
  model: ../../models/kr5.xml
  timestep_s: 0.001
  # MuJoCo's Euler integrates joint damping implicitly too; the implicit
  # integrator adds only the velocity derivatives of the Coriolis and
  # actuator forces (the servo's PD torques are explicit under both), which
  # a protocol at 1-20 % speed does not feel. It costs a third of the
  # 1.06 M steps of the simulated protocol. Seed 1: in-sample and workspace
  # averages move by 0.3 % or less.
  integrator: euler
  errors:
    - name: geometry
      type: robot_geometry
      robot: kr5
      table:   # m / rad; comments: the Table 3 "Avg. 2-6" deviation from Table 1
        d1:     0.0002389   # +0.2389 mm
        d3:     -0.0003457   # -0.3457 mm
        d4:     0.0002779   # +0.2779 mm
        d5:     6.3e-06   # +0.0063 mm
        theta1: 0.001401499389   # +0.0803 deg
        theta2: -0.0005026548246   # -0.0288 deg
        theta3: -0.000893608577   # -0.0512 deg
        theta4: 0.003705334002   # +0.2123 deg
        theta5: 0.001066396173   # +0.0611 deg
        a1:     -0.0001633   # -0.1633 mm
        a2:     0.0003405   # +0.3405 mm
        a3:     0.0002756   # +0.2756 mm
        a4:     -3.18e-05   # -0.0318 mm
        a5:     -3e-07   # -0.0003 mm
        alpha1: 0.0002984513021   # +0.0171 deg
        alpha2: 0.0001343903524   # +0.0077 deg
        alpha3: -0.0005201081171   # -0.0298 deg
        alpha4: 0.0005061454831   # +0.0290 deg
        alpha5: 0.0003176499239   # +0.0182 deg
        beta2:  0.0009442231253   # +0.0541 deg
    # Seed 002 Tables 5-7 (test 2) as the simulated robot's joint eccentricities:
    # dx dy dz eps_x eps_y = D + A sin(theta + phi) per joint (eps read as degrees).
    - name: eccentricity
      type: joint_eccentricity
      robot: kr5
      preset: seed_002
      # The seed's repeatability, +-0.02 mm (ISO 9283): each joint comes to rest
      # 18 urad (1 sigma) off its encoder angle, redrawn at every motion
      # (tests/calib/eccentricity_test.cc checks RP = 0.02 mm at home).
      rest_scatter_urad: [18, 18, 18, 18, 18, 18]
  sensors:
    # API laser tracker 3 about 2.4 m from the robot (the seed worked at 2.5 m),
    # with the API active target (always faces the beam).
    - type: laser_tracker
      name: tracker
      position_m: [2.0, 1.2, 1.0]
      rpy_deg: [0, 0, 210]
      reflector: active
steps:
  - name: circle_point
    type: circle_point_calibration
    robot: kr5
    tracker: tracker
    target_site: kr5_target
    angles: kuka_controller
    speed_percent: 3
    settle_s: 0.2
    base_nests:
      # models/tools/write_frames.py: three nests on the base plate
      sites: [kr5_base_nest1, kr5_base_nest2, kr5_base_nest3]
      nominal_m: [[0.17320508075688776, 0.1, 0.01], [-0.17320508075688776, 0.1, 0.01], [0, -0.2, 0.01]]
      readings: 5
    runs: 2     # Table 2's "measured points" are two runs of each sweep
    monte_carlo_trials: 0
    seed_test: 2
    sweeps:
      - {joint: 1, start_deg: 167, end_deg: -167, points: 60}
      - {joint: 2, start_deg: -5, end_deg: -162, points: 30, hold_deg: [0, -90, 0, 0, 90, 0]}
      - {joint: 3, start_deg: 145, end_deg: -114, points: 50}
      - {joint: 4, start_deg: 177, end_deg: -177, points: 60}
      - {joint: 5, start_deg: 90, end_deg: -90, points: 30}
      - {joint: 6, start_deg: 178, end_deg: -178, points: 60}
    # Hold-out readings, never fitted: the same criterion on poses none of the
    # tests measure (full ranges, angles between theirs), so that tests with
    # different samples are compared on one set.
    validation_sweeps:
      - {joint: 1, start_deg: 163, end_deg: -163, points: 12}
      - {joint: 2, start_deg: -8, end_deg: -158, points: 12, hold_deg: [0, -90, 0, 0, 90, 0]}
      - {joint: 3, start_deg: 141, end_deg: -110, points: 12}
      - {joint: 4, start_deg: 173, end_deg: -173, points: 12}
      - {joint: 5, start_deg: 86, end_deg: -86, points: 12}
      - {joint: 6, start_deg: 174, end_deg: -174, points: 12}
    # Where the model is used: 300 fresh multi-joint poses inside the swept
    # ranges (collision-free and visible on the nominal cell), measured like
    # the rest (tracker noise, rest scatter, backlash if injected) and never
    # fitted. The workspace_* metrics score each model there, against the
    # readings (pair distances) and against the true target positions.
    workspace_validation: {poses: 300, ranges: swept}
    # The first 30 s of the protocol in real time: the base nests read at
    # home, then joint 1's sweep, the tracker's beam on the target while it
    # settles for each reading.
    # The free camera auto-framed on the robot, its sweeps and the tracker;
    # 16:9, as robot and tracker stand side by side.
    render:
      camera: {azimuth_deg: 145, elevation_deg: -20}
      width_px: 640
      height_px: 360
      fps: 4
      frames: 120
      quality: fast
  - name: eccentricity
    type: identify_eccentricity
    from: circle_point
    fixed_circles: [1, 3, 5]
    # Only the combinations of the 90 parameters that single-joint sweeps can
    # see (about 50; the rest are left at the circle point model's value).
    identify: observable
expect:
  # Headline: the models where the robot is used, 300 fresh multi-joint poses
  # (workspace_validation above), never fitted. Seeds 1-7 of test 2: nominal
  # 0.70 mm, circle point 0.30-0.32 mm, with eccentricities 0.14-0.15 mm
  # (ratio 0.44-0.49); single-joint sweeps cannot see the rest of the
  # eccentric motion (kr5_eccentricity_observable.yaml adds multi-joint poses).
  circle_point.workspace_pair_error_avg_mm: {max: 0.4}
  eccentricity.workspace_pair_error_ratio_vs_cp: {max: 1}
  # In-sample (the readings the models were fitted on), seed Table 4's
  # ordering: nominal > circle point > circle point + eccentricity. Backlash
  # off, the eccentricity model brings the in-sample error to a few times the
  # tracker noise (the seed reached 0.11 mm); this flatters it, see above.
  circle_point.improvement_pct: {min: 0}
  eccentricity.improvement_over_cp_pct: {min: 0}
  eccentricity.distance_error_avg_mm: {max: 0.01}
  eccentricity.converged: {min: 1}
  # Hold-out sweeps: single-joint sweeps at angles between the fitted ones,
  # over the full ranges. They test interpolation along each sweep, not the
  # workspace: the eccentricity model does far better here than at
  # multi-joint poses.
  circle_point.validation_distance_error_avg_cp_mm: {max: 0.08}
  eccentricity.validation_distance_error_avg_mm: {max: 0.02}
