# calibration_render.yaml with a tracker that has systematic errors
# (tests/runner/tracker_systematics_test.cc). Leica AT960 class: the MPE of
# a point is ±15 µm + 6 µm/m; half of each MPE taken as σ.
extends: calibration_render.yaml
name: tracker_systematics
world:
  sensors:
    - name: tracker
      systematic:
        source: "Leica Absolute Tracker AT960 datasheet: ADM MPE ±10 µm, Uxyz MPE ±15 µm + 6 µm/m (σ = MPE / 2); refraction 0.93 ppm/K (Edlén) for 0.5 K"
        distance_offset_um: 5
        scale_ppm: 0.5
        azimuth_error_urad: 3
        elevation_error_urad: 3
