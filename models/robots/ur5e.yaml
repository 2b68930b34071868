# Universal Robots UR5e. Read by the C++ catalog (models/description/) and by
# models/tools/write_frames.py, which writes models/ur5e.xml from it: edit
# here, then rerun the script. Keys: models/robots/README.md.
name: ur5e

kinematics:
  # Universal Robots, "DH parameters for calculations of kinematics and
  # dynamics" (UR support article, UR5e column): standard DH, theta = q.
  joints:
    - {convention: dh, d_m: 0.1625, theta_deg: 0, a_m: 0, alpha_deg: 90}
    - {convention: dh, d_m: 0, theta_deg: 0, a_m: -0.425, alpha_deg: 0}
    - {convention: dh, d_m: 0, theta_deg: 0, a_m: -0.3922, alpha_deg: 0}
    - {convention: dh, d_m: 0.1333, theta_deg: 0, a_m: 0, alpha_deg: 90}
    - {convention: dh, d_m: 0.0997, theta_deg: 0, a_m: 0, alpha_deg: -90}
    - {convention: dh, d_m: 0.0996, theta_deg: 0, a_m: 0, alpha_deg: 0}
  # The tool flange is the last DH frame (UR's tool0).

limits:
  # UR5e technical specifications: every joint +/-360 deg, 180 deg/s;
  # joint torques of the size 3 (base, shoulder, elbow) and size 1 (wrists)
  # joints, 150 and 28 N m (Universal Robots, "Max. joint torques").
  q_min_deg: [-360, -360, -360, -360, -360, -360]
  q_max_deg: [360, 360, 360, 360, 360, 360]
  dq_max_deg_s: [180, 180, 180, 180, 180, 180]
  # Universal Robots state that the robot limits torques, not joint
  # accelerations; for time parameterization their MoveIt configuration
  # (Universal_Robots_ROS2_Driver, ur_moveit_config/config/joint_limits.yaml)
  # uses 5.0 rad/s^2 on every joint, "chosen conservatively".
  ddq_max_rad_s2: [5.0, 5.0, 5.0, 5.0, 5.0, 5.0]
  tau_max_Nm: [150, 150, 150, 28, 28, 28]

# Upper arm up, forearm forward (+x), flange pointing down at
# (0.4919, -0.1333, 0.4879) m in the base frame.
home_deg: [0, -90, -90, -90, 90, 0]

servo:
  # Chosen as for the other arms at 1 kHz: stiff shoulder and elbow (they
  # carry the 8.1 kg upper arm and the forearm, ~0.85 m reach), soft wrists.
  # With gravity feedforward smoke_ur5e tracks within 1.1 mrad RMS.
  kp_Nm_per_rad: [1500, 1500, 1000, 200, 150, 60]
  kd_Nms_per_rad: [90, 90, 60, 15, 10, 5]

mjcf:
  model_files: [ur5e.xml]
  base_body: ur5e_base
  flange_site: ur5e_flange
  link_bodies: [ur5e_shoulder, ur5e_upper_arm, ur5e_forearm, ur5e_wrist1, ur5e_wrist2,
                ur5e_wrist3]
  joints: [ur5e_joint1, ur5e_joint2, ur5e_joint3, ur5e_joint4, ur5e_joint5, ur5e_joint6]
  actuators: [ur5e_motor1, ur5e_motor2, ur5e_motor3, ur5e_motor4, ur5e_motor5, ur5e_motor6]
  # Three laser-tracker reflectors on a plate at the flange, as on the
  # Panda (write_frames.py).
  reflector_sites: [ur5e_reflector1, ur5e_reflector2, ur5e_reflector3]
