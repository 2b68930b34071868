extends: base.yaml
expect:
  track.no_such_metric: null
