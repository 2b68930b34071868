name: bad
robots: [panda]
colour: red
steps: []
