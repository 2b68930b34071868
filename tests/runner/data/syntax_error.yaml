name: bad
robots: [panda
steps: []
