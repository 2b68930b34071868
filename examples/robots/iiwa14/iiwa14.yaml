# KUKA LBR iiwa 14 R820 from its URDF (iiwa14.urdf beside this file): the
# chain, joint ranges, speeds, torques and link masses come from the URDF;
# this file adds what a URDF does not carry.
name: iiwa14
urdf:
  file: iiwa14.urdf
  base_link: iiwa_link_0
  tip_link: iiwa_link_ee
limits:
  # URDF has no acceleration limits: about ten times each joint's speed per
  # second, as for the bundled arms.
  ddq_max_rad_s2: [15, 7.5, 10, 12.5, 15, 20, 20]
# Elbow bent, flange pointing down in front of the base: collision-free and
# away from the straight-up singular pose (all zeros).
home_deg: [0, 30, 0, -90, 0, 60, 0]
servo:
  kp_Nm_per_rad: [1200, 1200, 800, 800, 300, 150, 50]
  kd_Nms_per_rad: [60, 60, 40, 40, 20, 10, 4]
mjcf:
  # Three laser-tracker reflectors on a plate at the flange: 70 mm around
  # the flange axis, 30 mm out (as the bundled arms carry them).
  reflector_positions_m: [[0.07, 0, 0.03], [-0.035, 0.0606218, 0.03], [-0.035, -0.0606218, 0.03]]
