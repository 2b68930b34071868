name: bad
robots: [panda]
steps:
  - name: fly
    type: teleport
