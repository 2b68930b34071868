# valid_panda.yaml under another name with a bound no run can meet: a
# scenario that runs and misses (exit 1), for multi-file runs and JUnit.
extends: valid_panda.yaml
name: tiny_panda_missed
expect:
  track.joint_rms_rad: {max: 1.0e-12}
