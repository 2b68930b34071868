# 10 frames at 6 fps from a 0.5 s step: at most 4 can be taken (a warning;
# those 4 are rendered).
extends: valid_panda.yaml
steps:
  - name: track
    render: {frames: 10}
