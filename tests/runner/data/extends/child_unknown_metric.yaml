# An expectation of a metric the step does not have, added under extends.
extends: base.yaml
name: child_unknown_metric
expect:
  track.settle_time_s: {max: 1}
