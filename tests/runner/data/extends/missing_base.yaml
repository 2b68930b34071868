extends: no_such_base.yaml
name: missing_base
