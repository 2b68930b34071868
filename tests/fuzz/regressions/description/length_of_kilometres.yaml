# Found by the description fuzzer's campaign: a d_m of 9811.05 m loaded, and the URDF
# written from the description was refused (lengths are now bounded at 1 km).
# Universal Robots UR10e from its published DH table: a robot of your own
# described by a joint table (examples/robots/README.md). Generate its MJCF
# with `testbed mjcf ur10e.yaml --out ur10e.xml`.
name: ur10e

kinematics:
  # Universal Robots, "DH parameters for calculations of kinematics and
  # dynamics" (UR support article, UR10e column): standard DH, theta = q.
  joints:
    - {convention: dh, d_m: 0.1807, theta_deg: 0, a_m: 0, alpha_deg: 90}
    - {convention: dh, d_m: 0, theta_deg: 0, a_m: -0.6127, alpha_deg: 0}
    - {convention: dh, d_m: 0, theta_deg: 0, a_m: -0.57155, alpha_deg: 0}
    - {convention: dh, d_m: 0.17415, theta_deg: 0, a_m: 0, alpha_deg: 90}
    - {convention: dh, d_m: 9811.05, theta_deg: 0, a_m: 0, alpha_deg: -90}
    - {convention: dh, d_m: 0.11655, theta_deg: 0, a_m: 0, alpha_deg: 0}

limits:
  # UR10e technical specifications: every joint +/-360 deg; 120 deg/s on the
  # base and shoulder (size 4 joints), 180 deg/s on the others; torques of
  # the size 4, 3 and 2 joints, 330, 150 and 56 N m.
  q_min_deg: [-360, -360, -360, -360, -360, -360]
  q_max_deg: [360, 360, 360, 360, 360, 360]
  dq_max_deg_s: [120, 120, 180, 180, 180, 180]
  # As for the UR5e: UR's MoveIt configuration uses 5 rad/s^2 on every joint.
  ddq_max_rad_s2: [5.0, 5.0, 5.0, 5.0, 5.0, 5.0]
  tau_max_Nm: [330, 330, 150, 56, 56, 56]

# Upper arm up, forearm forward, flange poin8ting down (as the UR5e's home).
home_deg: [0, -90, -90, -90, 90, 0]

servo:
  # Twice the UR5e's on the long, heavy shoulder and elbow links.
  kp_Nm_per_rad: [3000, 3000, 2000, 400, 300, 120]
  kd_Nms_per_rad: [180, 180, 120, 30, 20, 10]

mjcf:
  base_body: ur10e_base
  flange_site: ur10e_flange
  link_bodies: [ur10e_shoulder, ur10e_upper_arm, ur10e_forearm, ur10e_wrist1, ur10e_wrist2,
                ur10e_wrist3]
  joints: [ur10e_joint1, ur10e_joint2, ur10e_joint3, ur10e_joint4, ur10e_joint5, ur10e_joint6]
  actuators: [ur10e_motor1, ur10e_motor2, ur10e_motor3, ur10e_motor4, ur10e_motor5, ur10e_motor6]
  # Three laser-tracker reflectors on a plate at the flange, 70 mm around its
  # axis and 30 mm out.
  reflector_sites: [ur10e_reflector1, ur10e_reflector2, ur10e_reflector3]
  reflector_positions_m: [[0.07, 0, 0.03], [-0.035, 0.0606218, 0.03], [-0.035, -0.0606218, 0.03]]
  # UR's published link ma], [-0.035, -0.0606218, 0.03]]
  # UR's published link masses (dynamics parameters, UR10e column).
 
