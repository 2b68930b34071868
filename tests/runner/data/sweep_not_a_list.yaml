# A sweep entry must list its values.
extends: study_small.yaml
sweep:
  steps.calibration.poses: 20
