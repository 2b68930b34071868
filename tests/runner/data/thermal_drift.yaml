# smoke_kr5 on a KR5 whose links grow 10 K's worth within its 4.75 s
# (tests/runner/thermal_drift_test.cc): a drift large enough to see in the
# flange error against the nominal chain.
extends: ../../../scenarios/smoke_kr5.yaml
name: thermal_drift
world:
  errors:
    - name: warm_up
      type: thermal_drift
      robot: kr5
      source: "cast aluminium: 23 µm/(m·K) (materials handbook); a 10 K rise, for the test"
      expansion_um_per_m_K: 23
      delta_K: 10
      time_constant_s: 1
