extends: base.yaml
world:
  objects:
    - {name: table, remove: true}
