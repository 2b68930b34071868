name: bad
robots: [panda]
world:
  model: no_such_model.xml
steps: []
