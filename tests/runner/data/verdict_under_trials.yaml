# valid_panda.yaml with a bound no run can meet, for the verdict rows under
# --trials (a plain metric name judged on its Monte Carlo mean).
extends: valid_panda.yaml
expect:
  track.joint_rms_rad: {max: 1.0e-12}
