name: bad
robots: [panda]
world:
  timestep_s: 0.5
steps: []
