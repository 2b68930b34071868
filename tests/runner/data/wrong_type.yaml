name: bad
seed: abc
robots: [panda]
steps: []
