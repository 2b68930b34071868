# A small rendered calibration: 16 D-optimal poses and 10 validation poses
# of the Panda, 5 stills spread over the 26 (tests/runner/calibration_frames_test.cc).
name: calibration_render
description: stills of a calibration, with the tracker beam and the status text
seed: 3
robots: [panda]
world:
  model: ../../../models/panda.xml
  sensors:
    - {type: laser_tracker, name: tracker, position_m: [2.2, 1.0, 0.7], rpy_deg: [0, 0, 205]}
steps:
  - name: calibration
    type: calibrate_geometry
    robot: panda
    tracker: tracker
    reflectors: 3
    candidates: 200
    poses: 16
    compare_designs: false
    validation_poses: 10
    render:
      camera: {lookat_m: [1.0, 0.45, 0.45], distance_m: 2.9, azimuth_deg: 115, elevation_deg: -20}
      width_px: 320
      height_px: 240
      frames: 5
      quality: fast
