extends: cycle_b.yaml
name: cycle_a
