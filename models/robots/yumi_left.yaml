# ABB YuMi IRB 14000, left arm. Read by the C++ catalog (models/description/)
# and by models/tools/write_frames.py, which writes the MJCF models from it:
# edit here, then rerun the script. Keys: models/robots/README.md.
# The right arm (yumi_right.yaml) has the same table, limits and gains; the mounting is mirrored.
name: yumi_left

kinematics:
  # Seed 004 Table 3.1 (DH) in the physical joint order 1, 2, 7, 3, 4, 5, 6:
  # ABB joint 7 is the third hinge of the chain.
  joints:
    - {convention: dh, d_m: 0.110, theta_deg: 0, a_m: -0.030, alpha_deg: -90}
    - {convention: dh, d_m: 0, theta_deg: 0, a_m: 0.030, alpha_deg: 90}
    - {convention: dh, d_m: 0.2465, theta_deg: 0, a_m: 0.0405, alpha_deg: -90}
    - {convention: dh, d_m: 0, theta_deg: 0, a_m: -0.0405, alpha_deg: 90}
    - {convention: dh, d_m: 0.265, theta_deg: 0, a_m: 0.0135, alpha_deg: -90}
    - {convention: dh, d_m: 0, theta_deg: 0, a_m: -0.027, alpha_deg: 90}
    - {convention: dh, d_m: 0.032, theta_deg: 0, a_m: 0, alpha_deg: 0}

limits:
  # Seed 004 Table 3.2 (ABB's product specification), chain order.
  q_min_deg: [-168.5, -143.5, -168.5, -123.5, -290, -88, -229]
  q_max_deg: [168.5, 43.5, 168.5, 80, 290, 138, 229]
  dq_max_deg_s: [180, 180, 180, 180, 400, 400, 400]
  # ABB publishes no joint accelerations for the YuMi. Assumption: every
  # joint reaches its rated speed in 0.25 s, ddq_max = dq_max / 0.25 s, the
  # order of Franka's published ratios for the Panda (0.15 to 0.3 s).
  ddq_max_deg_s2: [720, 720, 720, 720, 1600, 1600, 1600]
  tau_max_Nm: [36, 36, 24, 24, 12, 12, 6]

# Elbow bent, clear of the torso and of the other arm.
home_deg: [0, -45, 0, -45, 0, 45, 0]

servo:
  # Stiff enough for sub-milliradian tracking with gravity feedforward, and
  # well inside the 1 kHz stability limit of each joint's inertia.
  kp_Nm_per_rad: [400, 400, 300, 300, 100, 100, 50]
  kd_Nms_per_rad: [30, 30, 20, 20, 8, 8, 4]

mjcf:
  # yumi_head.xml holds this arm too (with seed 004's platform on the right
  # flange); tests/sim checks that one.
  model_files: [yumi.xml, scene.xml]
  base_body: yumi_l_base
  flange_site: flange_l
  link_bodies: [yumi_l_link1, yumi_l_link2, yumi_l_link7, yumi_l_link3, yumi_l_link4,
                yumi_l_link5, yumi_l_link6]
  joints: [yumi_l_joint1, yumi_l_joint2, yumi_l_joint7, yumi_l_joint3, yumi_l_joint4,
           yumi_l_joint5, yumi_l_joint6]
  actuators: [yumi_l_motor1, yumi_l_motor2, yumi_l_motor7, yumi_l_motor3, yumi_l_motor4,
              yumi_l_motor5, yumi_l_motor6]
