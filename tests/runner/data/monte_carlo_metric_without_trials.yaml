# An expectation on a Monte Carlo summary in a single run.
extends: valid_panda.yaml
expect:
  track.joint_rms_rad.p95: {max: 0.05}
