extends: cycle_a.yaml
name: cycle_b
