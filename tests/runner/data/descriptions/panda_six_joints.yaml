# A description named panda with the KR5's six joints: it cannot stand in
# for the seven-joint Panda of the model.
# KUKA KR5 sixx R650. Read by the C++ catalog (models/description/) and by
# models/tools/write_frames.py, which writes the MJCF models from it: edit
# here, then rerun the script. Keys: models/robots/README.md.
name: panda

kinematics:
  # Seed 002 Table 1 (mm, deg); joint 2 in Hayati form with beta2 = 0 since
  # axes 2 and 3 are parallel.
  joints:
    - {convention: dh, d_m: 0.335, theta_deg: 0, a_m: 0.075, alpha_deg: 90}
    - {convention: hayati, theta_deg: 0, a_m: 0.270, alpha_deg: 0, beta_deg: 0, d_m: 0}
    - {convention: dh, d_m: 0, theta_deg: 90, a_m: 0.090, alpha_deg: 90}
    - {convention: dh, d_m: 0.295, theta_deg: 0, a_m: 0, alpha_deg: 90}
    - {convention: dh, d_m: 0, theta_deg: 180, a_m: 0, alpha_deg: 90}
    - {convention: dh, d_m: 0.080, theta_deg: 0, a_m: 0, alpha_deg: 0}

limits:
  # KUKA's ranges (KR 5 sixx R650 specification: A1 +/-170, A2 -190..45,
  # A3 -119..165, A4 +/-190, A5 +/-120, A6 +/-358 deg) expressed in the
  # table's convention, in which theta2 and theta3 turn the opposite way to
  # KUKA's A2 and A3 (theta2 = -A2, theta3 = -A3; see controller_angles).
  q_min_deg: [-170, -45, -165, -190, -120, -358]
  q_max_deg: [170, 190, 119, 190, 120, 358]
  # KUKA's rated axis speeds.
  dq_max_deg_s: [375, 300, 375, 410, 410, 660]
  # KUKA publishes no joint accelerations for the KR5 sixx (its controller
  # derives them from the motor torques and the load). Assumption: every
  # axis reaches its rated speed in 0.25 s, ddq_max = dq_max / 0.25 s, the
  # order of Franka's published ratios for the Panda (0.15 to 0.3 s).
  ddq_max_deg_s2: [1500, 1200, 1500, 1640, 1640, 2640]
  tau_max_Nm: [150, 150, 80, 30, 30, 20]

# KUKA's A2 = -90, A3 = +90: upper arm up, flange pointing down.
home_deg: [0, 90, -90, 0, 90, 0]

servo:
  # Stiff enough for sub-milliradian tracking with gravity feedforward, and
  # well inside the 1 kHz stability limit of each joint's inertia.
  kp_Nm_per_rad: [2000, 2000, 1500, 300, 300, 100]
  kd_Nms_per_rad: [120, 120, 90, 20, 20, 8]

mjcf:
  model_files: [kr5.xml, scene.xml]
  base_body: kr5_base
  flange_site: kr5_flange
  link_bodies: [kr5_link1, kr5_link2, kr5_link3, kr5_link4, kr5_link5, kr5_link6]
  joints: [kr5_joint1, kr5_joint2, kr5_joint3, kr5_joint4, kr5_joint5, kr5_joint6]
  actuators: [kr5_motor1, kr5_motor2, kr5_motor3, kr5_motor4, kr5_motor5, kr5_motor6]
  # Seed 002's active target on the last link (write_frames.py).
  reflector_sites: [kr5_target]

controller_angles:
  # KUKA's controller angles A1..A6 (seed 002 Table 2's test angles):
  # theta2 = -A2, theta3 = -A3, the others equal.
  kuka_controller:
    sign: [1, -1, -1, 1, 1, 1]
    offset_deg: [0, 0, 0, 0, 0, 0]
