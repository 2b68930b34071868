# An expectation this file adds to its base's, and a bound it adds to one of
# the base's: errors at either key name this file's line.
extends: base.yaml
name: child_bad_expectation
expect:
  track.joint_rms_rad: {maxx: 0.01}
