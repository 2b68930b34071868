# A bad value of its own, two levels down: the message must name this file.
extends: child.yaml
steps:
  - name: track
    settle_s: -1
