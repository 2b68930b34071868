# Found by the description fuzzer's campaign: the name a/xes_ar} (element names allow
# YAML's flow characters) was written back unquoted, and the file did not load
# (names are now quoted where YAML needs it).
# A description file that takes its chain from a URDF (axes.urdf beside it):
# what the URDF lacks is here.
name: a/xes_ar}
urdf:
  file: axes.urdf
  base_link: base
  tip_link: tool0
limits:
  # j3 is continuous: the URDF gives it no range, so the file gives all five.
  q_min_rad: [-2.9, -2, -2.9670597283903604, -2.5, -3]
  q_max_rad: [2.9, 2, 2.9670597283903604, 2.5, 3]
  ddq_max_rad_s2: [5, 5, 5, 5, 5]
servo:
  kp_Nm_per_rad: [900, 900, 400, 200, 100]
  kd_Nms_per_rad: [60, 60, 25, 12, 6]
mjcf:
  reflector_positions_m: [[0.05, 0, 0.02], [-0.025, 0.0433, 0.02], [-0.025, -0.0433, 0.02]]
