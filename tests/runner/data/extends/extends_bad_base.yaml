extends: bad_base.yaml
name: extends_bad_base
