# A circle-point sweep that does not turn its joint (start = end): refused.
name: bad
robots: [kr5]
world:
  model: ../../../models/kr5.xml
  sensors:
    - {type: laser_tracker, name: tracker, position_m: [2.0, 1.2, 1.0], reflector: active}
steps:
  - name: circle_point
    type: circle_point_calibration
    robot: kr5
    tracker: tracker
    base_nests:
      sites: [kr5_base_nest1, kr5_base_nest2, kr5_base_nest3]
      nominal_m: [[0.17320508075688776, 0.1, 0.01], [-0.17320508075688776, 0.1, 0.01], [0, -0.2, 0.01]]
    sweeps:
      - {joint: 1, start_deg: 160, end_deg: -160, points: 10}
      - {joint: 2, start_deg: 5, end_deg: 150, points: 10}
      - {joint: 3, start_deg: 10, end_deg: 10, points: 10}
      - {joint: 4, start_deg: 170, end_deg: -170, points: 10}
      - {joint: 5, start_deg: 90, end_deg: -90, points: 10}
      - {joint: 6, start_deg: 170, end_deg: -170, points: 10}
    validation_sweeps:
      - {joint: 1, start_deg: 160, end_deg: -160, points: 10}
      - {joint: 2, start_deg: 5, end_deg: 150, points: 10}
      - {joint: 3, start_deg: 10, end_deg: 10, points: 10}
      - {joint: 4, start_deg: 170, end_deg: -170, points: 10}
      - {joint: 5, start_deg: 90, end_deg: -90, points: 10}
      - {joint: 6, start_deg: 170, end_deg: -170, points: 10}
